#include "params/lookup.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.h"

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

}  // namespace params
