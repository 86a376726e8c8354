#include "referee/simulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.h"
#include "referee/perceptors.h"

namespace referee {

namespace {

std::string_view SideName(agent::Side side) {
  return side == agent::Side::kLeft ? "left" : "right";
}

}  // namespace

bool BeamAllowedIn(agent::PlayMode mode) {
  return mode == agent::PlayMode::kBeforeKickOff || mode == agent::PlayMode::kGoalLeft ||
         mode == agent::PlayMode::kGoalRight;
}

bool RulesHook::AllowBeam(const World& /*world*/, const GameStatus& status,
                          RobotId /*robot*/) const {
  return BeamAllowedIn(status.play_mode);
}

std::optional<FieldBeam> BeamInField(const FieldModel& field, agent::Side side,
                                     const agent::Beam& beam) {
  if (!std::isfinite(beam.x_m) || !std::isfinite(beam.y_m) || !std::isfinite(beam.rot_deg)) {
    return std::nullopt;
  }
  const double x = std::clamp(beam.x_m, -field.half_length_m(), 0.0);
  const double y = std::clamp(beam.y_m, -field.half_width_m(), field.half_width_m());
  const double rot_deg = side == agent::Side::kLeft ? beam.rot_deg : beam.rot_deg + 180.0;
  const double sign = side == agent::Side::kLeft ? 1.0 : -1.0;
  return FieldBeam{sign * x, sign * y, rot_deg * std::numbers::pi / 180.0};
}

Simulation::Simulation(const SimulationConfig& config)
    : config_(config),
      world_(std::make_unique<World>(config.field, config.profile, config.seed)),
      status_(config.initial_status),
      static_scene_(StaticScene(config.field)) {
  if (config.vision.interval_cycles < 1) {
    throw core::UsageError("vision interval {} cycles is not positive; accepted: 1 or more (3 "
                           "in SimSpark 2011)",
                           config.vision.interval_cycles);
  }
}

Simulation::~Simulation() = default;

RobotId Simulation::AddRobot(const RobotSetup& setup, std::unique_ptr<agent::Agent> agent) {
  if (started_) {
    throw core::UsageError("robot {} {} added after the first cycle; add every robot before "
                           "Cycle()/Run()",
                           SideName(setup.side), setup.unum);
  }
  Robot robot;
  robot.setup = setup;
  robot.id = world_->AddRobot(setup.side, setup.unum, setup.pose);
  robot.agent = std::move(agent);
  const std::string stream = fmt::format("vision/{}/{}", SideName(setup.side), setup.unum);
  core::Rng calibration_rng(core::DeriveSeed(config_.seed, stream + "/calibration"));
  robot.calibration_offset_m = DrawCalibrationOffset(config_.vision, calibration_rng);
  robot.vision_rng = core::Rng(core::DeriveSeed(config_.seed, stream + "/noise"));
  robot.hear = InitialHearState(config_.hear);
  HOLOWALK_CHECK(robot.id.index == static_cast<int>(robots_.size()), "robot index {} vs {}",
                 robot.id.index, robots_.size());
  robots_.push_back(std::move(robot));
  return robots_.back().id;
}

void Simulation::SetRules(RulesHook* rules) { rules_ = rules; }

const Simulation::Robot& Simulation::RobotAt(RobotId robot) const {
  HOLOWALK_CHECK(robot.index >= 0 && robot.index < num_robots(), "robot index {} of {}",
                 robot.index, num_robots());
  return robots_[static_cast<size_t>(robot.index)];
}

const RobotSetup& Simulation::setup(RobotId robot) const { return RobotAt(robot).setup; }
agent::Agent* Simulation::agent(RobotId robot) const { return RobotAt(robot).agent.get(); }
const agent::Percept& Simulation::PendingPercept(RobotId robot) const {
  return RobotAt(robot).pending_percept;
}
const std::optional<agent::Percept>& Simulation::DeliveredPercept(RobotId robot) const {
  return RobotAt(robot).delivered_percept;
}
const std::optional<agent::Action>& Simulation::PendingAction(RobotId robot) const {
  return RobotAt(robot).pending_action;
}
const Eigen::Vector3d& Simulation::CalibrationOffset(RobotId robot) const {
  return RobotAt(robot).calibration_offset_m;
}

void Simulation::ApplyActions() {
  // Bodies as the say broadcast sees them: torso positions after the last step.
  std::vector<HearBody> bodies;
  bodies.reserve(robots_.size());
  for (const Robot& robot : robots_) {
    bodies.push_back({robot.setup.side, robot.setup.unum,
                      world_->Readings(robot.id).torso_pose.translation()});
  }
  std::vector<HearState> hear_states;
  hear_states.reserve(robots_.size());
  for (Robot& robot : robots_) hear_states.push_back(std::move(robot.hear));

  for (size_t i = 0; i < robots_.size(); ++i) {
    Robot& robot = robots_[i];
    if (!robot.pending_action) continue;
    const agent::Action& action = *robot.pending_action;
    world_->SetJointVelocities(robot.id, action.joint_velocity_rad_s);
    if (action.beam) {
      const bool allowed = rules_ ? rules_->AllowBeam(*world_, status_, robot.id)
                                  : BeamAllowedIn(status_.play_mode);
      const auto target = BeamInField(config_.field, robot.setup.side, *action.beam);
      if (allowed && target) {
        world_->Beam(robot.id, target->x_m, target->y_m, target->heading_rad);
        ++beams_realised_;
      } else {
        ++beams_vetoed_;
      }
    }
    if (action.say) Broadcast(config_.hear, bodies[i], *action.say, bodies, hear_states);
    robot.pending_action.reset();
  }
  for (size_t i = 0; i < robots_.size(); ++i) robots_[i].hear = std::move(hear_states[i]);
}

void Simulation::DeliverPercepts() {
  for (Robot& robot : robots_) {
    robot.delivered_percept = robot.pending_percept;
    if (robot.agent) robot.pending_action = robot.agent->Think(*robot.delivered_percept);
  }
}

void Simulation::BuildPercepts() {
  const bool vision_now = IsVisionCycle(config_.vision, percept_builds_);
  const std::optional<Eigen::Vector3d> ball =
      config_.ball_on_field ? std::optional<Eigen::Vector3d>(world_->Ball().position_m)
                            : std::nullopt;
  VisionScene scene;
  if (vision_now) {
    scene = static_scene_;
    scene.ball_m = ball;
    for (const Robot& robot : robots_) {
      const RobotReadings& readings = world_->Readings(robot.id);
      scene.robots.push_back({robot.setup.team, robot.setup.unum,
                              readings.torso_pose.translation(), readings.part_positions_m});
    }
  }
  const PerceptClock clock{world_->time_s(), status_.game_time_s, status_.play_mode};
  for (Robot& robot : robots_) {
    const RobotReadings& readings = world_->Readings(robot.id);
    std::optional<agent::Vision> vision;
    if (vision_now) {
      vision = See(config_.vision, scene, readings.head_pose, robot.calibration_offset_m,
                   robot.vision_rng);
    }
    std::optional<agent::GroundTruth> truth;
    if (config_.protocol == SimulationProtocol::kSingleRobot) truth = TruthOf(readings, ball);
    robot.pending_percept =
        BuildPercept(readings, clock, std::move(vision),
                     CollectHeard(config_.hear, robot.hear, status_.game_time_s),
                     std::move(truth));
  }
  ++percept_builds_;
}

void Simulation::Cycle() {
  if (!started_) {
    started_ = true;
    BuildPercepts();  // the percept of the initial state, delivered in the first cycle
  }
  ApplyActions();     // 1. actions sent in the previous cycle
  DeliverPercepts();  // 2. percepts built at the end of the previous cycle; agents reply
  world_->Step();     // 3. one physics step
  if (rules_) {       // 4. rules and the game clock
    rules_->AfterStep(*world_, status_);
  } else if (status_.play_mode != agent::PlayMode::kBeforeKickOff &&
             status_.play_mode != agent::PlayMode::kGameOver) {
    status_.game_time_s += World::kStepS;
  }
  BuildPercepts();  // 5. percepts of the state after the step
  ++cycle_;
}

void Simulation::Run(int64_t cycles) {
  for (int64_t i = 0; i < cycles; ++i) Cycle();
}

}  // namespace referee
