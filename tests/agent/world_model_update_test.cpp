// The aggregate world model: game state passed through, the beam's known pose, the fallen flag,
// teammates and opponents from vision, and the ground-truth option of single-robot protocols.

#include <catch2/catch.hpp>
#include <cmath>

#include "agent/world_model/world_model.h"
#include "tests/agent/world_model_render.h"

using namespace agent::world_model;
using agent::PlayMode;
using agent::Side;

namespace {

std::shared_ptr<const FieldMap> Map() {
  static const auto map = BuildFieldMap(FieldDims2011());
  return map;
}

}  // namespace

TEST_CASE("the world model passes the game state through", "[world_model]") {
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 1, Map());
  wm_test::Renderer render(Side::kRight, 2);
  render.unum = 5;
  agent::Percept p = render.Make(12.34, {}, {}, false);
  p.game_time_s = 56.0;
  p.play_mode = PlayMode::kGoalKickLeft;
  const WorldState& w = wm.Update(p, {});
  CHECK(w.time_s == 12.34);
  CHECK(w.game_time_s == 56.0);
  CHECK(w.play_mode == PlayMode::kGoalKickLeft);
  CHECK(w.side == Side::kRight);
  CHECK(w.unum == 5);
  CHECK_FALSE(w.fallen);
  CHECK_FALSE(w.ball.known);
  CHECK(w.self.torso_height_m == Catch::Detail::Approx(0.3623).margin(0.005));
}

TEST_CASE("a beam gives the start pose where the play mode lets it act", "[world_model]") {
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 3, Map());
  wm_test::Renderer render(Side::kLeft, 4);
  agent::Percept p = render.Make(0, {}, {}, false);
  p.play_mode = PlayMode::kPlayOn;
  wm.Update(p, {});
  wm.NoteBeam({-4, 2, 90});  // ignored in PlayOn, as by the server
  CHECK(wm.state().self.confidence < 0.5);
  p.play_mode = PlayMode::kBeforeKickOff;
  wm.Update(p, {});
  wm.NoteBeam({3, 9, 90});  // clamped to the own half: x <= 0, |y| <= 7
  const Pose2 pose = wm.state().self.pose;
  CHECK(pose.x_m == 0.0);
  CHECK(pose.y_m == 7.0);
  CHECK(pose.heading_rad == Catch::Detail::Approx(wm_test::kPi / 2));
  CHECK(wm.state().self.confidence == 1.0);
}

TEST_CASE("vision frames just after a beam are not used", "[world_model]") {
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 5, Map());
  wm_test::Renderer render(Side::kLeft, 6);
  auto make = [&](double t, const wm_test::TruePose& at, bool vision) {
    agent::Percept p = render.Make(t, at, {}, vision);
    p.play_mode = PlayMode::kBeforeKickOff;
    return p;
  };
  wm.Update(make(0, {-9, 0, 0}, false), {});
  wm.NoteBeam({-2, -1, 0});
  // The next two percepts were built before the beam moved the robot: they still show (-9, 0).
  for (int k = 1; k <= 2; ++k) {
    const auto& w = wm.Update(make(0.02 * k, {-9, 0, 0}, true), {});
    CHECK_FALSE(w.vision_now);
  }
  const auto& w = wm.Update(make(0.06, {-2, -1, 0}, true), {});
  CHECK(w.vision_now);
  CHECK(std::hypot(w.self.pose.x_m + 2, w.self.pose.y_m + 1) < 0.1);
}

TEST_CASE("a robot lying on its back is fallen and ignores vision", "[world_model]") {
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 7, Map());
  wm_test::Renderer render(Side::kLeft, 8);
  wm_test::BodyPose lying;
  lying.tilt_rad = -wm_test::kPi / 2;  // leaning back 90 deg: the chest faces up
  bool fallen = false;
  for (int k = 0; k < 50; ++k) {
    const auto& w = wm.Update(render.Make(0.02 * k, {}, lying, k % 3 == 0), {});
    fallen = w.fallen;
    if (fallen) CHECK_FALSE(w.vision_now);
  }
  CHECK(fallen);
  CHECK(wm.state().fall == agent::FallState::kOnBack);
}

