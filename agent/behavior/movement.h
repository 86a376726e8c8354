#pragma once
// Going to a target under an agent's movement policy (DESIGN 5), as a walker TargetCommand:
// * turn-toward: walk toward the target and turn toward its bearing at the same time; within
//   `straight_radius_m` (1 m) stop turning and walk straight to it; once there, turn to the
//   wanted orientation (UT's goToTarget, utaustinvilla-walk.md 2.8);
// * holonomic: walk straight toward the target with the orientation unchanged; turn only to
//   reach a wanted final orientation (while walking: the walk is omnidirectional).
// A `face_point` (turn-toward agents circling the ball) overrides the heading: keep facing it.

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "agent/behavior/view.h"
#include "agent/walker.h"

namespace agent::behavior {

enum class MovementPolicy { kTurnToward = 0, kHolonomic };
std::string_view MovementPolicyName(MovementPolicy policy);
/// "turn-toward" or "holonomic"; anything else is a usage error naming what is accepted.
MovementPolicy MovementPolicyByName(std::string_view name);

struct MovementParams {
  double straight_radius_m = 1.0;  ///< turn-toward: no turning within this distance (DESIGN 5)
  double arrive_radius_m = 0.12;   ///< at the target: only the final orientation is corrected
  double slow_radius_m = 0.4;      ///< the walker slows down within this distance
  /// The heading error passed to the walker is clamped to this (the walker turns by half the
  /// error per step): turning at the fast sets' full turn while walking topples them.
  double max_heading_error_deg = 30.0;
};

struct MoveGoal {
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  ///< team frame
  std::optional<double> final_heading_rad;             ///< team frame
  std::optional<Eigen::Vector2d> face_point_m;         ///< keep facing this point (team frame)
  /// Full speed through the target (dribbling through the ball): no slowing down near it.
  bool through = false;
};

/// The walker command for `goal` from `self` under `policy`.
TargetCommand GoTo(const MovementParams& params, MovementPolicy policy, const Pose& self,
                   const MoveGoal& goal);

/// Bearing of a team-frame point from `self`, relative to its heading (deg, positive = left).
double BearingDeg(const Pose& self, const Eigen::Vector2d& point_m);

}  // namespace agent::behavior
