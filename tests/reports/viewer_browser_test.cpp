// The replay viewer page in a real browser (headless Debian chromium through playwright-core,
// tests/reports/viewer_browser.mjs): the page built by `holowalk view` shows the replay's frames,
// draws every body where the replay (decoded and put through agent::BodyPoses here) has it,
// jumps to the goal when its marker is clicked, shows the field in a screenshot, loads with no
// network, and shows a bad replay file's error in the page.

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "agent/body_pose.h"
#include "referee/replay.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

int Run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The synthetic replay: 4 robots walking and turning, a goal at 1.0 s, a fall at 1.5 s.
referee::Replay Synthetic() {
  referee::Replay r;
  r.title = "viewer test";
  r.info = {{"teams", {{"left", {{"agent", "Final"}, {"sets", {{"sprint", "sprint"}}}}},
                       {"right", {{"agent", "Initial"}}}}}};
  for (int i = 0; i < 4; ++i)
    r.robots.push_back({i < 2 ? agent::Side::kLeft : agent::Side::kRight, i % 2 + 1,
                        i < 2 ? "Final-L" : "Initial-R", i < 2 ? "Final" : "Initial"});
  for (int f = 0; f < 40; ++f) {
    referee::ReplayFrame fr;
    fr.time_s = 0.1 * (f + 1);
    fr.game_time_s = 0.1 * f;
    fr.play_mode = agent::PlayMode::kPlayOn;
    fr.score_left = f >= 10 ? 1 : 0;
    fr.ball_m = {0.05 * f, 0.02 * f, 0.042};
    for (int i = 0; i < 4; ++i) {
      referee::ReplayRobotSample s;
      s.torso_m = {(i < 2 ? -2.0 : 2.0) + 0.03 * f, 1.5 * i - 2.0, 0.37};
      s.torso_rotation = Eigen::Quaterniond(
          Eigen::AngleAxisd((i < 2 ? -0.5 : 0.5) * 3.14159 + 0.05 * f, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(0.02 * i, Eigen::Vector3d::UnitX()));
      for (int j = 0; j < agent::kNumJoints; ++j) s.joint_rad[j] = 0.4 * std::sin(0.3 * f + j + i);
      s.fallen = i == 3 && f >= 15;
      s.set_role = i < 2 ? 2 : 0;
      fr.robots.push_back(s);
    }
    r.frames.push_back(fr);
  }
  r.events = {{1.0, 0.9, "goal", agent::Side::kLeft, 2, ""},
              {1.5, 1.4, "fall", agent::Side::kRight, 2, ""}};
  return r;
}

std::string Clock(double s) {
  const int m = static_cast<int>(std::floor(s / 60));
  return fmt::format("{}:{:04.1f}", m, s - 60 * m);
}

// What the page must draw at frame `f` (the file's values through the same kinematics).
Json Expected(const referee::Replay& r, size_t f, double at_s) {
  Json robots = Json::array();
  for (const auto& s : r.frames[f].robots) {
    Json parts = Json::array();
    for (const auto& p : agent::BodyPoses(s.TorsoPose(), s.joint_rad))
      parts.push_back({p.translation().x(), p.translation().y(), p.translation().z()});
    robots.push_back(parts);
  }
  const auto& b = r.frames[f].ball_m;
  return {{"time", at_s}, {"frame", f}, {"robots", robots}, {"ball", {b.x(), b.y(), b.z()}}};
}

}  // namespace

TEST_CASE("the viewer page in headless chromium shows what the replay holds", "[reports][browser]") {
  const fs::path dir = fs::temp_directory_path() / ("holowalk-viewer-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string holowalk = HOLOWALK_BINARY;

  // A synthetic replay with a known goal, and a real (short) game.
  referee::WriteReplayFile(dir / "synthetic.hwr", Synthetic());
  const std::string agents = std::string(HOLOWALK_SOURCE_DIR) + "/params/agents/";
  REQUIRE(Run(fmt::format("{} game --left {}final.toml --right {}initial.toml --seed 2 "
                          "--half-seconds 3 --replay {} >/dev/null 2>&1", holowalk, agents, agents,
                          (dir / "game.hwr").string())) == 0);
  const std::string bytes = Slurp(dir / "game.hwr");
  std::ofstream(dir / "cut.hwr", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  std::ofstream(dir / "record.json") << "{\"format\":\"holowalk-game/1\"}\n";
  std::string v2 = bytes;
  v2[8] = 2;
  std::ofstream(dir / "v2.hwr", std::ios::binary) << v2;

  Json cases = Json::array();
  for (const std::string name : {"synthetic", "game"}) {
    const fs::path file = dir / (name + ".hwr"), page = dir / (name + ".html");
    REQUIRE(Run(fmt::format("{} view {} --out {} >/dev/null 2>&1", holowalk, file.string(),
                            page.string())) == 0);
    const referee::Replay r = referee::ReadReplayFile(file);
    REQUIRE(r.frames.size() > 12);
    const size_t f = r.frames.size() * 2 / 3;
    Json c = {{"page", page.string()},
              {"frames", r.frames.size()},
              {"at", Expected(r, f, r.frames[f].time_s + 0.01)}};
    if (name == "synthetic") {
      c["goal"] = {{"frame_time", r.frames[9].time_s}, {"clock", Clock(r.frames[9].game_time_s)}};
      c["screenshot"] = (dir / "synthetic.png").string();
    } else {
      c["screenshot"] = (dir / "game.png").string();
      c["bad"] = Json::array({{{"file", (dir / "cut.hwr").string()}, {"message", "cut.hwr: truncated"}},
                              {{"file", (dir / "record.json").string()}, {"message", "not a holowalk replay"}},
                              {{"file", (dir / "v2.hwr").string()}, {"message", "format version 2; this page reads version 1"}}});
    }
    cases.push_back(c);
  }
  std::ofstream(dir / "cases.json") << cases.dump();
  const int status = Run(fmt::format("cd {} && node tests/reports/viewer_browser.mjs {} >{} 2>&1",
                                     HOLOWALK_SOURCE_DIR, (dir / "cases.json").string(),
                                     (dir / "browser.log").string()));
  INFO(Slurp(dir / "browser.log"));
  CHECK(status == 0);
  CHECK_THAT(Slurp(dir / "browser.log"), Catch::Contains(" 0 failed"));
  if (status == 0) fs::remove_all(dir);
}