TEST_CASE("teammates and opponents come from vision in the team frame", "[world_model]") {
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 9, Map());
  wm_test::Renderer render(Side::kRight, 10);
  render.unum = 2;
  // Right team at team (-6, 0) facing +x: field (6, 0) facing -x.
  const wm_test::TruePose pose{-6, 0, 0};
  wm.ResetPose({pose.x_m, pose.y_m, pose.heading_rad});
  // Field-frame robots: a teammate 2 m ahead (field (4, 0.5)) and an opponent at field (3, -1).
  const std::vector<wm_test::OtherRobot> robots = {
      {"us", 4, {4.0, 0.5}}, {"them", 9, {3.0, -1.0}}, {"us", 2, {6.0, 0.0}}};
  wm_test::BodyPose body;
  body.head_pitch_deg = -20;
  const auto& w = wm.Update(render.Make(0, pose, body, true, std::nullopt, robots), {});
  REQUIRE(w.teammates[3].known);
  CHECK((w.teammates[3].position_m - Eigen::Vector2d(-4.0, -0.5)).norm() < 0.1);
  CHECK_FALSE(w.teammates[3].heard);
  REQUIRE(w.opponents[8].known);
  CHECK((w.opponents[8].position_m - Eigen::Vector2d(-3.0, 1.0)).norm() < 0.1);
  CHECK_FALSE(w.teammates[1].known);  // the agent itself
  CHECK_FALSE(w.opponents[1].known);
  CHECK(w.teammates[3].age_s == 0.0);
}

TEST_CASE("the team name is learnt from the agent's own arm", "[world_model]") {
  WorldModel wm(WorldModelConfig{}, 11, Map());
  wm_test::Renderer render(Side::kLeft, 12);
  agent::Percept p = render.Make(0, {}, {}, true);
  agent::SeenPlayer self;
  self.team = "ours";
  self.unum = p.unum;
  self.parts[1] = agent::Polar{0.25, -40, -30};  // right lower arm, near and low
  p.vision->players.push_back(self);
  CHECK(wm.Update(p, {}).team_name == "ours");
}

TEST_CASE("single-robot protocols may hand the true pose over", "[world_model]") {
  WorldModelConfig config{.team_name = "us"};
  config.use_ground_truth = true;
  WorldModel wm(config, 13, Map());
  wm_test::Renderer render(Side::kRight, 14);
  agent::Percept p = render.Make(0, {}, {}, false);
  p.truth = agent::GroundTruth{Eigen::Vector3d(2, 3, 0.36), 0.25, Eigen::Vector3d(1, 1, 0.042)};
  const auto& w = wm.Update(p, {});
  // Right team: the field's (2, 3) facing 0.25 rad is the team frame's (-2, -3) facing 0.25 + pi.
  CHECK(w.self.pose.x_m == -2.0);
  CHECK(w.self.pose.y_m == -3.0);
  CHECK(std::abs(wm_test::HeadingError(w.self.pose.heading_rad, 0.25 + wm_test::kPi)) < 1e-12);
  CHECK((w.ball.position_m - Eigen::Vector2d(-1, -1)).norm() < 1e-9);
}

TEST_CASE("the gyro supplies the turn between vision frames", "[world_model]") {
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 15, Map());
  wm_test::Renderer render(Side::kLeft, 16);
  wm.ResetPose({0, 0, 0});
  wm_test::BodyPose turning;
  turning.turn_rate_rad_s = 0.5;
  for (int k = 1; k <= 50; ++k) wm.Update(render.Make(0.02 * k, {}, turning, false), {});
  // One second at 0.5 rad/s, with no turn in the caller's odometry.
  CHECK(wm.state().self.pose.heading_rad == Catch::Detail::Approx(0.5).margin(1e-6));
}

TEST_CASE("the walk's nominal odometry moves step x per phase and half of step y",
          "[world_model]") {
  // 50 mm forward, 40 mm left, 0.1 rad per 0.38 s phase, over one 0.38 s stretch of 19 cycles.
  Odometry total;
  for (int k = 0; k < 19; ++k) total = Compose(total, NominalWalkOdometry(50, 40, 0.0, 0.38, 0.02));
  CHECK(total.forward_m == Catch::Detail::Approx(0.05));
  CHECK(total.left_m == Catch::Detail::Approx(0.02));
  const Odometry turn = NominalWalkOdometry(0, 0, 0.1, 0.38, 0.02);
  CHECK(turn.turn_rad == Catch::Detail::Approx(0.1 * 0.02 / 0.38));
  CHECK(NominalWalkOdometry(50, 40, 0.1, 0.0, 0.02) == Odometry{});
}
