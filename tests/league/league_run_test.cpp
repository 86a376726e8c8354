// End-to-end leagues: the holowalk executable runs leagues whose games are played by the fake
// game worker (tests/support/fake_game.cpp), which answers in milliseconds.

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/sqlite.h"
#include "league_test_support.h"

using league_test::FiveAgentLeague;
using league_test::ReadWhole;
using league_test::RunHolowalk;
using league_test::TempDir;
using league_test::WriteFile;
using nlohmann::json;

namespace {

const std::string kWorker = std::string(" --worker ") + HOLOWALK_FAKE_GAME;

json ReportJson(const std::filesystem::path& dir, const std::string& kind, const std::string& db) {
  const auto r = RunHolowalk(dir, "report " + kind + " --format json --db " + db);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return json::parse(r.out);
}

// Scores and statuses by game id (what must not depend on how the league was run).
std::map<std::int64_t, std::string> Outcomes(const json& games) {
  std::map<std::int64_t, std::string> out;
  for (const auto& g : games["games"]) out[g["game_id"].get<std::int64_t>()] = g["status"].get<std::string>() + " " + g.value("score", json()).dump();
  return out;
}

int Count(const std::string& text, const std::string& word) {
  int n = 0;
  for (auto pos = text.find(word); pos != std::string::npos; pos = text.find(word, pos + 1)) ++n;
  return n;
}

// Starts `holowalk ARGS` in the background (through exec, so the pid is holowalk's).
pid_t Spawn(const std::filesystem::path& dir, const std::string& args, const std::string& env) {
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

// Waits until the background league has logged `games` finished games (or 20 s pass).
void WaitForGames(const std::filesystem::path& dir, int games) {
  const auto start = std::chrono::steady_clock::now();
  while (Count(ReadWhole(dir / "bg.err"), "Finished game") < games) {
    REQUIRE(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

int WaitStatus(pid_t pid) {
  int raw = 0;
  waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

std::int64_t ResultRows(const std::string& db) {
  core::Database d(db, core::DatabaseOptions{.read_only = true, .create = false, .wal = true,
                                             .busy_timeout_ms = 10000});
  const auto rows = d.QueryInt64("SELECT COUNT(*) FROM result").value_or(-1);
  const auto distinct = d.QueryInt64("SELECT COUNT(DISTINCT game_id) FROM result").value_or(-2);
  CHECK(rows == distinct);
  return rows;
}

}  // namespace

TEST_CASE("a five-agent league runs end to end with the fake worker") {
  const auto dir = TempDir("e2e");
  WriteFile(dir / "five.toml", FiveAgentLeague(4, 11));
  const std::string db = (dir / "five.db").string();
  const auto run = RunHolowalk(dir, "league run " + (dir / "five.toml").string() + " --db " + db +
                                        " --jobs 4 --standings-every 10" + kWorker);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(Count(run.err, "Finished game") == 40);  // 10 pairings x 4 games
  CHECK_THAT(run.err, Catch::Contains("40/40 games"));
  CHECK(Count(run.err, "Standings after") >= 4);
  CHECK_THAT(run.out, Catch::Contains("mean goal difference, row minus column"));
  CHECK_THAT(run.out, Catch::Contains("standings (points 3/1/0)"));

  const json cross = ReportJson(dir, "cross", db);
  REQUIRE(cross["cells"].size() == 20);  // 5 x 4 ordered cells
  for (const auto& cell : cross["cells"]) {
    CHECK(cell["games"] == 4);
    CHECK(cell["per_pair"]["n"] == 2);
    CHECK(cell["pairs_with_aborted_game"] == 0);
  }
  // Row minus column is antisymmetric.
  std::map<std::pair<std::string, std::string>, double> mean;
  for (const auto& cell : cross["cells"]) mean[{cell["row"], cell["column"]}] = cell["per_game"]["mean"];
  for (const auto& [key, value] : mean) CHECK(mean.at({key.second, key.first}) == -value);

  const json record = ReportJson(dir, "record", db);
  int wins = 0, losses = 0, ties = 0, goals_for = 0, goals_against = 0;
  for (const auto& r : record["standings"]) {
    CHECK(r["games"] == 16);  // 4 opponents x 4 games
    wins += r["wins"].get<int>();
    losses += r["losses"].get<int>();
    ties += r["ties"].get<int>();
    goals_for += r["goals_for"].get<int>();
    goals_against += r["goals_against"].get<int>();
  }
  CHECK(wins == losses);
  CHECK(wins + ties / 2 == 40);
  CHECK(goals_for == goals_against);

  const json games = ReportJson(dir, "games", db);
  REQUIRE(games["games"].size() == 40);
  for (const auto& g : games["games"]) {
    CHECK(g["status"] == "ok");
    CHECK(g["attempts"] == 1);
    CHECK(g["build"] == "fake_game 1");
    CHECK(g["telemetry"].contains("falls"));
  }

  const auto status = RunHolowalk(dir, "league status --db " + db);
  CHECK(status.status == 0);
  CHECK_THAT(status.out, Catch::Contains("40/40 games finished: 40 ok"));

  for (const char* format : {"text", "markdown", "csv", "latex", "html"}) {
    const auto r = RunHolowalk(dir, std::string("report cross --db ") + db + " --format " + format);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("DynamicAvgRewards"));
  }
  const auto again = RunHolowalk(dir, "league run " + (dir / "five.toml").string() + " --db " + db + kWorker);
  CHECK(again.status == 2);
  CHECK_THAT(again.err, Catch::Contains("league resume --db"));
}

TEST_CASE("crashing, hanging and garbled workers are retried, failures are reported apart") {
  const auto dir = TempDir("faults");
  std::filesystem::create_directories(dir / "state");
  WriteFile(dir / "faults.toml",
            "name = \"faults\"\n"
            "agents = [\"Final\", \"CrashOnce\", \"CrashAlways\", \"HangOnce\", \"GarbageOnce\", \"Exploder\"]\n"
            "format = \"gauntlet\"\nchallenger = \"Final\"\n"
            "games_per_pairing = 2\nhalf_seconds = 300\nprofile = \"fast\"\nseed = 3\n"
            "jobs = 8\ngame_deadline_s = 0.5\nretries = 2\n");
  const std::string db = (dir / "faults.db").string();
  const auto run = RunHolowalk(dir, "league run " + (dir / "faults.toml").string() + " --db " + db + kWorker,
                               "HOLOWALK_FAKE_GAME_STATE=" + (dir / "state").string());
  INFO(run.err);
  CHECK(run.status == 1);  // failed games remain
  CHECK_THAT(run.err, Catch::Contains("2 game(s) failed (listed above: crashes, hangs and bad records were tried 3 times"));

  const json games = ReportJson(dir, "games", db);
  REQUIRE(games["games"].size() == 10);
  std::map<std::string, int> by_opponent_status;
  for (const auto& g : games["games"]) {
    const std::string other = g["left"] == "Final" ? g["right"] : g["left"];
    const std::string error = g["error"].is_null() ? "" : g["error"].get<std::string>();
    INFO(other << ": " << g.dump());
    if (other == "CrashOnce") {
      CHECK(g["status"] == "ok");
      CHECK(g["attempts"] == 2);
      CHECK_THAT(error, Catch::Contains("SIGSEGV"));
    } else if (other == "CrashAlways") {
      CHECK(g["status"] == "failed");
      CHECK(g["attempts"] == 3);
      CHECK(Count(error, "killed by SIGSEGV") == 3);
    } else if (other == "HangOnce") {
      CHECK(g["status"] == "ok");
      CHECK(g["attempts"] == 2);
      CHECK_THAT(error, Catch::Contains("timed out"));
    } else if (other == "GarbageOnce") {
      CHECK(g["status"] == "ok");
      CHECK(g["attempts"] == 2);
      CHECK_THAT(error, Catch::Contains("not JSON"));
    } else if (other == "Exploder") {
      CHECK(g["status"] == "aborted");
      CHECK(g["attempts"] == 1);  // physics: final, never retried
      CHECK_THAT(error, Catch::Contains("physics: NaN"));
    }
  }

  const json record = ReportJson(dir, "record", db);
  for (const auto& r : record["standings"]) {
    if (r["agent"] == "Final") {
      CHECK(r["games"] == 6);  // CrashOnce, HangOnce, GarbageOnce x 2
      CHECK(r["aborted"] == 2);
      CHECK(r["failed"] == 2);
    }
    if (r["agent"] == "CrashAlways" || r["agent"] == "Exploder") {
      CHECK(r["games"] == 0);
      CHECK(r["losses"] == 0);  // neither failure class is a loss
      CHECK(r["wins"] == 0);
    }
  }
  const json cross = ReportJson(dir, "cross", db);
  CHECK(cross["aborted"].size() == 2);
  CHECK(cross["failed"].size() == 2);
  for (const auto& cell : cross["cells"]) {
    if (cell["row"] == "Final" && cell["column"] == "Exploder") {
      CHECK(cell["games"] == 0);
      CHECK(cell["pairs_with_aborted_game"] == 1);
    }
  }
  const auto text = RunHolowalk(dir, "report cross --db " + db);
  CHECK_THAT(text.out, Catch::Contains("Aborted games (physics"));
  CHECK_THAT(text.out, Catch::Contains("Failed games (infrastructure"));
  CHECK_THAT(text.out, Catch::Contains("Final vs Exploder: 1 pair(s) with an aborted game"));

  // Resume plays the failed games again (they fail again: CrashAlways always crashes).
  const auto resume = RunHolowalk(dir, "league resume --db " + db + kWorker);
  CHECK(resume.status == 1);
  CHECK_THAT(resume.err, Catch::Contains("2 to play"));
  CHECK(ResultRows(db) == 10);
}

TEST_CASE("a league killed with SIGKILL or stopped with Ctrl-C resumes to the same tables") {
  const auto dir = TempDir("resume");
  WriteFile(dir / "five.toml", FiveAgentLeague(8, 23));
  const std::string config = (dir / "five.toml").string();

  // The reference: the same league, uninterrupted.
  const std::string reference_db = (dir / "reference.db").string();
  const auto reference = RunHolowalk(dir, "league run " + config + " --db " + reference_db + " --jobs 2" + kWorker);
  INFO(reference.err);
  REQUIRE(reference.status == 0);
  const json cross = ReportJson(dir, "cross", reference_db);
  const json record = ReportJson(dir, "record", reference_db);
  const auto outcomes = Outcomes(ReportJson(dir, "games", reference_db));
  REQUIRE(outcomes.size() == 80);

  for (const int sig : {SIGKILL, SIGINT}) {
    DYNAMIC_SECTION("signal " << sig) {
      const std::string db = (dir / ("stopped-" + std::to_string(sig) + ".db")).string();
      const pid_t pid = Spawn(dir, "league run " + config + " --db " + db + " --jobs 2" + kWorker,
                              "HOLOWALK_FAKE_GAME_DELAY_MS=15");
      WaitForGames(dir, 12);
      kill(pid, sig);
      const int status = WaitStatus(pid);
      const std::string err = ReadWhole(dir / "bg.err");
      INFO(err);
      const std::int64_t stored = ResultRows(db);
      CHECK(stored >= 12);
      CHECK(stored < 80);  // really stopped mid-run
      if (sig == SIGKILL) {
        CHECK(status == 128 + SIGKILL);
      } else {
        CHECK(status == 1);
        CHECK_THAT(err, Catch::Contains("league interrupted"));
        CHECK_THAT(err, Catch::Contains("league resume --db"));
        CHECK(stored == Count(err, "Finished game"));  // nothing finished was lost
      }
      const auto resume = RunHolowalk(dir, "league resume --db " + db + " --jobs 3" + kWorker);
      INFO(resume.err);
      REQUIRE(resume.status == 0);
      CHECK(Count(resume.err, "Finished game") == 80 - stored);  // exactly the missing games
      CHECK(ResultRows(db) == 80);
      CHECK(ReportJson(dir, "cross", db) == cross);
      CHECK(ReportJson(dir, "record", db) == record);
      CHECK(Outcomes(ReportJson(dir, "games", db)) == outcomes);
    }
  }
}

TEST_CASE("league and report command-line errors name the file, the key and what is accepted") {
  const auto dir = TempDir("cli");
  WriteFile(dir / "bad.toml", FiveAgentLeague(4, 1, "formt = \"gauntlet\"\n"));
  const auto bad = RunHolowalk(dir, "league run " + (dir / "bad.toml").string() + " --db " +
                                        (dir / "x.db").string() + kWorker);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains((dir / "bad.toml").string() + ":8"));
  CHECK_THAT(bad.err, Catch::Contains("unknown key `formt`; did you mean `format`"));
  CHECK_FALSE(std::filesystem::exists(dir / "x.db"));

  WriteFile(dir / "good.toml", FiveAgentLeague(4, 1));
  const auto odd = RunHolowalk(dir, "league run " + (dir / "good.toml").string() + " --db " +
                                        (dir / "y.db").string() + " --games-per-pairing 3" + kWorker);
  CHECK(odd.status == 2);
  CHECK_THAT(odd.err, Catch::Contains("--games-per-pairing: `games_per_pairing` = 3 is odd"));

  // With holowalk itself as the worker, the agents are loaded before anything is scheduled.
  WriteFile(dir / "agents.toml", "name = \"a\"\nagents = [\"initial\", \"NoSuchAgent\"]\n"
                                 "format = \"round-robin\"\ngames_per_pairing = 2\n"
                                 "half_seconds = 1\nprofile = \"fast\"\nseed = 1\n");
  const auto agents = RunHolowalk(dir, "league run " + (dir / "agents.toml").string() + " --db " +
                                           (dir / "z.db").string());
  CHECK(agents.status == 2);
  CHECK_THAT(agents.err, Catch::Contains((dir / "agents.toml").string() + ":2: `agents`: 1 of 2 agents cannot play"));
  CHECK_THAT(agents.err, Catch::Contains("agent \"NoSuchAgent\""));
  CHECK_FALSE(std::filesystem::exists(dir / "z.db"));

  const auto missing = RunHolowalk(dir, "league resume --db " + (dir / "none.db").string());
  CHECK(missing.status == 2);
  CHECK_THAT(missing.err, Catch::Contains("no such league store"));

  const auto kind = RunHolowalk(dir, "report speeds --db " + (dir / "none.db").string());
  CHECK(kind.status == 2);
  CHECK_THAT(kind.err, Catch::Contains("none.db") && Catch::Contains("holowalk speed --walk W --db"));
  const auto format = RunHolowalk(dir, "report cross --format markdwn --db " + (dir / "none.db").string());
  CHECK(format.status == 2);
  CHECK_THAT(format.err, Catch::Contains("did you mean `markdown`"));
}
