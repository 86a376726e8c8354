// Trainer commands of the monitor port: written as rcssserver3d's TrainerCommandParser reads
// them, and read (holowalk serve's side) with a clear error per bad predicate.

#include <catch2/catch.hpp>

#include "simspark/trainer.h"

using Catch::Matchers::Contains;
using simspark::AgentCommand;
using simspark::BallCommand;
using simspark::PlayModeCommand;
using simspark::ReadTrainerCommands;
using simspark::TrainerTeam;
using simspark::WriteTrainerCommand;

TEST_CASE("MoveAgent turns a field heading into SimSpark's raw yaw (0 faces +y, -90 faces +x)") {
  const AgentCommand forward = simspark::MoveAgent(2, agent::Side::kLeft, {-12, 0, 0.4}, 0.0);
  CHECK(forward.move_yaw_deg == -90.0);
  CHECK(WriteTrainerCommand(forward) ==
        "(agent (unum 2) (team Left) (move -12.0000 0.0000 0.4000 -90.0000))");
  CHECK(simspark::MoveAgent(3, agent::Side::kRight, {1, 2, 0.4}, 90.0).move_yaw_deg == 0.0);
}

TEST_CASE("every trainer command reads back as written") {
  AgentCommand place;
  place.unum = 7;
  place.team = TrainerTeam::kRight;
  place.pos_m = Eigen::Vector3d(1.5, -2.25, 0.4);
  place.battery = 0.5;
  const std::vector<simspark::TrainerCommand> commands = {
      place,
      simspark::MoveAgent(2, agent::Side::kLeft, {-12, 0, 0.4}, 30.0),
      BallCommand{Eigen::Vector3d(0, -9, 0.042), Eigen::Vector3d(1, 0, 0)},
      BallCommand{std::nullopt, Eigen::Vector3d(0, 2, 0)},
      PlayModeCommand{"PlayOn"},
      PlayModeCommand{"direct_free_kick_right"},
      simspark::KickOffCommand{TrainerTeam::kRight},
      simspark::DropBallCommand{},
      simspark::RequestFullStateCommand{},
      simspark::KillSimCommand{},
      simspark::GetAckCommand{},
      simspark::TimeCommand{120.5},
      simspark::ScoreCommand{2, 3},
      simspark::PlayerCommand{simspark::PlayerCommand::Kind::kRepos, 4, TrainerTeam::kLeft},
  };
  std::string message;
  for (const auto& c : commands) message += WriteTrainerCommand(c);
  const auto parse = ReadTrainerCommands(message);
  REQUIRE(parse.errors.empty());
  REQUIRE(parse.commands.size() == commands.size());
  for (size_t i = 0; i < commands.size(); ++i)
    CHECK(WriteTrainerCommand(parse.commands[i]) == WriteTrainerCommand(commands[i]));

  const auto& a = std::get<AgentCommand>(parse.commands[0]);
  CHECK(a.unum == 7);
  CHECK(a.team == TrainerTeam::kRight);
  CHECK(a.pos_m->y() == -2.25);
  CHECK(!a.move_pos_m);
  const auto& m = std::get<AgentCommand>(parse.commands[1]);
  CHECK(m.move_yaw_deg == Approx(-60.0));
  CHECK(std::get<simspark::ScoreCommand>(parse.commands[12]).right == 3);
}

TEST_CASE("the messages UT Austin Villa's walk-forward optimisation sends are read") {
  // optimization/optimizationbehaviors.cc sends these two through --mport.
  auto p = ReadTrainerCommands("(playMode BeforeKickOff)");
  REQUIRE(p.commands.size() == 1);
  CHECK(std::get<PlayModeCommand>(p.commands[0]).name == "BeforeKickOff");
  CHECK(simspark::ToPlayMode("BeforeKickOff") == agent::PlayMode::kBeforeKickOff);

  p = ReadTrainerCommands("(playMode PlayOn) (ball (pos 0 -9 0) (vel 0 0 0))");
  REQUIRE(p.errors.empty());
  REQUIRE(p.commands.size() == 2);
  CHECK(simspark::ToPlayMode(std::get<PlayModeCommand>(p.commands[0]).name) ==
        agent::PlayMode::kPlayOn);
  const auto& ball = std::get<BallCommand>(p.commands[1]);
  CHECK(ball.pos_m->y() == -9.0);
  CHECK(ball.vel_m_s->norm() == 0.0);
}

TEST_CASE("a bad trainer predicate is skipped with an error naming it, the rest is read") {
  const auto p = ReadTrainerCommands(
      "(jump 1)(playMode Halftime)(agent (unum 2) (team Middle) (pos 1 2 3))(ball (pos 1 2))"
      "(agent (pos 1 2 3))(time -4)(playMode PlayOn)");
  REQUIRE(p.commands.size() == 1);
  CHECK(std::get<PlayModeCommand>(p.commands[0]).name == "PlayOn");
  REQUIRE(p.errors.size() == 6);
  CHECK_THAT(p.errors[0], Contains("`(jump 1)` is not a trainer command") &&
                              Contains("accepted: agent, ball, playMode"));
  CHECK_THAT(p.errors[1], Contains("`Halftime` is not a play mode") && Contains("PlayOn"));
  CHECK_THAT(p.errors[2], Contains("`Middle` is not a team (accepted: Left, Right, None)"));
  CHECK_THAT(p.errors[3], Contains("(pos x y z) takes 3 numbers"));
  CHECK_THAT(p.errors[4], Contains("needs (unum N)"));
  CHECK_THAT(p.errors[5], Contains("must not be negative"));
  for (const auto& e : p.errors) CHECK_THAT(e, Contains("at byte"));
}

TEST_CASE("a trainer message that is not S-expressions gives one error and no commands") {
  for (const char* bad : {"(playMode PlayOn", "(ball (pos 1 2 3)))", "(time \x01)"}) {
    const auto p = ReadTrainerCommands(bad);
    CHECK(p.commands.empty());
    REQUIRE(p.errors.size() == 1);
    CHECK_THAT(p.errors[0], Contains("trainer message"));
  }
  const auto p = ReadTrainerCommands("(ball (pos 1 nan 3))");
  CHECK(p.commands.empty());
  REQUIRE(p.errors.size() == 1);
  CHECK_THAT(p.errors[0], Contains("nan"));
}
