// `holowalk learn` and Ctrl-C (app/cmd_learn.cpp, app/stop_signals.h): SIGINT stops the run
// cleanly (the partial generation dropped, exit status 1 with a message saying how to resume),
// the committed generations stay in the store, and the same command resumes from them.

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>

#include "core/sqlite.h"
#include "tests/app/run_command.h"

namespace {

namespace fs = std::filesystem;

// The tiny learning task of the params tests (4 candidates of a 3.5 s course per generation);
// 16 generations leave time to interrupt it after the first ones.
const std::string kTinyTask =
    (fs::path(HOLOWALK_SOURCE_DIR) / "tests/params/data/tiny-task.toml").string();
constexpr int kGenerations = 16;

fs::path TempDir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("holowalk-app-learn-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string LearnArgs(const std::string& db) {
  return "learn --task " + kTinyTask + " --db " + db + " --jobs 1 --generations " +
         std::to_string(kGenerations);
}

pid_t Spawn(const fs::path& dir, const std::string& args) {
  const std::string command = "exec " + std::string(HOLOWALK_BINARY) + " " + args + " >" +
                              (dir / "bg.out").string() + " 2>" + (dir / "bg.err").string() +
                              " </dev/null";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int WaitStatus(pid_t pid) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

std::int64_t CommittedGenerations(const std::string& db) {
  core::Database d(db, core::DatabaseOptions{.read_only = true, .create = false});
  return d.QueryInt64("SELECT COUNT(*) FROM learn_generation").value_or(-1);
}

}  // namespace

TEST_CASE("learn stopped with Ctrl-C keeps its committed generations and resumes", "[app][learn]") {
  const auto dir = TempDir("sigint");
  const std::string db = (dir / "run.db").string();
  const pid_t pid = Spawn(dir, LearnArgs(db));
  const auto start = std::chrono::steady_clock::now();
  while (ReadWhole(dir / "bg.err").find("learn: generation 2/") == std::string::npos) {
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(60)) {
      ::kill(pid, SIGKILL);
      WaitStatus(pid);
      FAIL("learn did not log its second generation within 60 s: " << ReadWhole(dir / "bg.err"));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGINT);
  const int status = WaitStatus(pid);
  const std::string err = ReadWhole(dir / "bg.err");
  INFO(err);
  CHECK(status == 1);
  CHECK_THAT(err, Catch::Contains("learn: interrupted in generation") &&
                      Catch::Contains("learn interrupted; run the same command to resume"));
  CHECK(ReadWhole(dir / "bg.out").empty());  // no summary: the run did not finish
  const std::int64_t committed = CommittedGenerations(db);
  CHECK(committed >= 2);
  CHECK(committed < kGenerations);  // really stopped mid-run

  const auto resume = RunHolowalk(LearnArgs(db));
  INFO(resume.err);
  REQUIRE(resume.status == 0);
  CHECK_THAT(resume.err,
             Catch::Contains("learn: resuming after generation " + std::to_string(committed)));
  CHECK_THAT(resume.out, Catch::Contains("\"generations\": " + std::to_string(kGenerations)) &&
                             Catch::Contains("\"finished_before\": false"));
  CHECK(CommittedGenerations(db) == kGenerations);
  fs::remove_all(dir);
}
