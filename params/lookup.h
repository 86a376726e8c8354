#pragma once
// Finding a params file by name or by path: the shared lookup behind agents, parameter sets and
// tasks. A name ("initial") is looked up as NAME.toml in a list of folders, in order; anything
// with a '/' or ending in ".toml" is a path. A failed lookup reports the folders searched and the
// names found there, for the caller's message and did-you-mean.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace params {

/// True when `name_or_path` is a path (contains '/' or ends in ".toml") rather than a name.
bool LooksLikePath(std::string_view name_or_path);

/// `text` in lower case (ASCII).
std::string Lower(std::string_view text);

/// Stems of the *.toml files in `dir`, sorted; empty when `dir` is missing or unreadable.
std::vector<std::string> ListTomlStems(const std::filesystem::path& dir);

/// The whole text of a file; throws a usage error "cannot read WHAT `PATH`" when it cannot.
std::string ReadTextFile(const std::filesystem::path& path, std::string_view what);

/// How a name matches a file stem.
enum class NameMatch {
  kExact,       ///< DIR/NAME.toml is a regular file
  kIgnoreCase,  ///< a *.toml stem in DIR equals NAME ignoring (ASCII) case
};

/// The result of a name lookup: the file found, or what was searched.
struct NameLookup {
  std::optional<std::filesystem::path> found;  ///< DIR/STEM.toml of the first match
  std::vector<std::string> searched;           ///< the folders looked in, in order
  std::vector<std::string> known;              ///< the stems found there, folder by folder
};

/// Looks `name` up as a *.toml stem in `dirs`, in order; the first match wins.
NameLookup FindNamedFile(std::string_view name, const std::vector<std::filesystem::path>& dirs,
                         NameMatch match);

}  // namespace params
