#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "referee/simulation.h"

namespace {

using agent::Side;
using referee::Simulation;
using referee::SimulationConfig;

/// An agent that records every percept it is given and answers from a script.
class ScriptedAgent : public agent::Agent {
 public:
  using Script = std::function<agent::Action(int think_index, const agent::Percept&)>;
  explicit ScriptedAgent(Script script = {}) : script_(std::move(script)) {}

  agent::Action Think(const agent::Percept& percept) override {
    percepts.push_back(percept);
    const int index = static_cast<int>(percepts.size()) - 1;
    return script_ ? script_(index, percept) : agent::Action{};
  }

  std::vector<agent::Percept> percepts;

 private:
  Script script_;
};

referee::RobotSetup Setup(Side side, int unum, double x_m, double y_m, double heading_rad = 0) {
  referee::RobotSetup setup;
  setup.team = side == Side::kLeft ? "Lefties" : "Righties";
  setup.side = side;
  setup.unum = unum;
  setup.pose.torso_position_m = Eigen::Vector3d(x_m, y_m, referee::RobotPose::kBeamTorsoHeightM);
  setup.pose.heading_rad = heading_rad;
  return setup;
}

/// Adds a scripted robot and returns a pointer to its agent (owned by the simulation).
ScriptedAgent* AddScripted(Simulation& sim, const referee::RobotSetup& setup,
                           ScriptedAgent::Script script = {}) {
  auto agent = std::make_unique<ScriptedAgent>(std::move(script));
  ScriptedAgent* raw = agent.get();
  sim.AddRobot(setup, std::move(agent));
  return raw;
}

constexpr auto kHeadYaw = static_cast<size_t>(agent::Index(agent::Joint::kHeadYaw));

}  // namespace

TEST_CASE("an action answering the percept of cycle k first shows in the percept of cycle k+2",
          "[simulation]") {
  const int k = 10;
  Simulation sim(SimulationConfig{});
  ScriptedAgent* agent =
      AddScripted(sim, Setup(Side::kLeft, 2, -3, 0), [&](int index, const agent::Percept&) {
        agent::Action action;
        if (index == k) action.joint_velocity_rad_s[kHeadYaw] = 1.0;  // once, then zero again
        return action;
      });
  sim.Run(k + 5);
  REQUIRE(agent->percepts.size() == static_cast<size_t>(k + 5));
  const auto yaw = [&](int cycle) { return agent->percepts[static_cast<size_t>(cycle)].joint_deg[kHeadYaw]; };
  // Nothing moves the head yaw before the command.
  for (int cycle = 0; cycle <= k + 1; ++cycle) {
    CHECK(std::abs(yaw(cycle) - yaw(0)) < 0.05);
  }
  // One step of 1 rad/s: about 1.15 deg, seen from the percept delivered in cycle k+2 on.
  CHECK(yaw(k + 2) - yaw(k + 1) > 0.5);
  CHECK(yaw(k + 2) - yaw(k + 1) < 1.5);
  CHECK(std::abs(yaw(k + 4) - yaw(k + 2)) < 0.2);  // the command was zeroed again
  // The world shows it one cycle earlier than the agent: after cycle k+1's step.
  CHECK(sim.world().JointVelocityCommands(referee::RobotId{0})[kHeadYaw] == 0.0);
}

TEST_CASE("vision arrives every third cycle, time advances 20 ms a cycle", "[simulation]") {
  Simulation sim(SimulationConfig{});
  ScriptedAgent* agent = AddScripted(sim, Setup(Side::kLeft, 2, -3, 0));
  sim.Run(12);
  REQUIRE(agent->percepts.size() == 12);
  for (size_t cycle = 0; cycle < 12; ++cycle) {
    const agent::Percept& p = agent->percepts[cycle];
    CHECK(p.vision.has_value() == (cycle % 3 == 0));
    CHECK(p.time_s == Approx(0.02 * static_cast<double>(cycle)).margin(1e-12));
    CHECK(p.side == Side::kLeft);
    CHECK(p.unum == 2);
  }
  // Facing +x from (-3, 0): the right goal's posts are in view, the left's are not.
  const agent::Vision& vision = *agent->percepts[3].vision;
  CHECK(vision.landmarks[static_cast<size_t>(agent::Landmark::kG1R)]);
  CHECK_FALSE(vision.landmarks[static_cast<size_t>(agent::Landmark::kG1L)]);
  CHECK(vision.ball);
  CHECK(vision.ball->distance_m == Approx(3.0).epsilon(0.05));
  CHECK(std::abs(vision.ball->horizontal_deg) < 3.0);
  CHECK(sim.cycle() == 12);
}

