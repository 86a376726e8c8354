#include "protocols/tasks.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/error.h"
#include "core/random.h"
#include "referee/simulation.h"
#include "protocols/single_robot.h"
#include "protocols/speed_run.h"

namespace protocols {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

SprintResult RunSprint(const SprintConfig& config, const agent::walk::WalkParams& walk) {
  SpeedTrialConfig speed;
  speed.field = config.field;
  speed.profile = config.profile;
  speed.seed = config.seed;
  speed.direction_deg = 0.0;
  speed.stand_s = config.stand_s;
  speed.walk_s = config.walk_s;
  speed.observer = config.observer;
  const SpeedTrialResult trial = RunSpeedTrial(speed, walk);
  SprintResult result;
  result.seed = config.seed;
  result.distance_m = trial.distance_m;
  result.falls = trial.falls;
  result.physics_failure = trial.physics_failure;
  result.error = trial.error;
  result.simulated_s = trial.simulated_s;
  result.wall_s = trial.wall_s;
  return result;
}

Eigen::Vector3d DriveBallStartPose(const DriveBallConfig& config) {
  core::Rng rng(core::DeriveSeed(config.seed, "task/drive-ball-start"));
  const double distance = rng.Uniform(config.min_distance_m, config.max_distance_m);
  const double bearing = rng.Uniform(-kPi, kPi);
  const double yaw = rng.Uniform(-kPi, kPi);
  return Eigen::Vector3d(distance * std::cos(bearing), distance * std::sin(bearing), yaw);
}

agent::behavior::TaskGoal DribbleGoal(const Eigen::Vector2d& self_m, double yaw_rad, const Eigen::Vector2d& ball_m,
                     const Eigen::Vector2d& goal_m) {
  constexpr double kBehindM = 0.22;  // torso centre behind the ball's centre when aligned
  constexpr double kAlignedLateralM = 0.07;
  constexpr double kAlignedHeadingRad = 20.0 * kPi / 180.0;
  constexpr double kSideStepM = 0.4;  // how wide to go round a ball the robot is in front of
  agent::behavior::TaskGoal goal;
  goal.kind = agent::behavior::TaskGoal::Kind::kGoTo;
  Eigen::Vector2d dir = goal_m - ball_m;
  if (dir.norm() < 1e-6) dir = Eigen::Vector2d::UnitX();
  dir.normalize();
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  const Eigen::Vector2d offset = self_m - ball_m;
  const double along = offset.dot(dir);  // < 0: behind the ball
  const double lateral = offset.dot(normal);
  const double goal_heading = std::atan2(dir.y(), dir.x());
  const double heading_error = std::remainder(yaw_rad - goal_heading, 2.0 * kPi);
  if (along < -0.05 && along > -0.45 && std::abs(lateral) < kAlignedLateralM &&
      std::abs(heading_error) < kAlignedHeadingRad) {
    // Aligned behind the ball: walk through it toward the goal.
    goal.target_m = ball_m + dir * 1.0;
    goal.heading_rad = goal_heading;
    goal.through = true;
    return goal;
  }
  const Eigen::Vector2d behind = ball_m - dir * kBehindM;
  if (along > -0.1) {
    // In front of (or level with) the ball: go round it on the near side first.
    const double side = lateral >= 0 ? 1.0 : -1.0;
    goal.target_m = ball_m - dir * kBehindM + normal * (side * kSideStepM);
  } else {
    goal.target_m = behind;
  }
  if (offset.norm() < 1.0) {
    goal.face_point_m = ball_m;  // circling the ball: keep facing it (paper Section 5)
  }
  goal.heading_rad = goal_heading;
  return goal;
}

DriveBallResult RunDriveBall(const DriveBallConfig& config, const agent::behavior::TaskWalkSets& sets) {
  const auto wall_start = std::chrono::steady_clock::now();
  DriveBallResult result;
  result.seed = config.seed;

  referee::Simulation sim(SingleRobotConfig(config.field, config.profile, config.seed, true));

  const Eigen::Vector3d start = DriveBallStartPose(config);
  result.start_pose = start;
  referee::RobotPose pose;
  pose.torso_position_m.x() = start.x();
  pose.torso_position_m.y() = start.y();
  pose.heading_rad = start.z();
  auto mover_owned = std::make_unique<agent::behavior::TaskMover>(sets, config.policy);
  agent::behavior::TaskMover* mover = mover_owned.get();
  const referee::RobotId robot =
      sim.AddRobot(referee::RobotSetup{"holowalk", agent::Side::kLeft, 2, pose}, std::move(mover_owned));
  sim.mutable_world().SetBall(Eigen::Vector3d(0, 0, config.field.ball_radius_m),
                              Eigen::Vector3d::Zero());
  const Eigen::Vector2d goal(config.field.half_length_m(), 0.0);
  const double start_distance = (sim.world().Ball().position_m.head<2>() - goal).norm();

  bool was_fallen = false;
  try {
    const auto cycles = static_cast<int64_t>(std::llround(config.seconds / referee::World::kStepS));
    for (int64_t i = 0; i < cycles; ++i) {
      const auto& before = sim.world().Readings(robot);
      const Eigen::Vector3d forward = before.torso_pose.linear() * Eigen::Vector3d::UnitY();
      mover->SetGoal(DribbleGoal(before.torso_pose.translation().head<2>(),
                                 std::atan2(forward.y(), forward.x()),
                                 sim.world().Ball().position_m.head<2>(), goal));
      sim.Cycle();
      if (config.observer) config.observer(sim);
      const auto& r = sim.world().Readings(robot);
      const bool fallen = referee::IsFallen(r);
      if (fallen && !was_fallen) ++result.falls;
      was_fallen = fallen;
    }
    result.progress_m = start_distance - (sim.world().Ball().position_m.head<2>() - goal).norm();
  } catch (const core::Error& e) {
    if (e.kind() != core::ErrorKind::kPhysics) throw;
    result.physics_failure = true;
    result.error = e.what();
    result.progress_m = 0;
    result.falls = std::max(result.falls, 1);
  }
  result.role_cycles = mover->role_cycles();
  result.simulated_s = sim.world().time_s();
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace protocols
