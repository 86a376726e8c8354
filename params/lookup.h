#pragma once
// Finding a params file by name or by path: the one lookup behind parameter sets, agents, tasks
// and courses. A name ("initial") is looked up as NAME.toml in a list of folders, in order, then
// in the shipped folder of its kind; anything with a '/' or ending in ".toml" is a path. A failed
// lookup names the kind, the folders searched, the names found there and a did-you-mean.
//
// The shipped folders live under one params folder: $HOLOWALK_PARAMS_DIR when it is set (a copy
// of params/ moved elsewhere), else the source tree's params/ the build was configured from
// (compiled in by CMake: params/CMakeLists.txt).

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

/// The kinds of params files a name can stand for.
enum class ParamsKind { kSet, kAgent, kTask, kCourse };

/// The shipped params folder: $HOLOWALK_PARAMS_DIR when set, else the source tree's params/.
std::filesystem::path ParamsDir();
/// The shipped folder of one kind: ParamsDir()/sets, agents, tasks or courses.
std::filesystem::path ShippedDir(ParamsKind kind);

/// Looks a name up in `dirs` and then the kind's shipped folder (sets and courses match the stem
/// exactly, agents and tasks ignoring case); a path is `found` as given, unchecked.
NameLookup LookUpParamsFile(ParamsKind kind, std::string_view name_or_path,
                            const std::vector<std::filesystem::path>& dirs = {});

/// The file `name_or_path` stands for (LookUpParamsFile), or a usage error:
/// "no task `x` in DIRS (tasks there: a, b); did you mean `y`?".
std::filesystem::path FindParamsFile(ParamsKind kind, std::string_view name_or_path,
                                     const std::vector<std::filesystem::path>& dirs = {});

}  // namespace params
