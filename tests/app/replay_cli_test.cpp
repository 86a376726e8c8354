// holowalk game --replay, holowalk view and holowalk replay --db from the command line: the
// replay records the game without changing it, its events agree with its frames, the viewer page
// is self-contained, bad files and flags are refused, and a stored league game is played again
// only when build, agents, sets and the stored hashes all match.

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "referee/replay.h"
#include "simspark/monitor_log.h"
#include "tests/app/run_command.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("holowalk-replay-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int Sql(const fs::path& db, const std::string& statement) {
  return std::system(("sqlite3 " + db.string() + " \"" + statement + "\"").c_str());
}

// Agents by path, so that the test does not depend on where the executable looks for names.
std::string Agent(const std::string& file) {
  return std::string(HOLOWALK_SOURCE_DIR) + "/params/agents/" + file + ".toml";
}

const std::string kGame = "game --left " + Agent("initial") + " --right " + Agent("gototarget") +
                          " --seed 5 --half-seconds 6";

}  // namespace

TEST_CASE("game --replay records the game without changing it", "[app][replay]") {
  const fs::path dir = TempDir("game");
  const auto plain = RunHolowalk(kGame);
  REQUIRE(plain.status == 0);
  const auto recorded = RunHolowalk(kGame + " --replay " + (dir / "g.hwr").string());
  REQUIRE(recorded.status == 0);
  const Json a = Json::parse(plain.out), b = Json::parse(recorded.out);
  CHECK(a["telemetry"]["world_hash"] == b["telemetry"]["world_hash"]);
  CHECK(a["telemetry"]["result_hash"] == b["telemetry"]["result_hash"]);
  CHECK_THAT(recorded.err, Catch::Contains("% of the game's"));

  const referee::Replay r = referee::ReadReplayFile(dir / "g.hwr");
  CHECK(r.kind == "game");
  CHECK(r.hz == 10);
  REQUIRE(r.robots.size() == 18);
  CHECK(r.robots[0].agent == "Initial");
  CHECK(r.robots[17].agent == "GoToTarget");
  CHECK(r.info["teams"]["right"]["agent"] == "GoToTarget");
  CHECK(r.info["result"]["world_hash"] == b["telemetry"]["world_hash"]);
  // One frame every 5 cycles over the whole game, and the last state.
  const double simulated = b["simulated_s"];
  CHECK(std::abs(static_cast<double>(r.frames.size()) - simulated * 10) <= 1.5);
  CHECK(r.frames.back().play_mode == agent::PlayMode::kGameOver);
  CHECK(r.frames.back().score_left == b["score"]["left"]);
  // Every frame's fallen flags follow the fall and get-up events before it.
  std::map<std::pair<int, int>, bool> fallen;
  size_t e = 0;
  int falls = 0;
  for (const auto& f : r.frames) {
    for (; e < r.events.size() && r.events[e].time_s <= f.time_s + 1e-9; ++e) {
      const auto& ev = r.events[e];
      if (ev.kind == "fall" || ev.kind == "get_up")
        fallen[{static_cast<int>(*ev.side), ev.unum}] = ev.kind == "fall";
      falls += ev.kind == "fall";
    }
    for (size_t i = 0; i < r.robots.size(); ++i)
      CHECK(f.robots[i].fallen == fallen[{static_cast<int>(r.robots[i].side), r.robots[i].unum}]);
  }
  CHECK(falls == b["telemetry"]["falls"]["left"].get<int>() + b["telemetry"]["falls"]["right"].get<int>());
  // The kick-off is among the events, and the walk set in use is recorded for every robot.
  bool kick_off = false;
  for (const auto& ev : r.events) kick_off |= ev.kind == "play_mode" && ev.detail == "KickOff_Left";
  CHECK(kick_off);
  CHECK(r.frames.back().robots[0].set_role == 0);    // Initial: its one `walk` set
  CHECK(r.frames.back().robots[17].set_role == 0);   // GoToTarget: also a single set
  fs::remove_all(dir);
}

