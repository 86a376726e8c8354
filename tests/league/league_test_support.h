#pragma once
// Helpers for the league tests: temporary directories, league files, running the holowalk
// executable with the fake game worker.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace league_test {

inline std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("holowalk-league-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string ReadWhole(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `holowalk ARGS` through the shell (quote ARGS yourself) with extra environment
/// assignments `env` ("A=1 B=2").
inline CommandResult RunHolowalk(const std::filesystem::path& dir, const std::string& args,
                                 const std::string& env = "") {
  const auto out = dir / "stdout.txt";
  const auto err = dir / "stderr.txt";
  const std::string command = env + (env.empty() ? "" : " ") + HOLOWALK_BINARY + " " + args + " >" +
                              out.string() + " 2>" + err.string() + " </dev/null";
  const int raw = std::system(command.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = ReadWhole(out);
  r.err = ReadWhole(err);
  return r;
}

inline std::string FiveAgentLeague(int games_per_pairing, std::uint64_t seed,
                                   const std::string& extra = "") {
  return "name = \"five\"\n"
         "agents = [\"Final\", \"FaceForward\", \"StaticRewards\", \"DynamicRewards\", "
         "\"DynamicAvgRewards\"]\n"
         "format = \"round-robin\"\n"
         "games_per_pairing = " + std::to_string(games_per_pairing) + "\n"
         "half_seconds = 300\n"
         "profile = \"fast\"\n"
         "seed = " + std::to_string(seed) + "\n" + extra;
}

}  // namespace league_test
