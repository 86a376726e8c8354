#include "params/lookup.h"

#include <algorithm>
#include <cstdlib>
#include <cctype>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "core/text.h"

namespace params {

bool LooksLikePath(std::string_view name_or_path) {
  return name_or_path.find('/') != std::string_view::npos ||
         (name_or_path.size() > 5 && name_or_path.ends_with(".toml"));
}

std::string Lower(std::string_view text) {
  std::string out(text);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string> ListTomlStems(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string ReadTextFile(const std::filesystem::path& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::UsageError("cannot read {} `{}`", what, path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

NameLookup FindNamedFile(std::string_view name, const std::vector<std::filesystem::path>& dirs,
                         NameMatch match) {
  NameLookup lookup;
  const std::string wanted = Lower(name);
  for (const auto& dir : dirs) {
    if (match == NameMatch::kExact) {
      auto candidate = dir / (std::string(name) + ".toml");
      if (std::filesystem::is_regular_file(candidate)) {
        lookup.found = std::move(candidate);
        return lookup;
      }
    }
    const auto stems = ListTomlStems(dir);
    if (match == NameMatch::kIgnoreCase) {
      for (const auto& stem : stems) {
        if (Lower(stem) == wanted) {
          lookup.found = dir / (stem + ".toml");
          return lookup;
        }
      }
    }
    lookup.searched.push_back(dir.string());
    lookup.known.insert(lookup.known.end(), stems.begin(), stems.end());
  }
  return lookup;
}

namespace {

struct KindWords {
  const char* folder;  ///< under ParamsDir()
  const char* noun;
  const char* plural;
  NameMatch match;
  const char* hint;  ///< appended to a failed lookup's message
};

KindWords WordsOf(ParamsKind kind) {
  switch (kind) {
    case ParamsKind::kSet:
      return {"sets", "parameter set", "sets", NameMatch::kExact, ""};
    case ParamsKind::kAgent:
      return {"agents", "agent", "agents", NameMatch::kIgnoreCase,
              "; an agent is a file params/agents/NAME.toml, or pass a path"};
    case ParamsKind::kTask:
      return {"tasks", "task", "tasks", NameMatch::kIgnoreCase, ""};
    case ParamsKind::kCourse:
      return {"courses", "course", "courses", NameMatch::kExact, ""};
  }
  return {"", "", "", NameMatch::kExact, ""};
}

}  // namespace

std::filesystem::path ParamsDir() {
  if (const char* dir = std::getenv("HOLOWALK_PARAMS_DIR"); dir && *dir) return dir;
  return HOLOWALK_PARAMS_DIR;
}

std::filesystem::path ShippedDir(ParamsKind kind) { return ParamsDir() / WordsOf(kind).folder; }

NameLookup LookUpParamsFile(ParamsKind kind, std::string_view name_or_path,
                            const std::vector<std::filesystem::path>& dirs) {
  if (LooksLikePath(name_or_path)) return NameLookup{std::filesystem::path(name_or_path), {}, {}};
  std::vector<std::filesystem::path> search = dirs;
  search.push_back(ShippedDir(kind));
  return FindNamedFile(name_or_path, search, WordsOf(kind).match);
}

std::filesystem::path FindParamsFile(ParamsKind kind, std::string_view name_or_path,
                                     const std::vector<std::filesystem::path>& dirs) {
  NameLookup lookup = LookUpParamsFile(kind, name_or_path, dirs);
  if (lookup.found) return *lookup.found;
  const KindWords words = WordsOf(kind);
  const std::string wanted = words.match == NameMatch::kIgnoreCase ? Lower(name_or_path)
                                                                   : std::string(name_or_path);
  throw core::UsageError("no {} `{}` in {} ({} there: {}){}{}", words.noun, name_or_path,
                         core::Join(lookup.searched, ", "), words.plural,
                         lookup.known.empty() ? "none" : core::Join(lookup.known, ", "),
                         core::DidYouMean(wanted, lookup.known), words.hint);
}

}  // namespace params
