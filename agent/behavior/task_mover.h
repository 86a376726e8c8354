#pragma once
// The task agent of the single-robot tasks (DESIGN 5, 6.3): a Walker steered from the ground
// truth in each percept toward a goal the scenario sets (stand, or go to a point), under a
// movement policy, switching walk sets by Final's rule. A small, self-contained counterpart of
// the soccer behaviour's movement policies (movement.h) and set switching (set_switching.h),
// kept apart so the learning tasks do not change when the soccer behaviour does.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "agent/percept.h"
#include "agent/walk/walk_params.h"
#include "agent/walker.h"

namespace agent::behavior {

/// How the task agent moves toward a target (DESIGN 5).
enum class TaskPolicy {
  kHolonomic = 0,  ///< walk straight at the target, orientation unchanged
  kTurnToward,     ///< walk at the target and turn toward its bearing; straight within 1 m
};
std::string_view TaskPolicyName(TaskPolicy policy);  ///< "holonomic", "turn-toward"
TaskPolicy TaskPolicyByName(std::string_view name);

/// The walk parameter sets an agent under test uses, by role (DESIGN 5). With only
/// `go_to_target` the agent uses one set; with `sprint` it switches to sprint when the target's
/// bearing is within 15 deg of its heading; with `positioning` too, it uses positioning within
/// 0.8 m of the ball (Final's rule), each with a small hysteresis.
struct TaskWalkSets {
  agent::walk::WalkParams go_to_target;
  std::optional<agent::walk::WalkParams> sprint;
  std::optional<agent::walk::WalkParams> positioning;
};

enum class TaskSetRole { kGoToTarget = 0, kSprint, kPositioning };

/// Final's switching rule with hysteresis (DESIGN 5): positioning within 0.8 m of the ball
/// (leaves beyond 0.9 m); else sprint when |bearing| <= 15 deg (leaves beyond 20 deg); else
/// goToTarget. Roles the sets lack are skipped.
TaskSetRole SwitchSet(const TaskWalkSets& sets, TaskSetRole current, double target_bearing_deg,
                      std::optional<double> ball_distance_m);

/// What the task agent is asked to do, in the field frame.
struct TaskGoal {
  enum class Kind { kStand, kGoTo } kind = Kind::kStand;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
  /// Wanted final heading (field frame, rad), if any (dribbling: face the goal).
  std::optional<double> heading_rad;
  /// Keep facing this point (turn-toward agents circling the ball).
  std::optional<Eigen::Vector2d> face_point_m;
  /// Full speed through the target (dribbling through the ball): no slowing down near it.
  bool through = false;
};

/// An agent::Agent for single-robot tasks: a Walker steered from the ground truth in each
/// percept toward the goal the scenario sets, under a movement policy, switching sets.
class TaskMover : public agent::Agent {
 public:
  TaskMover(TaskWalkSets sets, TaskPolicy policy);
  void SetGoal(const TaskGoal& goal) { goal_ = goal; }
  agent::Action Think(const agent::Percept& percept) override;
  const agent::Walker& walker() const { return walker_; }
  TaskSetRole role() const { return role_; }
  /// Cycles spent in each role so far (goToTarget, sprint, positioning).
  const std::array<int64_t, 3>& role_cycles() const { return role_cycles_; }

  static constexpr double kStraightRadiusM = 1.0;  ///< turn-toward: no turning within this
 private:
  TaskWalkSets sets_;
  TaskPolicy policy_;
  agent::Walker walker_;
  TaskGoal goal_;
  TaskSetRole role_ = TaskSetRole::kGoToTarget;
  bool standing_ = true;
  std::array<int64_t, 3> role_cycles_{};
};

}  // namespace agent::behavior