TEST_CASE("robots see each other's parts with team and unum", "[simulation]") {
  Simulation sim(SimulationConfig{});
  ScriptedAgent* left = AddScripted(sim, Setup(Side::kLeft, 2, -2, 0, 0));
  ScriptedAgent* right = AddScripted(sim, Setup(Side::kRight, 5, 2, 0, std::numbers::pi));
  sim.Run(4);
  for (const auto& [viewer, team, unum] :
       {std::tuple{left, "Righties", 5}, std::tuple{right, "Lefties", 2}}) {
    const agent::Vision& vision = *viewer->percepts[3].vision;
    bool found = false;
    for (const agent::SeenPlayer& player : vision.players) {
      if (player.team == team && player.unum == unum) {
        found = true;
        const auto& head = player.parts[static_cast<size_t>(agent::BodyPart::kHead)];
        REQUIRE(head);
        CHECK(head->distance_m == Approx(4.0).epsilon(0.05));
        CHECK(std::abs(head->horizontal_deg) < 3.0);
      }
    }
    CHECK(found);
  }
}

TEST_CASE("ground truth only in single-robot protocols", "[simulation]") {
  for (const auto protocol : {referee::SimulationProtocol::kGame,
                              referee::SimulationProtocol::kSingleRobot}) {
    SimulationConfig config;
    config.protocol = protocol;
    Simulation sim(config);
    ScriptedAgent* agent = AddScripted(sim, Setup(Side::kLeft, 1, -1, 0.5));
    sim.Run(3);
    for (const agent::Percept& p : agent->percepts) {
      CHECK(p.truth.has_value() == (protocol == referee::SimulationProtocol::kSingleRobot));
      if (p.truth) {
        CHECK(p.truth->torso_position_m.x() == Approx(-1.0).margin(0.02));
        CHECK(p.truth->torso_yaw_rad == Approx(0.0).margin(0.02));
        CHECK(p.truth->ball_position_m);
      }
    }
  }
}

TEST_CASE("say reaches the speaker and its teammates in the percept two cycles later",
          "[simulation]") {
  Simulation sim(SimulationConfig{});
  ScriptedAgent* speaker =
      AddScripted(sim, Setup(Side::kLeft, 1, -3, 0), [](int index, const agent::Percept&) {
        agent::Action action;
        if (index == 0) action.say = "hello";
        if (index == 1) action.say = "bad message";  // rejected: contains a space
        return action;
      });
  ScriptedAgent* mate = AddScripted(sim, Setup(Side::kLeft, 2, -3, 2));
  ScriptedAgent* opponent = AddScripted(sim, Setup(Side::kRight, 2, 3, 0, std::numbers::pi));
  sim.Run(5);
  for (ScriptedAgent* listener : {speaker, mate, opponent}) {
    CHECK(listener->percepts[1].heard.empty());
    REQUIRE(listener->percepts[2].heard.size() == 1);
    CHECK(listener->percepts[2].heard[0].message == "hello");
    CHECK(listener->percepts[3].heard.empty());
  }
  CHECK(speaker->percepts[2].heard[0].self);
  CHECK_FALSE(mate->percepts[2].heard[0].self);
  // The speaker is 2 m to the mate's -y: direction -90 deg in the left team's frame.
  CHECK(mate->percepts[2].heard[0].direction_deg == Approx(-90.0).margin(1.0));
  // The right team's frame is mirrored: the speaker at -x of the field is at its +x.
  CHECK(opponent->percepts[2].heard[0].direction_deg == Approx(0.0).margin(1.0));
}

