// The Slurm back-end end to end (league/runner.h, exec/slurm.h): each test case starts a
// single-node Slurm cluster with scripts/slurm-local (installing Slurm when it is missing),
// plays leagues with the fake game worker and a tiny learning run through it, and checks the
// result files the array tasks wrote and the stores, against the local back-end. The cluster is
// stopped by PID afterwards. Where Slurm cannot be installed the cases say SKIPPED and pass.
// Test cases share one lock file, so their clusters (fixed test ports) never overlap.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "exec/slurm.h"
#include "core/sqlite.h"
#include "league_test_support.h"

using league_test::FiveAgentLeague;
using league_test::ReadWhole;
using league_test::RunHolowalk;
using league_test::TempDir;
using league_test::WriteFile;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kWorker = std::string(" --worker ") + HOLOWALK_FAKE_GAME;
const std::string kFast = " --slurm-lost-grace 1 --slurm-status-interval 2";

// The cluster script; HOLOWALK_SLURM_LOCAL names another (to try the skip path by hand).
std::string ClusterScript() {
  const char* script = std::getenv("HOLOWALK_SLURM_LOCAL");
  return script ? script : std::string(HOLOWALK_SOURCE_DIR) + "/scripts/slurm-local";
}

// A single-node cluster for the life of this test process.
class Cluster {
 public:
  Cluster() {
    lock_fd_ = ::open("/tmp/holowalk-slurm-test.lock", O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (lock_fd_ >= 0) ::flock(lock_fd_, LOCK_EX);
    dir_ = TempDir("slurm-cluster");
    // Ports of their own, so a cluster already running on this machine is left alone.
    const std::string command = "HOLOWALK_SLURMCTLD_PORT=16817 HOLOWALK_SLURMD_PORT=16818 " +
                                ClusterScript() + " start " +
                                dir_.string() + " >" + (dir_ / "start.out").string() + " 2>" +
                                (dir_ / "start.err").string();
    const int raw = std::system(command.c_str());
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    if (status_ == 0) ::setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);
  }
  ~Cluster() {
    const std::string command = ClusterScript() + " stop " +
                                dir_.string() + " >/dev/null 2>&1";
    [[maybe_unused]] const int raw = std::system(command.c_str());
    if (lock_fd_ >= 0) ::close(lock_fd_);
  }
  bool up() const { return status_ == 0; }
  bool cannot_install() const { return status_ == 77; }
  std::string log() const { return ReadWhole(dir_ / "start.err"); }

 private:
  fs::path dir_;
  int status_ = -1;
  int lock_fd_ = -1;
};

// Starts the cluster once per process; false (after saying SKIPPED) where Slurm cannot be had.
bool ClusterUp() {
  static Cluster cluster;
  if (cluster.cannot_install()) {
    WARN("SKIPPED: Slurm cannot be installed on this machine: " << cluster.log());
    return false;
  }
  INFO(cluster.log());
  REQUIRE(cluster.up());
  return true;
}

json ReportJson(const fs::path& dir, const std::string& kind, const std::string& db) {
  const auto r = RunHolowalk(dir, "report " + kind + " --format json --db " + db);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return json::parse(r.out);
}

std::map<std::int64_t, std::string> Outcomes(const json& games) {
  std::map<std::int64_t, std::string> out;
  for (const auto& g : games["games"])
    out[g["game_id"].get<std::int64_t>()] =
        g["status"].get<std::string>() + " " + g.value("score", json()).dump();
  return out;
}

int Count(const std::string& text, const std::string& word) {
  int n = 0;
  for (auto pos = text.find(word); pos != std::string::npos; pos = text.find(word, pos + 1)) ++n;
  return n;
}

