// The game: the rules adapter over a real World (a goal and a kick-in restart with a scripted
// ball), the runner's setup and its determinism (same seed, same game).

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "agent/soccer_agent.h"
#include "agent/world_model/field_map.h"
#include "referee/game.h"
#include "tests/agent/walk_test_params.h"

using agent::PlayMode;
using agent::Side;
using referee::RobotPose;
using referee::World;

namespace {

double Heading(const referee::RobotReadings& r) {
  const Eigen::Vector3d f = r.torso_pose.linear() * Eigen::Vector3d::UnitY();
  return std::atan2(f.y(), f.x());
}

struct RulesRig {
  World world{referee::Field2011(), referee::PhysicsProfileKind::kFast, 7};
  referee::RulesAdapter rules{referee::Rules2011(), referee::Field2011(), 7};
  referee::GameStatus status;
  referee::RobotId kicker = world.AddRobot(Side::kLeft, 2, RobotPose{{-0.3, 0.0, 0.4}, 0.0});
  referee::RobotId other = world.AddRobot(Side::kLeft, 4, RobotPose{{-4.0, 3.0, 0.4}, 0.0});
  referee::RobotId opponent = world.AddRobot(Side::kRight, 3, RobotPose{{4.0, -3.0, 0.4}, std::numbers::pi});

  void Cycle() {
    world.Step();
    rules.AfterStep(world, status);
  }
  void RunUntil(PlayMode mode, int limit) {
    for (int i = 0; i < limit && status.play_mode != mode; ++i) Cycle();
    REQUIRE(status.play_mode == mode);
  }
  // Rolls the ball into the kicker's feet until the rules see the touch.
  void TouchByKicker() {
    const Eigen::Vector3d torso = world.Readings(kicker).torso_pose.translation();
    world.SetBall(Eigen::Vector3d(torso.x() + 0.25, torso.y(), 0.042), Eigen::Vector3d(-1.5, 0, 0));
    RunUntil(PlayMode::kPlayOn, 50);
  }
};

}  // namespace

TEST_CASE("rules adapter: a scripted goal scores in a real World, then the conceding team kicks off",
          "[game]") {
  RulesRig rig;
  rig.Cycle();
  CHECK(rig.status.play_mode == PlayMode::kBeforeKickOff);
  CHECK(rig.rules.AllowBeam(rig.world, rig.status, rig.kicker));
  rig.RunUntil(PlayMode::kKickOffLeft, 200);  // automatic kick-off after 2 s (DESIGN 6.5)
  CHECK_FALSE(rig.rules.AllowBeam(rig.world, rig.status, rig.kicker));
  rig.TouchByKicker();
  const double before = rig.status.game_time_s;
  // Into the right goal, between the posts.
  rig.world.SetBall(Eigen::Vector3d(10.45, 0.2, 0.042), Eigen::Vector3d(4.0, 0, 0));
  rig.RunUntil(PlayMode::kGoalLeft, 10);
  CHECK(rig.rules.state().score_left == 1);
  CHECK(rig.rules.state().score_right == 0);
  REQUIRE(rig.rules.goals().size() == 1);
  CHECK(rig.rules.goals()[0].side == Side::kLeft);
  REQUIRE(rig.rules.goals()[0].last_toucher);
  CHECK(rig.rules.goals()[0].last_toucher->unum == 2);
  CHECK(rig.status.game_time_s > before);
  CHECK(rig.rules.AllowBeam(rig.world, rig.status, rig.kicker));  // beams allowed after goals
  // After the 3 s pause the ball is back on the centre spot in the World, right kicks off.
  rig.RunUntil(PlayMode::kKickOffRight, 160);
  const Eigen::Vector3d ball = rig.world.Ball().position_m;
  CHECK(std::hypot(ball.x(), ball.y()) < 0.01);
}