TEST_CASE("beams act in BeforeKickOff, mirrored for the right team, and are vetoed in PlayOn",
          "[simulation]") {
  auto beam_once = [](int index, const agent::Percept&) {
    agent::Action action;
    if (index == 0) action.beam = agent::Beam{-5.0, 2.0, 0.0};
    return action;
  };
  {
    Simulation sim(SimulationConfig{});
    AddScripted(sim, Setup(Side::kLeft, 1, -1, 0), beam_once);
    AddScripted(sim, Setup(Side::kRight, 1, 1, 0), beam_once);
    sim.Run(2);
    CHECK(sim.beams_realised() == 2);
    const auto& left = sim.world().Readings(referee::RobotId{0});
    CHECK(left.torso_pose.translation().x() == Approx(-5.0).margin(0.05));
    CHECK(left.torso_pose.translation().y() == Approx(2.0).margin(0.05));
    const auto& right = sim.world().Readings(referee::RobotId{1});
    CHECK(right.torso_pose.translation().x() == Approx(5.0).margin(0.05));
    CHECK(right.torso_pose.translation().y() == Approx(-2.0).margin(0.05));
    // Beam angle 0 faces the opponent goal: the right robot now faces -x.
    const Eigen::Vector3d forward = right.torso_pose.linear() * Eigen::Vector3d::UnitY();
    CHECK(forward.x() == Approx(-1.0).margin(0.05));
  }
  {
    SimulationConfig config;
    config.initial_status.play_mode = agent::PlayMode::kPlayOn;
    Simulation sim(config);
    AddScripted(sim, Setup(Side::kLeft, 1, -1, 0), beam_once);
    sim.Run(2);
    CHECK(sim.beams_realised() == 0);
    CHECK(sim.beams_vetoed() == 1);
    CHECK(sim.world().Readings(referee::RobotId{0}).torso_pose.translation().x() ==
          Approx(-1.0).margin(0.05));
  }
}

TEST_CASE("beam geometry: own-half clamp and the right team's mirror", "[simulation]") {
  const referee::FieldModel field = referee::Field2011();
  const auto left = referee::BeamInField(field, Side::kLeft, {3.0, 9.0, 90.0});
  REQUIRE(left);
  CHECK(left->x_m == 0.0);
  CHECK(left->y_m == 7.0);
  CHECK(left->heading_rad == Approx(std::numbers::pi / 2));
  const auto right = referee::BeamInField(field, Side::kRight, {-20.0, 1.0, 0.0});
  REQUIRE(right);
  CHECK(right->x_m == 10.5);
  CHECK(right->y_m == -1.0);
  CHECK(right->heading_rad == Approx(std::numbers::pi));
  CHECK_FALSE(referee::BeamInField(field, Side::kLeft, {std::nan(""), 0.0, 0.0}));
  CHECK(referee::BeamAllowedIn(agent::PlayMode::kBeforeKickOff));
  CHECK(referee::BeamAllowedIn(agent::PlayMode::kGoalLeft));
  CHECK(referee::BeamAllowedIn(agent::PlayMode::kGoalRight));
  CHECK_FALSE(referee::BeamAllowedIn(agent::PlayMode::kPlayOn));
  CHECK_FALSE(referee::BeamAllowedIn(agent::PlayMode::kKickOffLeft));
}

namespace {

/// A rules hook that records its calls, starts play at once and can forbid every beam.
class RecordingRules : public referee::RulesHook {
 public:
  void AfterStep(referee::World& world, referee::GameStatus& status) override {
    step_times.push_back(world.time_s());
    status.play_mode = agent::PlayMode::kPlayOn;
    status.game_time_s += 0.5;  // a recognisable clock
  }
  bool AllowBeam(const referee::World& world, const referee::GameStatus& status,
                 referee::RobotId robot) const override {
    return allow_beams && RulesHook::AllowBeam(world, status, robot);
  }
  std::vector<double> step_times;
  bool allow_beams = true;
};

}  // namespace

