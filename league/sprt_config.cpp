#include "league/sprt_config.h"

#include <fmt/format.h>

#include "core/error.h"

namespace league {

std::vector<std::string> SprtKeys() {
  std::vector<std::string> keys;
  for (const auto& f : kSprtFields) keys.push_back(fmt::format("{}.{}", kSprtSection, f.key));
  return keys;
}

SprtSettings LoadSprtSettings(const core::Document& doc) {
  if (doc.KeysUnder(kSprtSection).empty()) return SprtSettings{};
  SprtSettings s = core::LoadStruct<SprtSettings>(doc, kSprtFields, kSprtSection);
  s.enabled = true;
  if (const std::string problem = core::SprtHypothesesProblem(s.hypotheses()); !problem.empty()) {
    const core::DocumentEntry* entry = doc.Find(fmt::format("{}.d0_goals", kSprtSection));
    throw core::UsageError("{}: [{}]: {}", entry ? entry->origin : doc.source(), kSprtSection,
                           problem);
  }
  return s;
}

std::string SaveSprtSettings(const SprtSettings& settings) {
  if (!settings.enabled) return {};
  return fmt::format("\n[{}]\n{}", kSprtSection,
                     core::SaveStruct<SprtSettings>(settings, kSprtFields));
}

}  // namespace league
