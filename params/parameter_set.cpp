#include "params/parameter_set.h"

#include "core/canonical_text.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/problems.h"
#include "core/text.h"
#include "params/lookup.h"

namespace params {

namespace {

using M = ParameterSetMeta;

constexpr core::Field<M> kMetaFields[] = {
    {"name", &M::name, "", -INFINITY, INFINITY, "the set's name"},
    {"description", &M::description, "", -INFINITY, INFINITY, "what the set is for"},
    {"source", &M::source, "", -INFINITY, INFINITY, "where the values come from"},
    {"provenance", &M::provenance, "", -INFINITY, INFINITY, "how they were obtained"},
};

std::vector<std::string> KnownKeys() {
  std::vector<std::string> keys;
  for (const auto& k : core::FieldKeys(MetaFields())) keys.push_back("meta." + k);
  for (const auto& k : agent::walk::WalkKeys()) keys.push_back("walk." + k);
  return keys;
}

}  // namespace

core::FieldList<ParameterSetMeta> MetaFields() { return kMetaFields; }

ParameterSet ParseParameterSet(std::string_view text, const std::string& source) {
  const core::Document doc = core::Document::ParseToml(text, source);
  ParameterSet set;
  std::vector<std::string> problems;
  auto collect = core::ProblemCollector(problems);
  // Unknown keys (with did-you-mean), then missing, mistyped and out-of-range ones, together.
  const auto known = KnownKeys();
  for (const auto& key : known) {
    if (doc.Has(key)) doc.MarkConsumed(key);
  }
  collect([&] { doc.RejectUnconsumed(known); });
  collect([&] { set.meta = core::LoadStruct<ParameterSetMeta>(doc, MetaFields(), "meta"); });
  collect([&] { set.walk = core::LoadStruct<agent::walk::WalkParams>(doc, agent::walk::WalkFields(), "walk"); });
  if (!problems.empty()) throw core::UsageError("{}", core::Join(problems, "\n"));
  const auto relations = agent::walk::ValidateWalk(set.walk);
  if (!relations.empty()) {
    throw core::UsageError("{}: [walk] has {} problem{}:\n  {}", source, relations.size(),
                           relations.size() == 1 ? "" : "s", core::Join(relations, "\n  "));
  }
  set.origin = source;
  set.file_hash = core::ContentHash(text);
  set.content_hash = WalkHash(set.walk);
  set.legacy_hash = core::ContentHash(SaveParameterSet(set));
  return set;
}

std::string WalkHash(const agent::walk::WalkParams& walk) {
  return core::ContentHash(core::CanonicalText(walk, agent::walk::WalkFields()));
}

ParameterSet LoadParameterSetFile(const std::filesystem::path& path) {
  return ParseParameterSet(ReadTextFile(path, "parameter set"), path.string());
}

ParameterSet LoadParameterSet(const std::string& name_or_path,
                              const std::vector<std::filesystem::path>& dirs) {
  return LoadParameterSetFile(FindParamsFile(ParamsKind::kSet, name_or_path, dirs));
}

std::string SaveParameterSet(const ParameterSet& set) {
  std::string out = "[meta]\n";
  out += core::SaveStruct(set.meta, MetaFields());
  out += "\n[walk]\n";
  out += core::SaveStruct(set.walk, agent::walk::WalkFields());
  return out;
}

}  // namespace params
