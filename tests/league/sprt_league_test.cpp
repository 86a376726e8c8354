// Leagues with a sequential test per pairing ([sprt] / --sprt), played by the fake game worker
// (tests/support/fake_game.cpp: goals are Poisson with a mean hashed from the agent's name, so
// Final 0.96, FaceForward 1.20, DynamicRewards 0.38 goals per game, plus 0.15 for the left side).

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/sqlite.h"
#include "league_test_support.h"

using league_test::ReadWhole;
using league_test::RunHolowalk;
using league_test::TempDir;
using league_test::WriteFile;
using nlohmann::json;

namespace {

const std::string kWorker = std::string(" --worker ") + HOLOWALK_FAKE_GAME;

// Three agents, 100 pairs per pairing at most; H0: <= 0, H1: >= 0.5 goals per game.
std::string ThreeAgentLeague(const std::string& sprt) {
  return "name = \"three\"\n"
         "agents = [\"Final\", \"FaceForward\", \"DynamicRewards\"]\n"
         "format = \"round-robin\"\n"
         "games_per_pairing = 200\n"
         "half_seconds = 300\n"
         "profile = \"fast\"\n"
         "seed = 7\n" + sprt;
}

const std::string kSprt = "[sprt]\nd0_goals = 0.0\nd1_goals = 0.5\nalpha = 0.05\nbeta = 0.05\n";

json PairsJson(const std::filesystem::path& dir, const std::string& db, const std::string& extra = "") {
  const auto r = RunHolowalk(dir, "report pairs --format json --db " + db + extra);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return json::parse(r.out);
}

// The sequential tests of a pairs report: pairing -> its sprt object.
std::map<std::string, json> Tests(const json& pairs) {
  std::map<std::string, json> out;
  for (const auto& p : pairs["pairings"]) {
    json t = p["sprt"];
    t.erase("games_stored_uncounted");  // depends on what was in flight, not on the decision
    out[p["agent"].get<std::string>() + " vs " + p["opponent"].get<std::string>()] = t;
  }
  return out;
}

std::int64_t Query(const std::string& db, const std::string& sql) {
  core::Database d(db, core::DatabaseOptions{.read_only = true, .create = false, .wal = true,
                                             .busy_timeout_ms = 10000});
  return d.QueryInt64(sql).value_or(-1);
}

int Count(const std::string& text, const std::string& word) {
  int n = 0;
  for (auto pos = text.find(word); pos != std::string::npos; pos = text.find(word, pos + 1)) ++n;
  return n;
}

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

}  // namespace

TEST_CASE("an SPRT league stops each pairing when its test decides") {
  const auto dir = TempDir("sprt-run");
  WriteFile(dir / "three.toml", ThreeAgentLeague(kSprt));
  const std::string db = (dir / "three.db").string();
  const auto r = RunHolowalk(dir, "league run " + (dir / "three.toml").string() + " --db " + db +
                                      " --jobs 2" + kWorker);
  INFO(r.err);
  REQUIRE(r.status == 0);
  // fastchess-style lines: which hypothesis, after how many pairs, the LLR and its bounds.
  CHECK(Count(r.err, "SPRT ") == 3);
  CHECK_THAT(r.err, Catch::Contains("SPRT Final vs DynamicRewards: H1 accepted (difference >= +0.50 goals per game) after"));
  CHECK_THAT(r.err, Catch::Contains("SPRT FaceForward vs DynamicRewards: H1 accepted"));
  CHECK_THAT(r.err, Catch::Contains("(-2.94, 2.94) [+0.00, +0.50]"));
  const auto tests = Tests(PairsJson(dir, db));
  REQUIRE(tests.size() == 3);
  int counted = 0;
  for (const auto& [name, t] : tests) {
    INFO(name << ": " << t.dump());
    CHECK((t["outcome"] == "H0" || t["outcome"] == "H1"));
    CHECK(t["pairs_counted"].get<int>() >= 8);   // the minimum before a decision
    CHECK(t["pairs_counted"].get<int>() < 100);  // well before the cap
    const double llr = t["llr"].get<double>();
    CHECK((llr >= t["upper_bound"].get<double>() || llr <= t["lower_bound"].get<double>()));
    counted += 2 * t["pairs_counted"].get<int>();
  }
  // Final (0.96) against FaceForward (1.20): the difference is below 0: H0.
  CHECK(tests.at("Final vs FaceForward")["outcome"] == "H0");
  // Games after a decision never started, except those already running (2 jobs).
  const std::int64_t stored = Query(db, "SELECT COUNT(*) FROM result");
  CHECK(stored >= counted);
  CHECK(stored <= counted + 3 * 2 * 2);
  CHECK(stored < 600);
  // The stored state says the same; `league status` prints it; resume plays nothing.
  CHECK(Query(db, "SELECT COUNT(*) FROM sprt WHERE outcome IN ('H0', 'H1')") == 3);
  const auto status = RunHolowalk(dir, "league status --db " + db);
  CHECK(Count(status.out, "SPRT ") == 3);
  const auto resume = RunHolowalk(dir, "league resume --db " + db + kWorker);
  INFO(resume.err);
  CHECK(resume.status == 0);
  CHECK_THAT(resume.err, Catch::Contains("0 to play"));
  CHECK(Query(db, "SELECT COUNT(*) FROM result") == stored);
}