TEST_CASE("rules adapter: a ball over the touch line gives a kick-in, placed and cleared in the World",
          "[game]") {
  RulesRig rig;
  rig.RunUntil(PlayMode::kKickOffLeft, 200);
  rig.TouchByKicker();  // left touched last
  // Out over the left touch line (+y) at x = 2: kick-in for the right team.
  rig.world.SetBall(Eigen::Vector3d(2.0, 6.9, 0.042), Eigen::Vector3d::Zero());
  rig.Cycle();
  REQUIRE(rig.status.play_mode == PlayMode::kPlayOn);
  // A left player (the kick-in team's opponent) stands by the spot.
  rig.world.MoveRobot(rig.other, RobotPose{{2.4, 6.3, 0.4}, 0.3});
  rig.world.SetBall(Eigen::Vector3d(2.0, 7.3, 0.042), Eigen::Vector3d::Zero());
  rig.Cycle();
  REQUIRE(rig.status.play_mode == PlayMode::kKickInRight);
  CHECK(rig.rules.tally().restarts.at("KickIn_Right") == 1);
  const double heading_before = Heading(rig.world.Readings(rig.other));
  rig.world.SetBall(Eigen::Vector3d(2.0, 8.0, 0.042), Eigen::Vector3d::Zero());
  for (int i = 0; i < 52; ++i) rig.Cycle();  // past the 1 s pause
  // The ball lies on the spot (last valid x, y = W/2 - r) and the left player was moved away.
  const Eigen::Vector3d ball = rig.world.Ball().position_m;
  CHECK(ball.x() == Approx(2.0).margin(0.01));
  CHECK(ball.y() == Approx(7.0 - 0.042).margin(0.01));
  const Eigen::Vector3d moved = rig.world.Readings(rig.other).torso_pose.translation();
  CHECK(std::hypot(moved.x() - 2.0, moved.y() - 6.958) > 1.3);
  CHECK(rig.rules.tally().moves.at("free_kick_clear") >= 1);
  CHECK(Heading(rig.world.Readings(rig.other)) == Approx(heading_before).margin(0.1));
  CHECK(rig.status.play_mode == PlayMode::kKickInRight);
  // Ball placements count moves, not the cycles the referee held the ball where it lay: the
  // kick-off's centre spot (the ball already lay there: none), the ball rolled to the kicker by
  // the test (not the referee), and the kick-in spot (one), over 300 cycles of holding.
  CHECK(rig.rules.tally().ball_placements == 1);
}

TEST_CASE("rules adapter: holding the ball on the centre spot before kick-off is no placement",
          "[game]") {
  RulesRig rig;
  rig.world.SetBall(Eigen::Vector3d(1.0, 1.0, 0.042), Eigen::Vector3d::Zero());
  for (int i = 0; i < 80; ++i) rig.Cycle();  // 1.6 s of BeforeKickOff (kick-off at 2 s)
  REQUIRE(rig.status.play_mode == PlayMode::kBeforeKickOff);
  const Eigen::Vector3d ball = rig.world.Ball().position_m;
  CHECK(std::hypot(ball.x(), ball.y()) < 0.01);
  CHECK(rig.rules.tally().ball_placements == 1);  // the move from (1, 1) to the spot
}

namespace {

referee::TeamSetup Team(const std::string& name, const agent::walk::WalkParams& walk) {
  agent::SoccerAgentConfig config;
  config.team_name = name;
  config.sets[0] = walk;
  auto map = agent::world_model::BuildFieldMap(agent::world_model::FieldDims2011());
  referee::TeamSetup team;
  team.team_name = name;
  team.make_agent = [config, map](Side, int, uint64_t seed) {
    return std::make_unique<agent::SoccerAgent>(config, seed, map);
  };
  return team;
}

referee::GameResult ShortGame(uint64_t seed, double half_s) {
  referee::GameConfig config;
  config.seed = seed;
  config.half_seconds = half_s;
  return referee::RunGame(config, Team("fast", walk_test::PosT0()), Team("initial", walk_test::Initial()));
}

}  // namespace

TEST_CASE("game: SimSpark's initial placement, in the own half, mirrored for the right team",
          "[game]") {
  const auto field = referee::Field2011();
  for (int u = 1; u <= 9; ++u) {
    const auto l = referee::InitialPlacement(field, Side::kLeft, u);
    const auto r = referee::InitialPlacement(field, Side::kRight, u);
    CHECK(l.torso_position_m.x() < 0);
    CHECK(std::abs(l.torso_position_m.y()) < field.half_width_m());
    CHECK(r.torso_position_m.x() == Approx(-l.torso_position_m.x()));
    CHECK(r.torso_position_m.y() == Approx(-l.torso_position_m.y()));
  }
  CHECK(referee::InitialPlacement(field, Side::kLeft, 1).torso_position_m.x() == Approx(-9.7));
  CHECK(referee::InitialPlacement(field, Side::kLeft, 1).torso_position_m.y() == Approx(6.2));
  CHECK(referee::InitialPlacement(field, Side::kLeft, 2).torso_position_m.y() == Approx(5.0));
}

