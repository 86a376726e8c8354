#include "exec/worker_pool.h"

#include <errno.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tests/support/temp_dir.h"

namespace {

const std::string kWorker = HOLOWALK_FAKE_WORKER;

using test_support::TempDir;

exec::WorkerJob Job(std::vector<std::string> args, std::string stdin_text = "",
                    double deadline_s = 0.0) {
  exec::WorkerJob job;
  job.argv.push_back(kWorker);
  for (std::string& a : args) job.argv.push_back(std::move(a));
  job.stdin_text = std::move(stdin_text);
  job.deadline_s = deadline_s;
  return job;
}

exec::WorkerPoolConfig TestConfig(int jobs, int max_attempts) {
  exec::WorkerPoolConfig config;
  config.jobs = jobs;
  config.max_attempts = max_attempts;
  config.default_deadline_s = 20.0;  // generous: only deadline tests rely on a deadline
  return config;
}

std::vector<exec::JobResult> RunAll(const exec::WorkerPoolConfig& config,
                                    const std::vector<exec::WorkerJob>& jobs,
                                    exec::PoolSummary* summary = nullptr) {
  std::vector<exec::JobResult> results;
  exec::WorkerPool pool(config);
  const exec::PoolSummary s =
      pool.Run(jobs, [&](const exec::JobResult& r) { results.push_back(r); });
  if (summary) *summary = s;
  return results;
}

// Gone: no such process, or a zombie nobody has reaped yet (PID 1 in a container may not reap
// orphans). Polls briefly, since SIGKILL delivery to other processes is asynchronous.
bool ProcessGone(pid_t pid) {
  for (int i = 0; i < 200; ++i) {
    if (::kill(pid, 0) != 0 && errno == ESRCH) return true;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto paren = text.rfind(')');
    if (paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] == 'Z') {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::pair<pid_t, pid_t> ReadPids(const std::string& path) {
  std::ifstream in(path);
  pid_t leader = 0;
  pid_t grandchild = 0;
  in >> leader >> grandchild;
  return {leader, grandchild};
}

}  // namespace

TEST_CASE("stdout is captured byte for byte and stdin is delivered whole", "[pool]") {
  // 1 MiB with NULs and newlines: far more than a pipe buffer in both directions at once.
  std::string input;
  for (std::uint32_t i = 0; i < (1u << 20); ++i) {
    input.push_back(static_cast<char>((i * 7919u) % 256u));
  }
  input += "\nlast line without newline";
  const auto results = RunAll(TestConfig(1, 1), {Job({"echo"}, input)});
  REQUIRE(results.size() == 1);
  CHECK(results[0].status == exec::JobStatus::kOk);
  CHECK(results[0].exit_code == 0);
  CHECK(results[0].attempts == 1);
  CHECK(results[0].record.size() == input.size());
  CHECK(results[0].record == input);
  CHECK(results[0].stderr_tail == fmt::format("echoed {} bytes\n", input.size()));
}

TEST_CASE("only the tail of stderr is kept", "[pool]") {
  exec::WorkerPoolConfig config = TestConfig(1, 1);
  config.stderr_tail_bytes = 100;
  const auto results = RunAll(config, {Job({"stderr", "300000"})});
  REQUIRE(results.size() == 1);
  CHECK(results[0].status == exec::JobStatus::kOk);
  CHECK(results[0].stderr_tail.size() == 100);
  CHECK(results[0].stderr_tail.substr(97) == "END");
}

TEST_CASE("the pool runs exactly N jobs at once", "[pool]") {
  std::vector<exec::WorkerJob> jobs;
  for (int i = 0; i < 6; ++i) {
    jobs.push_back(Job({"interval", "0.3"}));
    jobs.back().tag = 100 + i;
  }
  const auto results = RunAll(TestConfig(3, 1), jobs);
  REQUIRE(results.size() == 6);
  std::vector<std::pair<long long, long long>> spans;
  std::vector<std::uint64_t> tags;
  for (const auto& r : results) {
    REQUIRE(r.status == exec::JobStatus::kOk);
    std::istringstream line(r.record);
    long long start = 0;
    long long end = 0;
    line >> start >> end;
    spans.emplace_back(start, end);
    tags.push_back(r.tag);
    CHECK(r.tag == 100 + r.index);
  }
  std::sort(tags.begin(), tags.end());
  CHECK(tags == std::vector<std::uint64_t>{100, 101, 102, 103, 104, 105});
  // Largest number of workers alive at one instant, from their own clock readings.
  int most = 0;
  for (const auto& s : spans) {
    int alive = 0;
    for (const auto& other : spans) alive += other.first <= s.first && s.first < other.second;
    most = std::max(most, alive);
  }
  CHECK(most == 3);
}

TEST_CASE("results arrive in completion order", "[pool]") {
  const auto results = RunAll(TestConfig(2, 1), {Job({"sleep", "0.6"}), Job({"sleep", "0.05"})});
  REQUIRE(results.size() == 2);
  CHECK(results[0].index == 1);
  CHECK(results[1].index == 0);
}

TEST_CASE("a crashing worker is retried, then reported as failed", "[pool]") {
  const auto results = RunAll(TestConfig(2, 3), {Job({"crash"})});
  REQUIRE(results.size() == 1);
  const exec::JobResult& r = results[0];
  CHECK(r.status == exec::JobStatus::kFailed);
  CHECK(r.attempts == 3);
  CHECK(r.term_signal == SIGSEGV);
  CHECK(r.exit_code == -1);
  REQUIRE(r.failures.size() == 3);
  CHECK_THAT(r.failures[0], Catch::Contains("attempt 1") && Catch::Contains("SIGSEGV"));
  CHECK_THAT(r.failures[2], Catch::Contains("attempt 3"));
}

TEST_CASE("a worker that crashes once succeeds on its retry", "[pool]") {
  TempDir dir("pool");
  const auto results = RunAll(TestConfig(1, 3), {Job({"crash-times", "1", dir.File("count")})});
  REQUIRE(results.size() == 1);
  CHECK(results[0].status == exec::JobStatus::kOk);
  CHECK(results[0].attempts == 2);
  CHECK(results[0].record == "ok after 1 crashes\n");
  CHECK(results[0].failures.size() == 1);
}

TEST_CASE("a hanging worker is killed at its deadline with its whole process group", "[pool]") {
  TempDir dir("pool");
  const std::string pid_file = dir.File("pids");
  const auto start = std::chrono::steady_clock::now();
  const auto results = RunAll(TestConfig(1, 1), {Job({"hang", pid_file}, "", 0.5)});
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(results.size() == 1);
  const exec::JobResult& r = results[0];
  CHECK(r.status == exec::JobStatus::kFailed);
  CHECK(r.timed_out);
  CHECK(r.term_signal == SIGKILL);
  CHECK(r.wall_s >= 0.5);
  CHECK(elapsed_s < 3.0);
  REQUIRE(r.failures.size() == 1);
  CHECK_THAT(r.failures[0], Catch::Contains("timed out"));
  const auto [leader, grandchild] = ReadPids(pid_file);
  REQUIRE(leader > 0);
  REQUIRE(grandchild > 0);
  CHECK(ProcessGone(leader));
  CHECK(ProcessGone(grandchild));
}

TEST_CASE("a grandchild left behind by a finished worker does not outlive the job", "[pool]") {
  TempDir dir("pool");
  const std::string pid_file = dir.File("pids");
  const auto results = RunAll(TestConfig(1, 1), {Job({"leave", pid_file})});
  REQUIRE(results.size() == 1);
  CHECK(results[0].status == exec::JobStatus::kOk);
  CHECK(results[0].record == "left a grandchild behind\n");
  const auto [leader, grandchild] = ReadPids(pid_file);
  REQUIRE(grandchild > 0);
  CHECK(ProcessGone(grandchild));
}

TEST_CASE("a physics failure is final and not retried", "[pool]") {
  exec::WorkerPoolConfig config = TestConfig(2, 3);
  config.is_physics_record = [](std::string_view record) {
    return record.find("\"status\":\"aborted\"") != std::string_view::npos;
  };
  const auto results = RunAll(
      config, {Job({"exit", std::to_string(exec::kWorkerExitPhysics), "ball position NaN"}),
               Job({"print", "{\"status\":\"aborted\"}"}), Job({"print", "{\"status\":\"ok\"}"})});
  REQUIRE(results.size() == 3);
  for (const auto& r : results) {
    CHECK(r.attempts == 1);
    CHECK(r.status == (r.index == 2 ? exec::JobStatus::kOk : exec::JobStatus::kPhysicsFailure));
    if (r.index == 0) CHECK(r.record == "ball position NaN");
  }
}

TEST_CASE("exit statuses decide between retry and final failure", "[pool]") {
  exec::PoolSummary summary;
  const auto results =
      RunAll(TestConfig(3, 2),
             {Job({"exit", "1"}), Job({"exit", "2", "usage"}), Job({"exit", "0"})}, &summary);
  REQUIRE(results.size() == 3);
  for (const auto& r : results) {
    CHECK(r.status == exec::JobStatus::kFailed);
    if (r.index == 0) {  // a listed infrastructure status: retried
      CHECK(r.attempts == 2);
      CHECK(r.exit_code == 1);
    } else if (r.index == 1) {  // any other nonzero status: final
      CHECK(r.attempts == 1);
      CHECK_THAT(r.failures.back(), Catch::Contains("not retried"));
    } else {  // exit 0 with no record is an infrastructure failure
      CHECK(r.attempts == 2);
      CHECK_THAT(r.failures.back(), Catch::Contains("without a record"));
    }
  }
  CHECK(summary.failed == 3);
  CHECK(summary.ok == 0);
}

TEST_CASE("a program that cannot start is reported, not thrown", "[pool]") {
  exec::WorkerJob job;
  job.argv = {"/nonexistent/holowalk-worker", "game"};
  const auto results = RunAll(TestConfig(1, 2), {job});
  REQUIRE(results.size() == 1);
  CHECK(results[0].status == exec::JobStatus::kFailed);
  CHECK(results[0].attempts == 2);
  CHECK_THAT(results[0].failures.back(), Catch::Contains("could not start"));
}

TEST_CASE("the stop flag cancels running jobs and starts no new ones", "[pool]") {
  TempDir dir("pool");
  std::atomic<bool> stop{false};
  exec::WorkerPoolConfig config = TestConfig(2, 3);
  config.stop = &stop;
  std::vector<exec::WorkerJob> jobs = {Job({"print", "first"}), Job({"hang", dir.File("pids")}),
                                       Job({"sleep", "30"}), Job({"sleep", "30"})};
  std::vector<exec::JobResult> results;
  exec::WorkerPool pool(config);
  const auto start = std::chrono::steady_clock::now();
  const exec::PoolSummary summary = pool.Run(jobs, [&](const exec::JobResult& r) {
    results.push_back(r);
    // The caller's SIGINT handler would set the flag; here the first result does.
    stop = true;
  });
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(elapsed_s < 5.0);
  CHECK(summary.stopped);
  CHECK(summary.ok == 1);
  CHECK(summary.cancelled == 1);    // the hanging job, which was running
  CHECK(summary.not_started == 2);  // the sleepers never started
  REQUIRE(results.size() == 2);
  CHECK(results[1].status == exec::JobStatus::kCancelled);
  CHECK(results[1].attempts == 1);
  // Wait for the pid file only if the hanging worker got that far before the kill.
  if (std::filesystem::exists(dir.File("pids"))) {
    const auto [leader, grandchild] = ReadPids(dir.File("pids"));
    CHECK(ProcessGone(leader));
    CHECK(ProcessGone(grandchild));
  }
}

TEST_CASE("workers are killed when the result callback throws", "[pool]") {
  TempDir dir("pool");
  const std::string pid_file = dir.File("pids");
  std::vector<exec::WorkerJob> jobs = {Job({"hang", pid_file}), Job({"sleep", "0.3"})};
  exec::WorkerPool pool(TestConfig(2, 1));
  CHECK_THROWS_WITH(
      pool.Run(jobs, [](const exec::JobResult&) { throw std::runtime_error("database is full"); }),
      "database is full");
  // The sleeper finished after 0.3 s, long after the hanging worker wrote its pid file.
  const auto [leader, grandchild] = ReadPids(pid_file);
  REQUIRE(leader > 0);
  CHECK(ProcessGone(leader));
  CHECK(ProcessGone(grandchild));
}

TEST_CASE("a worker reaped behind the pool's back fails instead of hanging the pool", "[pool]") {
  // With SIGCHLD ignored the kernel reaps children itself and their exit status is lost.
  struct sigaction ignore {};
  struct sigaction previous {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGCHLD, &ignore, &previous);
  std::vector<exec::JobResult> results;
  try {
    results = RunAll(TestConfig(1, 2), {Job({"print", "record"})});
  } catch (...) {
    ::sigaction(SIGCHLD, &previous, nullptr);
    throw;
  }
  ::sigaction(SIGCHLD, &previous, nullptr);
  REQUIRE(results.size() == 1);
  CHECK(results[0].status == exec::JobStatus::kFailed);
  CHECK(results[0].attempts == 2);
  CHECK_THAT(results[0].failures.back(), Catch::Contains("reaped elsewhere"));
}

TEST_CASE("the pool works when this process runs with stdin closed", "[pool]") {
  // The first pipe would otherwise take descriptor 0 and be clobbered in the child.
  const int saved_stdin = ::dup(STDIN_FILENO);
  REQUIRE(saved_stdin >= 0);
  ::close(STDIN_FILENO);
  std::vector<exec::JobResult> results;
  try {
    results = RunAll(TestConfig(1, 1), {Job({"echo"}, "record through a closed stdin\n")});
  } catch (...) {
    ::dup2(saved_stdin, STDIN_FILENO);
    ::close(saved_stdin);
    throw;
  }
  ::dup2(saved_stdin, STDIN_FILENO);
  ::close(saved_stdin);
  REQUIRE(results.size() == 1);
  CHECK(results[0].status == exec::JobStatus::kOk);
  CHECK(results[0].record == "record through a closed stdin\n");
}

TEST_CASE("a record the caller rejects is retried like any infrastructure failure", "[pool]") {
  TempDir dir("pool");
  exec::WorkerPoolConfig config = TestConfig(1, 3);
  // The first run of this worker crashes and the second prints "ok after 1 crashes"; reject
  // that record, so the third attempt ("ok after 2 crashes") is the one accepted.
  config.record_problem = [](const exec::WorkerJob& job, std::string_view record) {
    CHECK(job.tag == 7);
    return record.find("after 1") != std::string_view::npos ? std::string("stale record")
                                                            : std::string();
  };
  exec::WorkerJob job = Job({"crash-times", "1", dir.File("count")});
  job.tag = 7;
  const auto results = RunAll(config, {job});
  REQUIRE(results.size() == 1);
  CHECK(results[0].status == exec::JobStatus::kOk);
  CHECK(results[0].attempts == 3);
  CHECK(results[0].record == "ok after 2 crashes\n");
  REQUIRE(results[0].failures.size() == 2);
  CHECK_THAT(results[0].failures[1], Catch::Contains("unusable record: stale record"));
}