pid_t Spawn(const fs::path& dir, const std::string& args, const std::string& env) {
  const std::string command = "exec env " + env + " " + HOLOWALK_BINARY + " " + args + " >" +
                              (dir / "bg.out").string() + " 2>" + (dir / "bg.err").string() +
                              " </dev/null";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int WaitStatus(pid_t pid) {
  int raw = 0;
  waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

template <typename Done>
void WaitFor(Done done, double seconds, const std::string& what) {
  const auto start = std::chrono::steady_clock::now();
  while (!done()) {
    INFO("waiting for " << what);
    REQUIRE(std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// The array job id from "Slurm: submitted N task(s) as array job ID".
std::string FirstArrayJob(const std::string& log) {
  const std::string marker = "as array job ";
  const auto at = log.find(marker);
  if (at == std::string::npos) return {};
  const auto start = at + marker.size();
  return log.substr(start, log.find_first_not_of("0123456789", start) - start);
}

std::string QueueOf(const std::string& array_job) {
  return exec::RunProgram({"squeue", "-h", "-r", "-j", array_job, "-o", "%i %T"}).out;
}

// PIDs of running array tasks (`holowalk slurm-task MANIFEST`) whose manifest lies in `dir`.
std::vector<pid_t> TaskRunners(const fs::path& dir) {
  std::vector<pid_t> out;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = ReadWhole(entry.path() / "cmdline");
    for (auto& c : cmdline)
      if (c == '\0') c = ' ';
    if (cmdline.find(" slurm-task ") != std::string::npos &&
        cmdline.find(dir.string()) != std::string::npos)
      out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

// Every result file of a league, by game id: (exit code, record) per attempt.
std::map<std::int64_t, std::vector<exec::SlurmResult>> ResultFiles(const std::string& db) {
  std::map<std::int64_t, std::vector<exec::SlurmResult>> out;
  for (auto& r : exec::ReadSlurmResults(db + ".results", "game-"))
    out[static_cast<std::int64_t>(r.tag)].push_back(r);
  return out;
}

// The stored scores agree with the result files the tasks wrote: one usable file per game.
void CheckFilesMatchStore(const fs::path& dir, const std::string& db, int games) {
  const auto files = ResultFiles(db);
  const json stored = ReportJson(dir, "games", db);
  REQUIRE(stored["games"].size() == static_cast<std::size_t>(games));
  for (const auto& g : stored["games"]) {
    const std::int64_t id = g["game_id"].get<std::int64_t>();
    INFO("game " << id);
    REQUIRE(files.count(id) == 1);
    int usable = 0;
    for (const auto& f : files.at(id)) {
      if (f.exit_code != 0) continue;
      ++usable;
      const json record = json::parse(f.record);
      CHECK(record["seed"] == g["seed"]);
      CHECK(record["score"] == g["score"]);
      CHECK(record["left"]["agent"] == g["left"]);
    }
    CHECK(usable == 1);  // finished work is never played again
  }
}

std::int64_t OpenTasks(const std::string& db) {
  core::Database d(db, core::DatabaseOptions{.read_only = true, .create = false, .wal = true,
                                             .busy_timeout_ms = 10000});
  return d.QueryInt64("SELECT COUNT(*) FROM slurm_task t WHERE t.game_id NOT IN (SELECT game_id "
                      "FROM result)")
      .value_or(-1);
}

struct Reference {
  json cross, record;
  std::map<std::int64_t, std::string> outcomes;
};

Reference LocalReference(const fs::path& dir, const std::string& config) {
  const std::string db = (dir / "local.db").string();
  // No --jobs: it is part of the stored config (and its hash), which the tables show.
  const auto run = RunHolowalk(dir, "league run " + config + " --db " + db + kWorker);
  INFO(run.err);
  REQUIRE(run.status == 0);
  Reference r{ReportJson(dir, "cross", db), ReportJson(dir, "record", db),
              Outcomes(ReportJson(dir, "games", db))};
  REQUIRE(r.outcomes.size() == 20);
  return r;
}

void CheckSameTables(const fs::path& dir, const std::string& db, const Reference& ref) {
  CHECK(ReportJson(dir, "cross", db) == ref.cross);
  CHECK(ReportJson(dir, "record", db) == ref.record);
  CHECK(Outcomes(ReportJson(dir, "games", db)) == ref.outcomes);
}

}  // namespace

TEST_CASE("a league on Slurm gives the local tables and collecting it twice or cancelling it changes nothing") {
  if (!ClusterUp()) return;
  const auto dir = TempDir("slurm-tables");
  WriteFile(dir / "five.toml", FiveAgentLeague(2, 31));  // 10 pairings x 2 games = 20
  const std::string config = (dir / "five.toml").string();
  const Reference ref = LocalReference(dir, config);

  // The same league through the cluster, throttled to 2 running tasks.
  const std::string db = (dir / "slurm.db").string();
  const auto run = RunHolowalk(dir, "league run " + config + " --db " + db +
                                        " --backend slurm --max-running 2 --partition debug "
                                        "--sbatch-option=--comment=holowalk-test" + kFast + kWorker);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.err, Catch::Contains("on Slurm (at most 2 running"));
  {
    // The submission as Slurm saw it: throttle, partition, extra option, and the time limit
    // from the league's game_deadline_s (3600 s: 60 min, plus one).
    const std::string job = FirstArrayJob(run.err);
    const std::string shown = exec::RunProgram({"scontrol", "-o", "show", "job", job + "_0"}).out;
    INFO(shown);
    CHECK_THAT(shown, Catch::Contains("ArrayTaskThrottle=2"));
    CHECK_THAT(shown, Catch::Contains("Partition=debug"));
    CHECK_THAT(shown, Catch::Contains("Comment=holowalk-test"));
    CHECK_THAT(shown, Catch::Contains("TimeLimit=01:01:00"));
  }
  CHECK_THAT(run.err, Catch::Contains("Slurm: submitted 20 task(s) as array job"));
  CHECK(Count(run.err, "Finished game") == 20);
  CheckFilesMatchStore(dir, db, 20);
  CheckSameTables(dir, db, ref);

  // Collecting merges nothing new, twice.
  for (int i = 0; i < 2; ++i) {
    const auto collect = RunHolowalk(dir, "league collect --db " + db);
    INFO(collect.out << collect.err);
    CHECK(collect.status == 0);
    CHECK_THAT(collect.out, Catch::Contains("0 result(s) merged, 20 already stored"));
    CheckSameTables(dir, db, ref);
  }

  // Records that do not answer the schedule are rejected and reported, and change nothing.
  const auto files = ResultFiles(db);
  {
    json foreign = json::parse(ReadWhole(files.at(4).front().path));
    foreign["key"] = "game-5";
    foreign["tag"] = 5;  // game 4's record (its seed) filed as game 5
    WriteFile(dir / "slurm.db.results" / "game-5.999_0.json", foreign.dump());
    foreign["key"] = "game-777";
    foreign["tag"] = 777;  // not in the schedule
    WriteFile(dir / "slurm.db.results" / "game-777.999_1.json", foreign.dump());
    const auto collect = RunHolowalk(dir, "league collect --db " + db);
    INFO(collect.out << collect.err);
    CHECK(collect.status == 1);
    CHECK_THAT(collect.out, Catch::Contains("2 rejected"));
    CHECK_THAT(collect.out, Catch::Contains("rejected game-5.999_0.json: does not answer game 5"));
    CHECK_THAT(collect.out, Catch::Contains("rejected game-777.999_1.json: game id 777 is not in the schedule"));
    CheckSameTables(dir, db, ref);
    fs::remove(dir / "slurm.db.results" / "game-5.999_0.json");
    fs::remove(dir / "slurm.db.results" / "game-777.999_1.json");
  }

  // Ctrl-C cancels the league's queued and running tasks; a resume finishes the league.
  const std::string db2 = (dir / "cancelled.db").string();
  const pid_t pid = Spawn(dir, "league run " + config + " --db " + db2 +
                                   " --backend slurm --max-running 2" + kFast + kWorker,
                          "HOLOWALK_FAKE_GAME_DELAY_MS=400");
  WaitFor([&] { return Count(ReadWhole(dir / "bg.err"), "Finished game") >= 2; }, 60,
          "two games of the league to be cancelled");
  const std::string array_job = FirstArrayJob(ReadWhole(dir / "bg.err"));
  REQUIRE_FALSE(array_job.empty());
  kill(pid, SIGINT);
  const int status = WaitStatus(pid);
  const std::string err = ReadWhole(dir / "bg.err");
  INFO(err);
  CHECK(status == 1);
  CHECK_THAT(err, Catch::Contains("league interrupted"));
  WaitFor([&] { return QueueOf(array_job).empty(); }, 10, "the cancelled tasks to leave the queue");
  CHECK(OpenTasks(db2) == 0);  // nothing left to wait for
  const auto resume = RunHolowalk(dir, "league resume --db " + db2 + " --backend slurm" + kFast + kWorker);
  INFO(resume.err);
  REQUIRE(resume.status == 0);
  CheckSameTables(dir, db2, ref);
}

TEST_CASE("a killed Slurm task is resubmitted and a killed campaign resumes without replaying finished games") {
  if (!ClusterUp()) return;
  const auto dir = TempDir("slurm-kill");
  WriteFile(dir / "five.toml", FiveAgentLeague(2, 47));
  const std::string config = (dir / "five.toml").string();
  const Reference ref = LocalReference(dir, config);

  const std::string db = (dir / "slurm.db").string();
  const pid_t pid = Spawn(dir, "league run " + config + " --db " + db +
                                   " --backend slurm --max-running 2" + kFast + kWorker,
                          "HOLOWALK_FAKE_GAME_DELAY_MS=600");
  // Kill one array task (the task runner, and with it its game) while it runs: it leaves no
  // result file, Slurm reports it failed, and the campaign submits the game again.
  std::vector<pid_t> runners;
  WaitFor([&] { return !(runners = TaskRunners(dir / "slurm.db.results")).empty(); }, 60,
          "an array task to run");
  kill(runners.front(), SIGKILL);
  WaitFor([&] { return Count(ReadWhole(dir / "bg.err"), "Slurm: submitted 1 task(s)") >= 1; }, 60,
          "the killed game to be resubmitted");
  WaitFor([&] { return Count(ReadWhole(dir / "bg.err"), "Finished game") >= 6; }, 60,
          "six games to finish");
  // Now the campaign itself dies; its tasks stay queued or running on the cluster.
  kill(pid, SIGKILL);
  CHECK(WaitStatus(pid) == 128 + SIGKILL);
  const std::string first = ReadWhole(dir / "bg.err");
  INFO(first);
  CHECK(OpenTasks(db) > 0);

  const auto resume =
      RunHolowalk(dir, "league resume --db " + db + " --backend slurm --max-running 2" + kFast + kWorker,
                  "HOLOWALK_FAKE_GAME_DELAY_MS=600");
  INFO(resume.err);
  REQUIRE(resume.status == 0);
  CHECK_THAT(resume.err, Catch::Contains("submitted earlier for games without a result"));
  CHECK(Count(resume.err, "Slurm: submitted") == 0);  // it waited for them instead
  CheckFilesMatchStore(dir, db, 20);
  CheckSameTables(dir, db, ref);

  // The killed attempt is on record: one game took two attempts, its first left no file.
  const json games = ReportJson(dir, "games", db);
  int retried = 0;
  for (const auto& g : games["games"]) retried += g["attempts"].get<int>() == 2;
  CHECK(retried == 1);
  CHECK_THAT(first, Catch::Contains("Finished game"));
  int failed_attempts = 0;
  for (const auto& [id, fs_] : ResultFiles(db)) failed_attempts += static_cast<int>(fs_.size()) - 1;
  CHECK(failed_attempts == 0);  // the killed task wrote nothing

  // Collecting twice changes nothing.
  for (int i = 0; i < 2; ++i) {
    const auto collect = RunHolowalk(dir, "league collect --db " + db);
    INFO(collect.out);
    CHECK(collect.status == 0);
    CHECK_THAT(collect.out, Catch::Contains("0 result(s) merged, 20 already stored"));
  }
  CheckSameTables(dir, db, ref);
}

TEST_CASE("crashing and hanging and garbled games on Slurm are retried and recorded as the local back-end records them") {
  if (!ClusterUp()) return;
  const auto dir = TempDir("slurm-faults");
  WriteFile(dir / "faults.toml",
            "name = \"faults\"\n"
            "agents = [\"Final\", \"CrashOnce\", \"CrashAlways\", \"HangOnce\", \"GarbageOnce\", \"Exploder\"]\n"
            "format = \"gauntlet\"\nchallenger = \"Final\"\n"
            "games_per_pairing = 2\nhalf_seconds = 300\nprofile = \"fast\"\nseed = 3\n"
            "jobs = 8\ngame_deadline_s = 0.5\nretries = 2\n");
  const std::string config = (dir / "faults.toml").string();
  // What a game came to, by id: status, attempts, score, and the kinds of failure on record.
  const auto summary = [&](const std::string& db) {
    std::map<std::int64_t, std::string> out;
    const json games = ReportJson(dir, "games", db);
    for (const auto& g : games["games"]) {
      const std::string error = g["error"].is_null() ? "" : g["error"].get<std::string>();
      std::string kinds;
      for (const char* kind : {"SIGSEGV", "timed out", "not JSON", "physics"})
        kinds += std::to_string(Count(error, kind)) + " ";
      out[g["game_id"].get<std::int64_t>()] = g["status"].get<std::string>() + " " +
                                               g["attempts"].dump() + " " +
                                               g.value("score", json()).dump() + " " + kinds;
    }
    return out;
  };
  fs::create_directories(dir / "state-local");
  fs::create_directories(dir / "state-slurm");
  const auto local = RunHolowalk(dir, "league run " + config + " --db " + (dir / "local.db").string() + kWorker,
                                 "HOLOWALK_FAKE_GAME_STATE=" + (dir / "state-local").string());
  INFO(local.err);
  CHECK(local.status == 1);  // two games failed on every attempt
  const std::string db = (dir / "slurm.db").string();
  const auto slurm = RunHolowalk(dir, "league run " + config + " --db " + db + " --backend slurm" + kFast + kWorker,
                                 "HOLOWALK_FAKE_GAME_STATE=" + (dir / "state-slurm").string());
  INFO(slurm.err);
  CHECK(slurm.status == 1);
  CHECK_THAT(slurm.err, Catch::Contains("2 game(s) failed"));
  const auto expected = summary((dir / "local.db").string());
  REQUIRE(expected.size() == 10);
  CHECK(summary(db) == expected);
  // One result file per attempt: 2 + 3 + 2 + 2 + 1 attempts per side-swapped pair.
  int files = 0;
  for (const auto& [id, attempts] : ResultFiles(db)) files += static_cast<int>(attempts.size());
  CHECK(files == 2 * (2 + 3 + 2 + 2 + 1));
}

namespace {

struct LearnStored {
  std::vector<std::string> states;
  std::vector<double> fitnesses;
};

LearnStored ReadLearn(const std::string& path) {
  core::Database db(path, core::DatabaseOptions{.read_only = true, .create = false, .wal = true,
                                                .busy_timeout_ms = 10000});
  LearnStored s;
  auto g = db.Prepare("SELECT cmaes_state FROM learn_generation ORDER BY generation");
  while (g.Step()) s.states.push_back(g.ColumnText(0));
  auto c = db.Prepare("SELECT fitness FROM learn_candidate ORDER BY generation, idx");
  while (c.Step()) s.fitnesses.push_back(c.ColumnDouble(0));
  return s;
}

}  // namespace

TEST_CASE("a learning run through Slurm ends as the same seed run locally") {
  if (!ClusterUp()) return;
  const auto dir = TempDir("slurm-learn");
  const std::string task = std::string(HOLOWALK_SOURCE_DIR) + "/tests/params/data/tiny-task.toml";
  const std::string common = "learn --task " + task + " --generations 2 --seed 11";
  const auto local = RunHolowalk(dir, common + " --jobs 2 --db " + (dir / "local.db").string() +
                                          " --out " + (dir / "local.toml").string());
  INFO(local.err);
  REQUIRE(local.status == 0);
  const auto slurm = RunHolowalk(dir, common + " --backend slurm --max-running 2 --slurm-lost-grace 1 --db " +
                                          (dir / "slurm.db").string() + " --out " +
                                          (dir / "slurm.toml").string());
  INFO(slurm.err);
  REQUIRE(slurm.status == 0);
  CHECK_THAT(slurm.err, Catch::Contains("evaluations run on Slurm"));
  CHECK(slurm.out == local.out);  // the summary line: generations, evaluations, best fitness

  const LearnStored a = ReadLearn((dir / "local.db").string());
  const LearnStored b = ReadLearn((dir / "slurm.db").string());
  REQUIRE(a.states.size() == 2);
  CHECK(a.states == b.states);
  CHECK(a.fitnesses == b.fitnesses);
  const std::string walk_a = ReadWhole(dir / "local.toml");
  const std::string walk_b = ReadWhole(dir / "slurm.toml");
  CHECK(walk_a.substr(walk_a.find("[walk]")) == walk_b.substr(walk_b.find("[walk]")));

  // The evaluations' records came from the array tasks' result files.
  int files = 0;
  for (int g = 0; g < 2; ++g) {
    for (const auto& r : exec::ReadSlurmResults((dir / "slurm.db.results").string(),
                                                "gen-" + std::to_string(g) + "-cand-")) {
      ++files;
      CHECK(r.exit_code == 0);
      CHECK(json::parse(r.record)["index"] == static_cast<int>(r.tag));
    }
  }
  CHECK(files == 8);  // 2 generations x population 4

  // Killed in the middle of generation 1, the run resumes with the same command: it waits for
  // the evaluations still queued or running, takes the finished ones from their files, and
  // ends as the uninterrupted run did.
  const std::string killed = (dir / "killed.db").string();
  const std::string again = common + " --backend slurm --max-running 1 --slurm-lost-grace 1 --db " + killed;
  const pid_t pid = Spawn(dir, again, "HOLOWALK_UNUSED=1");
  WaitFor([&] { return !exec::ReadSlurmResults(killed + ".results", "gen-0-cand-").empty(); }, 60,
          "the first evaluation's result file");
  kill(pid, SIGKILL);
  CHECK(WaitStatus(pid) == 128 + SIGKILL);
  const auto resumed = RunHolowalk(dir, again);
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  const LearnStored c = ReadLearn(killed);
  CHECK(c.states == a.states);
  CHECK(c.fitnesses == a.fitnesses);
  // Every evaluation ran once: one result file per candidate, none submitted twice.
  for (int g = 0; g < 2; ++g) {
    std::map<std::uint64_t, int> per_candidate;
    for (const auto& r : exec::ReadSlurmResults(killed + ".results", "gen-" + std::to_string(g) + "-cand-"))
      ++per_candidate[r.tag];
    CHECK(per_candidate.size() == 4);
    for (const auto& [candidate, count] : per_candidate) CHECK(count == 1);
  }
}
