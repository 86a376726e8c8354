#include "agent/behavior/movement.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace agent::behavior {

std::string_view MovementPolicyName(MovementPolicy policy) {
  return policy == MovementPolicy::kTurnToward ? "turn-toward" : "holonomic";
}

MovementPolicy MovementPolicyByName(std::string_view name) {
  if (name == "turn-toward") return MovementPolicy::kTurnToward;
  if (name == "holonomic") return MovementPolicy::kHolonomic;
  throw core::UsageError("movement policy `{}` is unknown; accepted: turn-toward, holonomic", name);
}

double BearingDeg(const Pose& self, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2d r = ToRobot(self, point_m);
  return std::atan2(r.y(), r.x()) / kDegToRad;
}

namespace {
TargetCommand GoToUnclamped(const MovementParams& params, MovementPolicy policy, const Pose& self,
                            const MoveGoal& goal);
}  // namespace

TargetCommand GoTo(const MovementParams& params, MovementPolicy policy, const Pose& self,
                   const MoveGoal& goal) {
  TargetCommand command = GoToUnclamped(params, policy, self, goal);
  if (command.heading_deg)
    command.heading_deg = std::clamp(*command.heading_deg, -params.max_heading_error_deg,
                                     params.max_heading_error_deg);
  return command;
}

namespace {
TargetCommand GoToUnclamped(const MovementParams& params, MovementPolicy policy, const Pose& self,
                            const MoveGoal& goal) {
  TargetCommand command;
  const Eigen::Vector2d relative = ToRobot(self, goal.target_m);
  const double distance = relative.norm();
  command.x_m = relative.x();
  command.y_m = relative.y();
  command.arrive_radius_m = params.arrive_radius_m;
  command.slow_radius_m = goal.through ? 1e-3 : params.slow_radius_m;
  auto heading_error_deg = [&](double team_heading_rad) {
    return Wrap(team_heading_rad - self.heading_rad) / kDegToRad;
  };
  if (goal.face_point_m && (*goal.face_point_m - self.position_m).norm() > 0.05) {
    command.heading_deg = BearingDeg(self, *goal.face_point_m);
    return command;
  }
  const bool arrived = distance <= params.arrive_radius_m;
  if (policy == MovementPolicy::kTurnToward) {
    if (distance > params.straight_radius_m) {
      command.heading_deg = std::atan2(relative.y(), relative.x()) / kDegToRad;
    } else if (arrived && goal.final_heading_rad) {
      command.heading_deg = heading_error_deg(*goal.final_heading_rad);
    }
  } else if (goal.final_heading_rad) {
    command.heading_deg = heading_error_deg(*goal.final_heading_rad);
  }
  return command;
}
}  // namespace

}  // namespace agent::behavior
