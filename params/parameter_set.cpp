#include "params/parameter_set.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/hash.h"
#include "core/text.h"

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

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::UsageError("cannot read parameter set `{}`", path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool LooksLikePath(const std::string& s) {
  return s.find('/') != std::string::npos || (s.size() > 5 && s.ends_with(".toml"));
}

}  // namespace

core::FieldList<ParameterSetMeta> MetaFields() { return kMetaFields; }

ParameterSet ParseParameterSet(std::string_view text, const std::string& source) {
  const core::Document doc = core::Document::ParseToml(text, source);
  ParameterSet set;
  std::vector<std::string> problems;
  auto collect = [&](auto&& load) {
    try {
      load();
    } catch (const core::Error& e) {
      problems.emplace_back(e.what());
    }
  };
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
  set.content_hash = core::ContentHash(SaveParameterSet(set));
  return set;
}

ParameterSet LoadParameterSetFile(const std::filesystem::path& path) {
  return ParseParameterSet(ReadText(path), path.string());
}

std::filesystem::path SourceSetsDir() {
  // This file lives in <source>/params/; the sets beside it in params/sets.
  return std::filesystem::path(__FILE__).parent_path() / "sets";
}

std::vector<std::string> ListSets(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

ParameterSet LoadParameterSet(const std::string& name_or_path,
                              const std::vector<std::filesystem::path>& dirs) {
  if (LooksLikePath(name_or_path)) return LoadParameterSetFile(name_or_path);
  std::vector<std::filesystem::path> search = dirs;
  search.push_back(SourceSetsDir());
  std::vector<std::string> known, searched;
  for (const auto& dir : search) {
    const auto candidate = dir / (name_or_path + ".toml");
    if (std::filesystem::is_regular_file(candidate)) return LoadParameterSetFile(candidate);
    searched.push_back(dir.string());
    for (auto& n : ListSets(dir)) known.push_back(std::move(n));
  }
  throw core::UsageError("no parameter set `{}` in {} (sets there: {}){}", name_or_path,
                         core::Join(searched, ", "), known.empty() ? "none" : core::Join(known, ", "),
                         core::DidYouMean(name_or_path, known));
}

std::string SaveParameterSet(const ParameterSet& set) {
  std::string out = "[meta]\n";
  out += core::SaveStruct(set.meta, MetaFields());
  out += "\n[walk]\n";
  out += core::SaveStruct(set.walk, agent::walk::WalkFields());
  return out;
}

}  // namespace params
