#include "agent/behavior/task_mover.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.h"
#include "core/text.h"

namespace agent::behavior {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double WrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

std::string_view TaskPolicyName(TaskPolicy policy) {
  return policy == TaskPolicy::kTurnToward ? "turn-toward" : "holonomic";
}

TaskPolicy TaskPolicyByName(std::string_view name) {
  if (name == "holonomic") return TaskPolicy::kHolonomic;
  if (name == "turn-toward") return TaskPolicy::kTurnToward;
  throw core::UsageError("policy `{}` is not a movement policy{}; accepted: holonomic, turn-toward",
                         name, core::DidYouMean(name, {"holonomic", "turn-toward"}));
}

TaskSetRole SwitchSet(const TaskWalkSets& sets, TaskSetRole current, double target_bearing_deg,
                      std::optional<double> ball_distance_m) {
  // Final's rule (DESIGN 5, paper 5.2-5.3) with hysteresis: enter positioning at 0.8 m, leave
  // beyond 0.9 m; enter sprint within 15 deg, leave beyond 20 deg.
  if (sets.positioning && ball_distance_m) {
    const double limit = current == TaskSetRole::kPositioning ? 0.9 : 0.8;
    if (*ball_distance_m <= limit) return TaskSetRole::kPositioning;
  }
  if (sets.sprint) {
    const double limit = current == TaskSetRole::kSprint ? 20.0 : 15.0;
    if (std::abs(target_bearing_deg) <= limit) return TaskSetRole::kSprint;
  }
  return TaskSetRole::kGoToTarget;
}

namespace {
const agent::walk::WalkParams& SetFor(const TaskWalkSets& sets, TaskSetRole role) {
  if (role == TaskSetRole::kSprint && sets.sprint) return *sets.sprint;
  if (role == TaskSetRole::kPositioning && sets.positioning) return *sets.positioning;
  return sets.go_to_target;
}
}  // namespace

TaskMover::TaskMover(TaskWalkSets sets, TaskPolicy policy)
    : sets_(std::move(sets)), policy_(policy), walker_(sets_.go_to_target) {}

agent::Action TaskMover::Think(const agent::Percept& percept) {
  if (percept.truth) {
    const Eigen::Vector2d self = percept.truth->torso_position_m.head<2>();
    const double yaw = percept.truth->torso_yaw_rad;
    auto relative = [&](const Eigen::Vector2d& field_point) {
      const Eigen::Vector2d d = field_point - self;
      return Eigen::Vector2d(std::cos(yaw) * d.x() + std::sin(yaw) * d.y(),
                             -std::sin(yaw) * d.x() + std::cos(yaw) * d.y());
    };
    if (goal_.kind == TaskGoal::Kind::kStand) {
      if (!standing_) walker_.SetCommand(agent::WalkCommand{});  // walk in place, then stand
      standing_ = true;
    } else {
      standing_ = false;
      const Eigen::Vector2d rel = relative(goal_.target_m);
      const double distance = rel.norm();
      const double bearing_deg = std::atan2(rel.y(), rel.x()) / kDegToRad;
      std::optional<double> ball_distance;
      if (percept.truth->ball_position_m)
        ball_distance = (percept.truth->ball_position_m->head<2>() - self).norm();
      const TaskSetRole role =
          SwitchSet(sets_, role_, distance > 1e-3 ? bearing_deg : 0.0, ball_distance);
      if (role != role_) {
        walker_.SetParams(SetFor(sets_, role));
        role_ = role;
      }
      agent::TargetCommand command;
      command.x_m = rel.x();
      command.y_m = rel.y();
      command.slow_radius_m = goal_.through ? 1e-3 : 0.3;
      command.arrive_radius_m = goal_.through ? 0.0 : 0.05;
      if (goal_.face_point_m) {
        const Eigen::Vector2d f = relative(*goal_.face_point_m);
        command.heading_deg = std::atan2(f.y(), f.x()) / kDegToRad;
      } else if (policy_ == TaskPolicy::kTurnToward && distance > kStraightRadiusM) {
        command.heading_deg = bearing_deg;
      } else if (goal_.heading_rad) {
        command.heading_deg = WrapPi(*goal_.heading_rad - yaw) / kDegToRad;
      }
      walker_.SetTarget(command);
    }
  }
  ++role_cycles_[static_cast<size_t>(role_)];
  return walker_.Think(percept);
}

}  // namespace agent::behavior
