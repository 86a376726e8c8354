#include "protocols/speed_run.h"

#include <chrono>
#include <cmath>
#include <numbers>

#include "agent/walk/trajectories.h"
#include "agent/walker.h"
#include "core/error.h"
#include "referee/simulation.h"
#include "protocols/single_robot.h"
#include "protocols/solo_walker.h"

namespace protocols {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double WrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

SpeedTrialResult RunSpeedTrial(const SpeedTrialConfig& config,
                               const agent::walk::WalkParams& walk) {
  const auto wall_start = std::chrono::steady_clock::now();
  SpeedTrialResult result;
  result.seed = config.seed;
  result.direction_deg = config.direction_deg;

  referee::Simulation sim(SingleRobotConfig(config.field, config.profile, config.seed, false));
  const referee::RobotPose pose = JitteredCentrePose(config.seed, "speed/start-jitter",
                                            config.jitter_position_m, config.jitter_heading_deg);

  const auto [robot, walker] = AddSoloWalker(sim, config.field, walk, pose);

  const auto stand_cycles = static_cast<int64_t>(std::llround(config.stand_s / referee::World::kStepS));
  const auto walk_cycles = static_cast<int64_t>(std::llround(config.walk_s / referee::World::kStepS));
  bool was_fallen = false;
  auto track_falls = [&] {
    const auto& r = sim.world().Readings(robot);
    const bool fallen = referee::IsFallen(r);
    if (fallen && !was_fallen) ++result.falls;
    if (fallen) result.time_fallen_s += referee::World::kStepS;
    was_fallen = fallen;
  };

  try {
    walker->Stand();
    for (int64_t i = 0; i < stand_cycles; ++i) {
      sim.Cycle();
      if (config.observer) config.observer(sim);
      track_falls();
    }
    const auto& start = sim.world().Readings(robot);
    const Eigen::Vector3d start_position = start.torso_pose.translation();
    const double start_heading = Heading(start);

    agent::WalkCommand command;
    if (config.turn) {
      command.turn_deg = walk.max_step_turn_rad / kDegToRad;
    } else {
      const auto step = agent::walk::DirectionalStep(walk, config.direction_deg);
      command.forward_mm = step.x_mm;
      command.left_mm = step.y_mm;
    }
    walker->SetCommand(command);

    double previous_heading = start_heading;
    // Holding the heading: a target 10 m away along d (start frame), re-expressed in the
    // robot's frame every cycle, with the heading error as the wanted turn.
    const double d_world = start_heading + config.direction_deg * kDegToRad;
    auto steer = [&] {
      const auto& r = sim.world().Readings(robot);
      const double heading = Heading(r);
      const double bearing = WrapPi(d_world - heading);
      agent::TargetCommand target;
      target.x_m = 10.0 * std::cos(bearing);
      target.y_m = 10.0 * std::sin(bearing);
      target.heading_deg = WrapPi(start_heading - heading) / kDegToRad;
      walker->SetTarget(target);
    };
    for (int64_t i = 0; i < walk_cycles; ++i) {
      if (config.hold_heading && !config.turn) steer();
      sim.Cycle();
      if (config.observer) config.observer(sim);
      track_falls();
      const double heading = Heading(sim.world().Readings(robot));
      result.turned_deg += WrapPi(heading - previous_heading) / kDegToRad;
      previous_heading = heading;
    }
    const Eigen::Vector3d moved = sim.world().Readings(robot).torso_pose.translation() - start_position;
    const double d = start_heading + config.direction_deg * kDegToRad;
    const Eigen::Vector2d along(std::cos(d), std::sin(d));
    const Eigen::Vector2d across(-std::sin(d), std::cos(d));
    result.distance_m = along.dot(moved.head<2>());
    result.drift_m = across.dot(moved.head<2>());
  } catch (const core::Error& e) {
    if (e.kind() != core::ErrorKind::kPhysics) throw;
    result.physics_failure = true;
    result.error = e.what();
  }
  result.simulated_s = sim.world().time_s();
  result.speed_m_s = result.distance_m / config.walk_s;
  result.turn_rate_deg_s = result.turned_deg / config.walk_s;
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace protocols
