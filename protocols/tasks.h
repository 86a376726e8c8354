#pragma once
// The sprint and driveBallToGoal2 single-robot scenarios (DESIGN 6.3, paper 5.2-5.3). Raw
// measurements only; params/task.h turns them into fitness. The goToTarget course scenario is
// in protocols/course.h.
//
// sprint: the speed protocol's forward trial (protocols/speed_run.h): beam to the centre with the
// jitter, stand 1 s, walk forward at full speed for 10 s from a stop; the measurement is the
// torso's displacement along the starting heading.
//
// driveBallToGoal2: ball at rest on the centre spot; the robot starts 0.5-2.0 m from it at a
// uniformly random bearing and with a uniformly random yaw (its own stream of the pose seed;
// the random pose replaces DESIGN 6.1's jitter); for `seconds` (15) a simple dribbling
// behaviour (DribbleGoal below) drives the ball toward the opponent goal centre (+x goal line,
// y = 0) with the ground truth of the robot and the ball (single-robot protocol). The
// measurement is the ball's progress: the decrease of its distance to the goal centre, and the
// falls. A physics failure ends the run, which then counts as fallen with no progress.

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "protocols/course.h"
#include "referee/field_model.h"
#include "referee/physics_profile.h"

namespace protocols {

struct SprintConfig {
  referee::FieldModel field = referee::Field2011();
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFast;
  uint64_t seed = 0;
  double stand_s = 1.0;
  double walk_s = 10.0;  ///< paper 5.2: ten seconds from a complete stop
  /// Called after every cycle (replays); may not change the run.
  std::function<void(const referee::Simulation&)> observer;
};

struct SprintResult {
  uint64_t seed = 0;
  double distance_m = 0;  ///< torso displacement along the starting heading
  int falls = 0;
  bool physics_failure = false;
  std::string error;
  double simulated_s = 0;
  double wall_s = 0;
};

/// One sprint trial with one set.
SprintResult RunSprint(const SprintConfig& config, const agent::walk::WalkParams& walk);

struct DriveBallConfig {
  referee::FieldModel field = referee::Field2011();
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFast;
  uint64_t seed = 0;  ///< the pose's seed: start pose and every stream of the run
  agent::behavior::TaskPolicy policy = agent::behavior::TaskPolicy::kTurnToward;
  double seconds = 15.0;        ///< paper 5.3
  double min_distance_m = 0.5;  ///< robot-ball start distance range (DESIGN 6.3)
  double max_distance_m = 2.0;
  /// Called after every cycle (replays); may not change the run.
  std::function<void(const referee::Simulation&)> observer;
};

struct DriveBallResult {
  uint64_t seed = 0;
  Eigen::Vector3d start_pose = Eigen::Vector3d::Zero();  ///< x, y, heading (rad)
  double progress_m = 0;  ///< decrease of the ball's distance to the opponent goal centre
  int falls = 0;          ///< upright -> fallen transitions (world's test)
  bool physics_failure = false;
  std::string error;
  std::array<int64_t, 3> role_cycles{};  ///< cycles in goToTarget, sprint, positioning
  double simulated_s = 0;
  double wall_s = 0;
};

/// The random start pose of a driveBallToGoal2 run: x, y, heading (rad), ball at the origin.
Eigen::Vector3d DriveBallStartPose(const DriveBallConfig& config);

/// One driveBallToGoal2 run from the pose `config.seed` draws.
DriveBallResult RunDriveBall(const DriveBallConfig& config, const agent::behavior::TaskWalkSets& sets);

/// Note: a deliberately simple dribbling behaviour for the positioning task (to be
/// merged with agent/behavior/dribble.*): get behind the ball on the ball-goal line (going
/// round it on the near side when in front of it, facing the ball within 1 m), then walk
/// through it toward the goal at full speed, facing the goal.
agent::behavior::TaskGoal DribbleGoal(const Eigen::Vector2d& self_m, double yaw_rad, const Eigen::Vector2d& ball_m,
                     const Eigen::Vector2d& goal_m);

}  // namespace protocols
