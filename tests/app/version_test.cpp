// holowalk --version: the git revision is read each time the executable is built
// (cmake/version.cmake, run by the holowalk_version target), not when CMake last configured the
// build directory, so it names the commit the binary was built from.

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "tests/app/run_command.h"

namespace {

// `git rev-parse --short=12 HEAD` of the source tree; empty without git or .git (a tarball).
std::string SourceHead() {
  if (!std::filesystem::exists(std::filesystem::path(HOLOWALK_SOURCE_DIR) / ".git")) return "";
  const std::string command =
      std::string("git -C '") + HOLOWALK_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  std::string out;
  char buffer[128];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  if (::pclose(pipe) != 0) return "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// The revision part of `holowalk --version`, or "" when the line does not have the form
// "holowalk X.Y.Z (git REVISION)" with REVISION 12 hex digits, optionally "-dirty", or "unknown".
std::string VersionRevision(const std::string& line) {
  static const std::regex pattern(
      R"(holowalk [0-9]+\.[0-9]+\.[0-9]+ \(git ([0-9a-f]{12}(-dirty)?|unknown)\)\s*)");
  std::smatch match;
  return std::regex_match(line, match, pattern) ? match[1].str() : "";
}

}  // namespace

TEST_CASE("the version line names a 12-digit git revision, maybe -dirty, or unknown",
          "[app][version]") {
  const auto r = RunHolowalk("--version");
  REQUIRE(r.status == 0);
  INFO("holowalk --version printed: " << r.out);
  CHECK_FALSE(VersionRevision(r.out).empty());
  CHECK(VersionRevision("holowalk 0.1.0 (git 0123456789ab-dirty)\n") == "0123456789ab-dirty");
  CHECK(VersionRevision("holowalk 0.1.0 (git unknown)\n") == "unknown");
  CHECK(VersionRevision("holowalk 0.1.0 (git 0123456)\n").empty());
  CHECK(VersionRevision("holowalk 0.1.0 (git )\n").empty());
}

TEST_CASE("the version's git revision is the source tree's HEAD, read at build time",
          "[app][version]") {
  const std::string head = SourceHead();
  if (head.empty()) {
    SUCCEED("no git or no .git in the source tree: the version says unknown");
    return;
  }
  const auto r = RunHolowalk("--version");
  REQUIRE(r.status == 0);
  std::string revision = VersionRevision(r.out);
  if (revision.ends_with("-dirty")) revision.resize(revision.size() - 6);
  INFO("holowalk --version printed " << r.out << "HEAD is " << head
                                     << "; a commit since the last build needs a rebuild");
  CHECK(revision == head);
}