TEST_CASE("the live test decides as the test replayed on the full league's pairs") {
  const auto dir = TempDir("sprt-replay");
  WriteFile(dir / "full.toml", ThreeAgentLeague(""));
  WriteFile(dir / "sprt.toml", ThreeAgentLeague(""));
  const std::string full = (dir / "full.db").string();
  const std::string live = (dir / "live.db").string();
  REQUIRE(RunHolowalk(dir, "league run " + (dir / "full.toml").string() + " --db " + full +
                               " --jobs 2 --standings-every 0" + kWorker).status == 0);
  // --sprt-d1 implies --sprt; the other keys take their defaults (d0 0, alpha = beta = 0.05).
  const auto r = RunHolowalk(dir, "league run " + (dir / "sprt.toml").string() + " --db " + live +
                                      " --jobs 3 --sprt-d1 0.5" + kWorker);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(Tests(PairsJson(dir, live)) == Tests(PairsJson(dir, full, " --sprt-d0 0 --sprt-d1 0.5")));
  const json replay = PairsJson(dir, full, " --sprt-d0 0 --sprt-d1 0.5");
  CHECK(replay["sprt"]["replayed"] == true);
  CHECK(replay["pairings"][0]["sprt"]["games_stored_uncounted"].get<int>() > 0);
}

TEST_CASE("an SPRT league killed mid-pairing resumes to exactly the same decisions") {
  const auto dir = TempDir("sprt-kill");
  WriteFile(dir / "three.toml", ThreeAgentLeague(kSprt));
  const std::string config = (dir / "three.toml").string();
  const std::string reference = (dir / "reference.db").string();
  REQUIRE(RunHolowalk(dir, "league run " + config + " --db " + reference + " --jobs 2" + kWorker).status == 0);
  const auto expected = Tests(PairsJson(dir, reference));

  for (const int kill_after : {6, 30}) {
    DYNAMIC_SECTION("killed after " << kill_after << " games") {
      const std::string db = (dir / ("killed-" + std::to_string(kill_after) + ".db")).string();
      const pid_t pid = Spawn(dir, "league run " + config + " --db " + db + " --jobs 2" + kWorker,
                              "HOLOWALK_FAKE_GAME_DELAY_MS=20");
      const auto start = std::chrono::steady_clock::now();
      while (Count(ReadWhole(dir / "bg.err"), "Finished game") < kill_after) {
        REQUIRE(std::chrono::steady_clock::now() - start < std::chrono::seconds(30));
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      kill(pid, SIGKILL);  // from outside, at an arbitrary moment
      int raw = 0;
      waitpid(pid, &raw, 0);
      CHECK(WIFSIGNALED(raw));
      // Really in the middle: some pairing was still undecided when it died.
      CHECK(Query(db, "SELECT COUNT(*) FROM sprt WHERE outcome = 'running'") > 0);
      const auto resume = RunHolowalk(dir, "league resume --db " + db + " --jobs 3" + kWorker);
      INFO(resume.err);
      REQUIRE(resume.status == 0);
      CHECK(Tests(PairsJson(dir, db)) == expected);
      CHECK(Query(db, "SELECT COUNT(*) FROM sprt WHERE outcome = 'running'") == 0);
    }
  }
}

TEST_CASE("bad [sprt] keys and flags are named with what is accepted") {
  const auto dir = TempDir("sprt-errors");
  const auto run = [&](const std::string& sprt, const std::string& flags = "") {
    WriteFile(dir / "bad.toml", ThreeAgentLeague(sprt));
    std::filesystem::remove(dir / "bad.db");
    return RunHolowalk(dir, "league run " + (dir / "bad.toml").string() + " --db " +
                                (dir / "bad.db").string() + flags + kWorker);
  };
  const auto swapped = run("[sprt]\nd0_goals = 0.5\nd1_goals = 0.5\nalpha = 0.05\nbeta = 0.05\n");
  CHECK(swapped.status == 2);
  CHECK_THAT(swapped.err, Catch::Contains("bad.toml:9"));
  CHECK_THAT(swapped.err, Catch::Contains("d0 < d1"));
  const auto missing = run("[sprt]\nd0_goals = 0.0\nd1_goals = 0.5\nalpha = 0.05\n");
  CHECK(missing.status == 2);
  CHECK_THAT(missing.err, Catch::Contains("missing key `sprt.beta`"));
  const auto unknown = run("[sprt]\nd0_goals = 0.0\nd1_goals = 0.5\nalpha = 0.05\nbeta = 0.05\nelo0 = 0\n");
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown key `sprt.elo0`"));
  const auto range = run("", " --sprt --sprt-alpha 0.7");
  CHECK(range.status == 2);
  CHECK_THAT(range.err, Catch::Contains("--sprt-alpha"));
  CHECK_THAT(range.err, Catch::Contains("[1e-06, 0.5]"));
  CHECK_FALSE(std::filesystem::exists(dir / "bad.db"));
  const auto report = RunHolowalk(dir, "report cross --sprt-d0 0 --sprt-d1 1 --db x.db");
  CHECK(report.status == 2);
  CHECK_THAT(report.err, Catch::Contains("belong to `report pairs`"));
}
