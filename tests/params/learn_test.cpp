// `holowalk learn` (params/learn.h): checkpoints, resume after a SIGKILL from outside, finished
// runs, and infrastructure-failure scoring. Uses the tiny test task (3.5 s course, 4 x 3).

#include "params/learn.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "core/sqlite.h"
#include "params/evaluation.h"

namespace {

namespace fs = std::filesystem;

const std::string kTinyTask =
    (fs::path(HOLOWALK_SOURCE_DIR) / "tests/params/data/tiny-task.toml").string();

fs::path TempDir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("holowalk-learn-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Run {
  int status = -1;  ///< exit status, or 128 + signal
  std::string err;
};

std::string LearnCommand(const fs::path& dir, const std::string& db) {
  return "cd " + dir.string() + " && exec " + HOLOWALK_BINARY + " learn --task " + kTinyTask +
         " --db " + db + " --out " + db + ".toml --jobs 2 >/dev/null 2>" + db + ".err </dev/null";
}

std::string ReadWhole(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Run Learn(const fs::path& dir, const std::string& db) {
  const int raw = std::system(LearnCommand(dir, db).c_str());
  Run r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.err = ReadWhole(dir / (db + ".err"));
  return r;
}

// Starts the learn of Learn() and SIGKILLs it from outside as soon as it logs its first
// committed generation.
Run LearnKilledAfterFirstGeneration(const fs::path& dir, const std::string& db) {
  const std::string command = LearnCommand(dir, db);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (ReadWhole(dir / (db + ".err")).find("learn: generation 1/") == std::string::npos &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  Run r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.err = ReadWhole(dir / (db + ".err"));
  return r;
}

struct Stored {
  std::vector<std::string> states;  ///< optimiser state after each generation
  std::vector<double> fitnesses;    ///< every candidate, in order
  std::vector<std::string> weights;
};

Stored Read(const fs::path& path) {
  core::DatabaseOptions options;
  options.read_only = true;
  core::Database db(path.string(), options);
  Stored s;
  auto g = db.Prepare(
      "SELECT cmaes_state, next_fw, next_bw, next_sw FROM learn_generation ORDER BY generation");
  while (g.Step()) {
    s.states.push_back(g.ColumnText(0));
    s.weights.push_back(std::to_string(g.ColumnDouble(1)) + std::to_string(g.ColumnDouble(2)) +
                        std::to_string(g.ColumnDouble(3)));
  }
  auto c = db.Prepare("SELECT fitness FROM learn_candidate ORDER BY generation, idx");
  while (c.Step()) s.fitnesses.push_back(c.ColumnDouble(0));
  return s;
}

std::string WalkSection(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const auto at = text.find("[walk]");
  return at == std::string::npos ? std::string() : text.substr(at);
}

// One generation of `task` into `db` with workers that always fail (every candidate scores as
// falling), for the tests of what a store accepts.
params::LearnConfig FailingWorkersConfig(const std::string& task, const fs::path& db) {
  params::LearnConfig config;
  config.task = task;
  config.generations = 1;
  config.db_path = db.string();
  config.worker_argv = {"/bin/false"};
  config.max_attempts = 1;
  config.jobs = 2;
  return config;
}

}  // namespace

TEST_CASE("an interrupted learn resumes and ends exactly as an uninterrupted one") {
  const auto dir = TempDir("resume");
  const Run whole = Learn(dir, "whole.db");
  INFO(whole.err);
  REQUIRE(whole.status == 0);

  // Killed from outside with SIGKILL once it has logged its first committed generation, before
  // the run ends (the next generation takes at least four worker starts).
  const Run killed = LearnKilledAfterFirstGeneration(dir, "split.db");
  INFO(killed.err);
  CHECK(killed.status == 128 + SIGKILL);
  const auto committed = Read(dir / "split.db").states.size();
  CHECK(committed >= 1);
  REQUIRE(committed < 3);
  CHECK_FALSE(fs::exists(dir / "split.db.toml"));

  const Run resumed = Learn(dir, "split.db");
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK(resumed.err.find(fmt::format("resuming after generation {}", committed)) !=
        std::string::npos);

  const Stored a = Read(dir / "whole.db");
  const Stored b = Read(dir / "split.db");
  REQUIRE(a.states.size() == 3);
  CHECK(a.states == b.states);  // bit-exact optimiser states (hex floats)
  CHECK(a.fitnesses == b.fitnesses);
  CHECK(a.weights == b.weights);
  CHECK(a.fitnesses.size() == 12);
  const std::string walk = WalkSection(dir / "whole.db.toml");
  CHECK_FALSE(walk.empty());
  CHECK(walk == WalkSection(dir / "split.db.toml"));

  // Every stored candidate re-runs from its recorded values and seed to the same fitness, in
  // this process (the worker computed it in another one), and the learner's fitness (weights
  // applied by ScoreGeneration) equals the worker's record.
  {
    core::DatabaseOptions options;
    options.read_only = true;
    core::Database db((dir / "whole.db").string(), options);
    const auto task = params::LoadTask(kTinyTask);
    auto q = db.Prepare(
        "SELECT c.seed, c.values_json, c.fitness, c.record_fitness, g.weights_fw, g.weights_bw, "
        "g.weights_sw FROM learn_candidate c JOIN learn_generation g USING (generation) WHERE "
        "c.generation = 2");
    int rows = 0;
    while (q.Step()) {
      ++rows;
      params::EvaluationJob job;
      job.task = kTinyTask;
      job.seed = q.ColumnUint64(0);
      job.trials = task.trials;
      job.values.emplace();
      const auto values = nlohmann::json::parse(q.ColumnText(1));
      for (const auto& [key, value] : values.items())
        (*job.values)[key] = value.get<double>();
      job.weights = params::RewardWeights{q.ColumnDouble(4), q.ColumnDouble(5), q.ColumnDouble(6)};
      CHECK(q.ColumnDouble(2) == q.ColumnDouble(3));
      CHECK(params::Evaluate(task, job).fitness == q.ColumnDouble(2));
    }
    CHECK(rows == 4);
  }

  // A finished run says so and changes nothing.
  const Run again = Learn(dir, "whole.db");
  CHECK(again.status == 0);
  CHECK(again.err.find("is finished") != std::string::npos);
  CHECK(Read(dir / "whole.db").states == a.states);
  fs::remove_all(dir);
}

TEST_CASE("a store of another run is refused") {
  const auto dir = TempDir("mismatch");
  params::LearnConfig config = FailingWorkersConfig(kTinyTask, dir / "x.db");
  std::ostringstream log;
  params::RunLearn(config, log);
  config.seed = 99;
  CHECK_THROWS_WITH(params::RunLearn(config, log), Catch::Contains("seed"));
  fs::remove_all(dir);
}

TEST_CASE("candidates whose workers fail score as falling on every segment") {
  const auto dir = TempDir("infra");
  params::LearnConfig config;
  config.task = kTinyTask;
  config.generations = 1;
  config.db_path = (dir / "f.db").string();
  config.worker_argv = {"/bin/false"};  // exit 1: an infrastructure failure, retried
  config.max_attempts = 2;
  config.jobs = 2;
  std::ostringstream log;
  const auto summary = params::RunLearn(config, log);
  CHECK(summary.generations_done == 1);
  const auto task = params::LoadTask(kTinyTask);
  params::EvaluationJob job;
  job.seed = 1;
  job.trials = task.trials;
  const double all_fallen = params::AllFallenRecord(task, job, "failed", "").fitness;
  CHECK(all_fallen == Approx((7.0 / 124.1) * -5.0 * 4));
  core::Database db(config.db_path);
  auto q = db.Prepare("SELECT status, fitness, attempts FROM learn_candidate");
  int rows = 0;
  while (q.Step()) {
    ++rows;
    CHECK(q.ColumnText(0) == "failed");
    CHECK(q.ColumnDouble(1) == all_fallen);
    CHECK(q.ColumnInt64(2) == 2);
  }
  CHECK(rows == task.population);
  CHECK(log.str().find("scored as falling on every segment") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a run records its fixed sets and refuses to resume when one changed") {
  const auto dir = TempDir("fixed");
  const fs::path data = fs::path(HOLOWALK_SOURCE_DIR) / "tests/params/data";
  fs::copy_file(data / "tiny-course.toml", dir / "tiny-course.toml");
  const fs::path sprint = dir / "fixed-sprint.toml";
  fs::copy_file(fs::path(HOLOWALK_SOURCE_DIR) / "params/sets/initial.toml", sprint);
  {
    std::ifstream in(kTinyTask);
    std::stringstream text;
    text << in.rdbuf() << "\n[fixed]\nsprint = \"" << sprint.string() << "\"\n";
    std::ofstream(dir / "task.toml") << text.str();
  }
  params::LearnConfig config = FailingWorkersConfig((dir / "task.toml").string(), dir / "x.db");
  std::ostringstream log;
  params::RunLearn(config, log);
  {
    core::DatabaseOptions options;
    options.read_only = true;
    core::Database db(config.db_path, options);
    auto q = db.Prepare("SELECT role, set_name, length(set_hash) FROM learn_fixed_set");
    REQUIRE(q.Step());
    CHECK(q.ColumnText(0) == "sprint");
    CHECK(q.ColumnText(1) == sprint.string());
    CHECK(q.ColumnInt64(2) > 0);
    CHECK_FALSE(q.Step());
  }
  // The same set again resumes; a changed one is refused and nothing is written.
  config.generations = 2;
  CHECK_NOTHROW(params::RunLearn(config, log));
  {
    std::ifstream in(sprint);
    std::stringstream text;
    text << in.rdbuf();
    std::string changed = text.str();
    const auto at = changed.find("max_step_x_mm = 50");
    REQUIRE(at != std::string::npos);
    changed.replace(at, 18, "max_step_x_mm = 51");
    std::ofstream(sprint) << changed;
  }
  config.generations = 3;
  CHECK_THROWS_WITH(params::RunLearn(config, log), Catch::Contains("fixed sprint set"));
  CHECK(Read(config.db_path).states.size() == 2);
  fs::remove_all(dir);
}