TEST_CASE("the rules hook runs once per cycle after the step and owns the game clock",
          "[simulation]") {
  Simulation sim(SimulationConfig{});
  ScriptedAgent* agent = AddScripted(sim, Setup(Side::kLeft, 1, -2, 0));
  RecordingRules rules;
  sim.SetRules(&rules);
  sim.Run(4);
  REQUIRE(rules.step_times.size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    CHECK(rules.step_times[i] == Approx(0.02 * static_cast<double>(i + 1)));
  }
  // The percept built after cycle 0's rules (delivered in cycle 1) shows their play mode.
  CHECK(agent->percepts[0].play_mode == agent::PlayMode::kBeforeKickOff);
  CHECK(agent->percepts[1].play_mode == agent::PlayMode::kPlayOn);
  CHECK(agent->percepts[3].game_time_s == Approx(1.5));
  CHECK(sim.status().game_time_s == Approx(2.0));
}

TEST_CASE("the rules hook can veto beams", "[simulation]") {
  Simulation sim(SimulationConfig{});
  AddScripted(sim, Setup(Side::kLeft, 1, -1, 0), [](int index, const agent::Percept&) {
    agent::Action action;
    if (index == 0) action.beam = agent::Beam{-5.0, 0.0, 0.0};
    return action;
  });
  RecordingRules rules;
  rules.allow_beams = false;
  sim.SetRules(&rules);
  sim.Run(2);
  CHECK(sim.beams_vetoed() == 1);
  CHECK(sim.beams_realised() == 0);
}

TEST_CASE("without rules the game clock runs except in BeforeKickOff", "[simulation]") {
  {
    Simulation sim(SimulationConfig{});
    sim.AddRobot(Setup(Side::kLeft, 1, -1, 0), nullptr);
    sim.Run(5);
    CHECK(sim.status().game_time_s == 0.0);
  }
  SimulationConfig config;
  config.initial_status.play_mode = agent::PlayMode::kPlayOn;
  Simulation sim(config);
  sim.AddRobot(Setup(Side::kLeft, 1, -1, 0), nullptr);
  sim.Run(5);
  CHECK(sim.status().game_time_s == Approx(0.1));
  CHECK(sim.DeliveredPercept(referee::RobotId{0}));
  CHECK(sim.PendingPercept(referee::RobotId{0}).game_time_s == Approx(0.1));
}

TEST_CASE("vision noise is seeded per run and robot", "[simulation]") {
  auto first_ball = [](uint64_t seed, int unum) {
    SimulationConfig config;
    config.seed = seed;
    Simulation sim(config);
    ScriptedAgent* agent = AddScripted(sim, Setup(Side::kLeft, unum, -3, 0));
    sim.Run(1);
    return std::pair{agent->percepts[0].vision->ball->horizontal_deg,
                     sim.CalibrationOffset(referee::RobotId{0})};
  };
  const auto a = first_ball(42, 2), b = first_ball(42, 2), c = first_ball(43, 2),
             d = first_ball(42, 3);
  CHECK(a.first == b.first);
  CHECK(a.second == b.second);
  CHECK(a.first != c.first);
  CHECK(a.second != d.second);
  CHECK(a.second.cwiseAbs().maxCoeff() <= 0.005);
}

TEST_CASE("robots cannot join after the first cycle", "[simulation]") {
  Simulation sim(SimulationConfig{});
  sim.AddRobot(Setup(Side::kLeft, 1, -1, 0), nullptr);
  sim.Cycle();
  CHECK_THROWS_AS(sim.AddRobot(Setup(Side::kLeft, 2, -2, 0), nullptr), core::Error);
}

TEST_CASE("without a ball on the field vision and ground truth omit it", "[simulation]") {
  SimulationConfig config;
  config.protocol = referee::SimulationProtocol::kSingleRobot;
  config.ball_on_field = false;
  Simulation sim(config);
  ScriptedAgent* agent = AddScripted(sim, Setup(Side::kLeft, 1, -3, 0));
  sim.Run(1);
  REQUIRE(agent->percepts[0].vision);
  CHECK_FALSE(agent->percepts[0].vision->ball);
  CHECK(agent->percepts[0].vision->landmarks[static_cast<size_t>(agent::Landmark::kG1R)]);
  REQUIRE(agent->percepts[0].truth);
  CHECK_FALSE(agent->percepts[0].truth->ball_position_m);
}
