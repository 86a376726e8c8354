// The real server's monitor stream (tests/simspark/data/monitor.txt, rcssserver3d 0.7.1) read by
// MonitorScene: the robots where the agents beamed them and the trainer moved them, the game
// state, and every update applying to the scene of the full description before it.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "../support/simspark_transcript.h"
#include "simspark/monitor_scene.h"
#include "simspark/trainer.h"

using simspark::MonitorScene;

namespace {

double HeadingDeg(const Eigen::Isometry3d& torso) {
  return simspark::TorsoHeadingRad(torso) * 180.0 / std::numbers::pi;
}

// The scene after each server message, with the trainer commands sent before it.
struct Step {
  std::vector<std::string> commands_before;
  MonitorScene scene;
};

std::vector<Step> ReplayMonitor() {
  const auto transcript = test_support::ReadTranscript(test_support::SimsparkDataPath("monitor.txt"));
  std::vector<Step> steps;
  MonitorScene scene;
  std::vector<std::string> pending;
  for (const auto& m : transcript) {
    if (m.from_client) {
      pending.push_back(m.payload);
      continue;
    }
    scene.Read(m.payload);
    steps.push_back({pending, scene});
    pending.clear();
  }
  return steps;
}

}  // namespace

TEST_CASE("the real server's monitor stream reads: 3 full descriptions, then 14 updates") {
  const auto steps = ReplayMonitor();
  REQUIRE(steps.size() == 17);
  CHECK(steps.back().scene.full_descriptions() == 3);
  CHECK(steps.back().scene.updates() == 14);
  // Before any robot was built the scene has the field, lights and ball only.
  CHECK(steps[0].scene.Robots().empty());
  const auto& header = steps[0].scene.game();
  CHECK(header.parameters.at("FieldLength") == 30.0);  // the 0.7 field, 30 x 20 m
  CHECK(header.parameters.at("FieldWidth") == 20.0);
  CHECK(header.parameters.at("RuleHalfTime") == 300.0);
  REQUIRE(header.play_modes.size() == 19);
  CHECK(header.play_modes == simspark::PlayModeNames());
  CHECK(header.play_mode == "BeforeKickOff");
}

TEST_CASE("the robots are where the agents beamed them, with the numbers init gave them") {
  const auto steps = ReplayMonitor();
  // The second full description came when robot 1 was built, before init: no number yet.
  const auto before_init = steps[1].scene.Robots();
  REQUIRE(before_init.size() == 2);
  CHECK(before_init[0].unum == 0);
  const MonitorScene& scene = steps[2].scene;
  const auto robot1 = scene.FindRobot(agent::Side::kLeft, 1);
  const auto robot2 = scene.FindRobot(agent::Side::kLeft, 2);
  REQUIRE(robot1);
  REQUIRE(robot2);
  CHECK(robot1->robot_type == 0);
  // Agent 1 beamed to (-3, 0) facing +x, agent 2 to (-1.6, 0.4) facing -x (rot 180); the beam
  // noise of 0.7 (BeamNoiseXY 0.05, BeamNoiseAngle 10) moves them a little.
  CHECK(robot1->torso.translation().x() == Approx(-3.0).margin(0.06));
  CHECK(robot1->torso.translation().y() == Approx(0.0).margin(0.06));
  CHECK(HeadingDeg(robot1->torso) == Approx(0.0).margin(11.0));
  CHECK(robot2->torso.translation().x() == Approx(-1.6).margin(0.06));
  CHECK(robot2->torso.translation().y() == Approx(0.4).margin(0.06));
  CHECK(std::abs(HeadingDeg(robot2->torso)) == Approx(180.0).margin(11.0));
  // Torso centre at the beam height 0.4 m, upright, just after landing.
  CHECK(robot1->torso.translation().z() == Approx(0.4).margin(0.02));
  CHECK(simspark::TorsoUprightness(robot1->torso) > 0.95);
  // The ball lies at the centre spot (the referee holds it there before kick-off).
  CHECK((*scene.BallPosition() - Eigen::Vector3d(0, 0, 0.042)).norm() < 1e-3);
}

TEST_CASE("the trainer's move and pos commands show in the next updates") {
  const auto steps = ReplayMonitor();
  size_t move = 0, pos = 0, play_on = 0;
  for (size_t i = 0; i < steps.size(); ++i)
    for (const auto& c : steps[i].commands_before) {
      if (c.find("(move -1.5 0.3 0.4 90)") != std::string::npos) move = i;
      if (c.find("(pos -1.5 0.6 0.4)") != std::string::npos) pos = i;
      if (c == "(playMode PlayOn)") play_on = i;
    }
  REQUIRE(move > 0);
  REQUIRE(pos > move);
  // The transcript has the commands where the capture sent them; the server applies each in
  // its next cycle, and the stream (read ahead by the capture) shows it within 4 updates.
  auto robot2_at = [&](size_t i) {
    return steps[i].scene.FindRobot(agent::Side::kLeft, 2)->torso;
  };
  auto first_at = [&](size_t from, double x, double y) {
    for (size_t i = from; i < steps.size(); ++i)
      if ((robot2_at(i).translation().head<2>() - Eigen::Vector2d(x, y)).norm() < 0.01) return i;
    return steps.size();
  };
  const size_t moved_at = first_at(move, -1.5, 0.3);
  REQUIRE(moved_at < move + 4);
  CHECK(robot2_at(move - 1).translation().x() == Approx(-1.6).margin(0.06));  // before: the beam
  const Eigen::Isometry3d moved = robot2_at(moved_at);
  CHECK(moved.translation().z() == Approx(0.4).margin(0.01));
  // Raw yaw 90 faces -x; move sets the torso upright.
  CHECK(std::abs(HeadingDeg(moved)) == Approx(180.0).margin(1.0));
  CHECK(simspark::TorsoUprightness(moved) > 0.99);
  const size_t placed_at = first_at(pos, -1.5, 0.6);
  CHECK(placed_at < pos + 4);
  CHECK(robot2_at(pos).translation().y() == Approx(0.3).margin(0.03));  // before: the move

  // PlayOn: the play mode changes and the game clock runs, 0.04 s per update (every 2nd cycle).
  REQUIRE(play_on > 0);
  CHECK(steps[play_on - 1].scene.game().play_mode == "BeforeKickOff");
  CHECK(steps.back().scene.game().play_mode == "PlayOn");
  const double t0 = steps[steps.size() - 5].scene.game().time_s;
  CHECK(steps.back().scene.game().time_s - t0 == Approx(4 * 0.04).margin(1e-3));
}
