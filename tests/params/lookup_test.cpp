// The one name-or-path lookup of params files (params/lookup.h): shipped folders, names and
// paths, the error of a name that is nowhere, and $HOLOWALK_PARAMS_DIR.

#include "params/lookup.h"

#include <stdlib.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/usage_error.h"

namespace fs = std::filesystem;
using params::ParamsKind;
using test_support::UsageErrorOf;

TEST_CASE("shipped files are found by name in the source tree's params folder") {
  CHECK(params::ParamsDir() == fs::path(HOLOWALK_SOURCE_DIR) / "params");
  CHECK(params::ShippedDir(ParamsKind::kCourse) == params::ParamsDir() / "courses");
  CHECK(params::FindParamsFile(ParamsKind::kSet, "initial") ==
        params::ShippedDir(ParamsKind::kSet) / "initial.toml");
  CHECK(params::FindParamsFile(ParamsKind::kCourse, "course-v1").filename() == "course-v1.toml");
  // Agents and tasks ignore case; sets and courses do not.
  CHECK(params::FindParamsFile(ParamsKind::kAgent, "Final").filename() == "final.toml");
  CHECK(params::FindParamsFile(ParamsKind::kTask, "GoToTarget").filename() == "gototarget.toml");
  CHECK_FALSE(params::LookUpParamsFile(ParamsKind::kSet, "INITIAL").found);
  // A path is taken as given, whatever its kind.
  CHECK(params::FindParamsFile(ParamsKind::kTask, "./mine.toml") == fs::path("./mine.toml"));
}

TEST_CASE("a name that is nowhere names the kind, the folders, what is there and a close name") {
  const std::string e = UsageErrorOf([] { params::FindParamsFile(ParamsKind::kCourse, "course-v3"); });
  CHECK_THAT(e, Catch::StartsWith("no course `course-v3` in " +
                                  params::ShippedDir(ParamsKind::kCourse).string()));
  CHECK_THAT(e, Catch::Contains("courses there: ") && Catch::Contains("course-v1") &&
                    Catch::Contains("did you mean"));
  CHECK_THAT(UsageErrorOf([] { params::FindParamsFile(ParamsKind::kAgent, "Nobody"); }),
             Catch::StartsWith("no agent `Nobody`") && Catch::Contains("or pass a path"));
}

TEST_CASE("HOLOWALK_PARAMS_DIR points the lookup at another copy of the params folder") {
  const fs::path dir = fs::temp_directory_path() / ("holowalk-lookup-" + std::to_string(::getpid()));
  fs::create_directories(dir / "tasks");
  std::ofstream(dir / "tasks" / "mine.toml") << "# a task\n";
  ::setenv("HOLOWALK_PARAMS_DIR", dir.c_str(), 1);
  CHECK(params::ParamsDir() == dir);
  CHECK(params::FindParamsFile(ParamsKind::kTask, "MINE") == dir / "tasks" / "mine.toml");
  CHECK_THAT(UsageErrorOf([] { params::FindParamsFile(ParamsKind::kTask, "gototarget"); }),
             Catch::Contains((dir / "tasks").string()) && Catch::Contains("tasks there: mine"));
  ::unsetenv("HOLOWALK_PARAMS_DIR");
  CHECK(params::ParamsDir() == fs::path(HOLOWALK_SOURCE_DIR) / "params");
  fs::remove_all(dir);
}