TEST_CASE("game: the same seed plays the same game, another seed another one", "[game]") {
  const auto a = ShortGame(5, 2.0);
  const auto b = ShortGame(5, 2.0);
  const auto c = ShortGame(6, 2.0);
  REQUIRE_FALSE(a.aborted);
  CHECK(a.game_time_s == Approx(4.0).margin(0.03));  // two halves of 2 s
  CHECK(a.simulated_s > a.game_time_s);              // plus the BeforeKickOff waits
  CHECK(a.world_hash == b.world_hash);
  CHECK(a.result_hash == b.result_hash);
  CHECK(a.score_left == b.score_left);
  CHECK(a.telemetry.teams[0].falls == b.telemetry.teams[0].falls);
  CHECK(a.telemetry.teams[1].time_fallen_s == b.telemetry.teams[1].time_fallen_s);
  CHECK(a.telemetry.rules.moves == b.telemetry.rules.moves);
  CHECK(a.world_hash != c.world_hash);
  // The agents beamed to their formation: everybody in the own half at the end of the wait.
  CHECK(a.telemetry.agents_s > 0);
}

TEST_CASE("game: falls are told apart by what was near them (a robot or the ball)", "[game]") {
  // The left goalie (alone in its goal, far from the ball at the centre) is pushed over from
  // behind 1 s into play; whatever else falls, that fall was near neither a robot nor the ball.
  referee::GameConfig config;
  config.seed = 4;
  config.half_seconds = 3.0;
  int cycles = 0;
  config.observer = [&](const referee::Simulation& sim, const referee::RulesAdapter& rules) {
    if (rules.state().play_mode != agent::PlayMode::kPlayOn) return;
    ++cycles;
    auto& world = const_cast<referee::Simulation&>(sim).mutable_world();  // the push is the test
    const auto goalie = world.FindRobot(Side::kLeft, 1);
    if (!goalie) return;
    if (cycles == 50) world.SetExternalForce(*goalie, Eigen::Vector3d(120.0, 0.0, 0.0));
    if (cycles == 60) world.SetExternalForce(*goalie, Eigen::Vector3d::Zero());
  };
  const auto r = referee::RunGame(config, Team("fast", walk_test::PosT0()), Team("initial", walk_test::Initial()));
  REQUIRE_FALSE(r.aborted);
  const auto& left = r.telemetry.teams[0];
  CAPTURE(left.falls, left.falls_near_robot, left.falls_near_ball);
  CHECK(left.falls >= 1);
  CHECK(left.falls_near_robot <= left.falls - 1);
  CHECK(left.falls_near_ball <= left.falls - 1);
  for (const auto& team : r.telemetry.teams) {
    CHECK(team.falls_near_robot >= 0);
    CHECK(team.falls_near_ball >= 0);
  }
}

TEST_CASE("game: a physics failure ends the game as aborted", "[game]") {
  referee::GameConfig config;
  config.half_seconds = 5.0;
  int cycles = 0;
  // The observer may not change the game; this test breaks that on purpose to provoke a blow-up.
  config.observer = [&](const referee::Simulation& sim, const referee::RulesAdapter&) {
    if (++cycles == 20)
      const_cast<referee::Simulation&>(sim).mutable_world().SetBall(
          Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(std::nan(""), 0, 0));
  };
  const auto r = referee::RunGame(config, Team("a", walk_test::Initial()), Team("b", walk_test::Initial()));
  CHECK(r.aborted);
  CHECK_FALSE(r.error.empty());
  CHECK(r.simulated_s < 1.0);
}

TEST_CASE("game: a clearly faster walk beats Initial (2 x 60 s)", "[.slow][game]") {
  const auto r = ShortGame(1, 60.0);
  REQUIRE_FALSE(r.aborted);
  INFO("score " << r.score_left << ":" << r.score_right);
  CHECK(r.score_left > r.score_right);
}