TEST_CASE("view writes one self-contained page, and refuses a bad replay", "[app][replay]") {
  const fs::path dir = TempDir("view");
  REQUIRE(RunHolowalk("game --left " + Agent("initial") + " --right " + Agent("initial") + " --half-seconds 1 --replay " + (dir / "g.hwr").string()).status == 0);
  const auto view = RunHolowalk("view " + (dir / "g.hwr").string() + " --out " + (dir / "p.html").string());
  REQUIRE(view.status == 0);
  const std::string page = ReadWhole(dir / "p.html");
  CHECK_THAT(page, Catch::StartsWith("<!doctype html>"));
  CHECK_THAT(page, Catch::Contains("three.js r149") && Catch::Contains("MIT License"));
  // Nothing is loaded from elsewhere: no external scripts, styles or images (that the page makes
  // no request at all when opened is checked in a browser: tests/reports/viewer_browser.mjs).
  for (const char* external : {"<script src", "<link", "<img", "<iframe", "url(http"})
    CHECK(page.find(external) == std::string::npos);
  CHECK(page.find("{{") == std::string::npos);

  // Truncated, another format, another version: a usage error naming the file and the problem.
  const std::string bytes = ReadWhole(dir / "g.hwr");
  std::ofstream(dir / "cut.hwr", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::ofstream(dir / "text.hwr") << "{\"format\": \"holowalk-game/1\"}\n";
  std::string v2 = bytes;
  v2[8] = 2;
  std::ofstream(dir / "v2.hwr", std::ios::binary) << v2;
  const std::map<std::string, std::string> expected = {
      {"cut.hwr", "truncated"}, {"text.hwr", "not a holowalk replay"}, {"v2.hwr", "format version 2"}};
  for (const auto& [file, what] : expected) {
    const auto bad = RunHolowalk("view " + (dir / file).string() + " --out " + (dir / "x.html").string());
    CHECK(bad.status == 2);
    CHECK_THAT(bad.err, Catch::Contains(file) && Catch::Contains(what));
    CHECK_FALSE(fs::exists(dir / "x.html"));
  }
  fs::remove_all(dir);
}

TEST_CASE("replay flags out of range are usage errors", "[app][replay]") {
  const auto hz = RunHolowalk(kGame + " --replay /tmp/x.hwr --replay-hz 0");
  CHECK(hz.status == 2);
  CHECK_THAT(hz.err, Catch::Contains("--replay-hz 0") && Catch::Contains("1..50"));
  const auto format = RunHolowalk(kGame + " --replay /tmp/x.hwr --format mp4");
  CHECK(format.status == 2);
  CHECK_THAT(format.err, Catch::Contains("--format `mp4`") && Catch::Contains("roboviz"));
  const auto folder = RunHolowalk(kGame + " --replay /nonexistent/dir/x.hwr");
  CHECK(folder.status == 2);
  CHECK_THAT(folder.err, Catch::Contains("/nonexistent/dir"));
}

TEST_CASE("replay --db plays a stored game again and refuses when anything differs",
          "[app][replay]") {
  const fs::path dir = TempDir("db");
  std::ofstream(dir / "tiny.toml") << "name = \"tiny\"\nagents = [\"" << Agent("initial") << "\", \""
                                   << Agent("gototarget") << "\"]\n"
                                      "format = \"round-robin\"\ngames_per_pairing = 2\nhalf_seconds = 3\nprofile = \"fast\"\n"
                                      "seed = 9\njobs = 2\n";
  const fs::path db = dir / "tiny.db";
  const auto run = RunHolowalk("league run " + (dir / "tiny.toml").string() + " --db " + db.string());
  REQUIRE(run.status == 0);
  const fs::path out = dir / "g1.hwr";
  const auto ok = RunHolowalk("replay --db " + db.string() + " --game 1 --out " + out.string());
  REQUIRE(ok.status == 0);
  CHECK_THAT(ok.err, Catch::Contains("hashes match the store"));
  const referee::Replay r = referee::ReadReplayFile(out);
  CHECK(r.info["league"]["game_id"] == 1);
  CHECK(r.robots[0].agent == "GoToTarget");  // game 1 (ids from 0) swaps the sides

  auto refused = [&](const std::string& extra, const std::string& what) {
    fs::remove(out);
    const auto res = RunHolowalk("replay --db " + db.string() + " --game 1 --out " + out.string() + extra);
    CHECK(res.status == 2);
    CHECK_THAT(res.err, Catch::Contains("game 1 cannot be replayed") && Catch::Contains(what));
    CHECK_FALSE(fs::exists(out));
  };
  REQUIRE(Sql(db, "UPDATE result SET build = 'holowalk 0.0.9 (git 1234567)' WHERE game_id = 1") == 0);
  refused("", "build: ");
  CHECK(RunHolowalk("replay --db " + db.string() + " --game 1 --any-build --out " + out.string()).status == 0);
  REQUIRE(Sql(db, "UPDATE result SET telemetry = json_set(telemetry, '$.world_hash', '00000000000000ff') WHERE game_id = 1") == 0);
  refused(" --any-build", "world hash: ");
  REQUIRE(Sql(db, "UPDATE result SET left_hash = 'abcdef0123456789', left_set_hashes = json_set(left_set_hashes, '$.walk', 'f00') WHERE game_id = 1") == 0);
  refused(" --any-build", "left agent GoToTarget: hash");
  refused(" --any-build", "set `walk` hash");

  const auto missing = RunHolowalk("replay --db " + db.string() + " --game 99 --out " + out.string());
  CHECK(missing.status == 2);
  CHECK_THAT(missing.err, Catch::Contains("--game 99"));
  fs::remove_all(dir);
}

TEST_CASE("game --format roboviz writes the monitor log of the game its replay holds", "[app][replay]") {
  const fs::path dir = TempDir("roboviz");
  const std::string game = "game --left " + Agent("final") + " --right " + Agent("initial") +
                           " --seed 4 --half-seconds 2 --replay-hz 5 --replay ";
  REQUIRE(RunHolowalk(game + (dir / "g.hwr").string()).status == 0);
  REQUIRE(RunHolowalk(game + (dir / "g.log").string() + " --format roboviz").status == 0);
  const referee::Replay r = referee::ReadReplayFile(dir / "g.hwr");
  const auto messages = simspark::ReadMonitorLog(ReadWhole(dir / "g.log"));
  REQUIRE(messages.size() == r.frames.size());
  const auto scenes = simspark::ResolveMonitorScenes(messages);
  std::vector<size_t> torso;  // the node of each robot's torso
  for (size_t k = 0; k + 3 < scenes[0].size(); ++k)
    if (scenes[0][k].depth == 0 && scenes[0][k + 3].mesh == "models/naobody0.obj") torso.push_back(k + 1);
  REQUIRE(torso.size() == r.robots.size());
  CHECK(messages[0].state.at("team_left") == std::vector<std::string>{r.robots[0].team});
  for (size_t f = 0; f < r.frames.size(); ++f) {
    const auto& frame = r.frames[f];
    CHECK(std::stod(messages[f].state.at("time")[0]) == Approx(frame.time_s).margin(1e-4));
    for (size_t i = 0; i < torso.size(); ++i) {
      const auto pose = simspark::NodeTransform(scenes[f][torso[i]]);
      CHECK((pose.translation() - frame.robots[i].torso_m).cwiseAbs().maxCoeff() <= 0.0051);
      CHECK((pose.linear() - frame.robots[i].TorsoPose().linear()).cwiseAbs().maxCoeff() <= 0.0051);
    }
    CHECK((simspark::NodeTransform(scenes[f][0]).translation() - frame.ball_m).cwiseAbs().maxCoeff() <= 0.0051);
  }
  fs::remove_all(dir);
}
