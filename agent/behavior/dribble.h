#pragma once
// Dribbling (paper Section 5): align behind the ball without first running into it, then walk
// straight through the ball toward the dribble target (the opponent goal).
// * The approach point lies `behind_m` behind the ball on the line from the target through the
//   ball.
// * From the wrong side (more than `circle_enter_deg` off that line, near the ball) the agent
//   circles the ball at `circle_radius_m`, stepping `circle_step_deg` around it the shorter way
//   each cycle; from far away on the wrong side it heads for the circle's side point, so the
//   path never crosses the ball. Turn-toward agents face the ball while circling (the paper:
//   "it always turns to face the ball"); holonomic agents turn toward the dribble direction.
// * Aligned (within `push_enter_deg` of the line, near the approach point, facing the target
//   within `push_heading_deg`): walk through the ball, `push_through_m` past it, at full speed,
//   until it drifts off (the exit thresholds).

#include <string_view>

#include <Eigen/Core>

#include "agent/behavior/movement.h"
#include "agent/behavior/view.h"

namespace agent::behavior {

struct DribbleParams {
  double behind_m = 0.22;          ///< approach point behind the ball (UT drib_target 0.18)
  double circle_radius_m = 0.45;   ///< circling radius around the ball
  double circle_enter_deg = 60.0;  ///< farther off the line than this: circle
  double circle_step_deg = 50.0;   ///< angle advanced around the ball per waypoint
  double near_ball_m = 1.2;        ///< circling applies within this distance (+ radius)
  double push_enter_deg = 25.0;    ///< off-line angle to start walking through the ball
  double push_exit_deg = 50.0;
  double push_heading_deg = 25.0;  ///< heading error to the dribble direction to start
  double push_heading_exit_deg = 45.0;
  double push_distance_m = 0.45;   ///< start pushing within this distance of the ball
  double push_exit_distance_m = 0.8;
  double push_through_m = 0.6;     ///< the walk target lies this far beyond the ball
  double face_ball_within_m = 1.0; ///< turn-toward agents face the ball this near it
  // Dodging a blocker (DribbleTarget): an opponent this near the ball, within this angle of the
  // dribble line beyond the ball, turns the dribble line by `dodge_deg` away from it; the dodge
  // holds while the opponent stays within `dodge_exit_radius_m`.
  double block_radius_m = 0.6;
  double block_cone_deg = 50.0;
  double dodge_deg = 35.0;  ///< inside the push exit thresholds: the push steers round
  double dodge_exit_radius_m = 0.9;
  double opponent_max_age_s = 1.0;  ///< only fresh opponent estimates count
};

enum class DribblePhase { kApproach = 0, kCircle, kPush };
std::string_view DribblePhaseName(DribblePhase phase);

/// The point `behind_m` behind the ball on the line from `target_m` through the ball.
Eigen::Vector2d DribbleApproachPoint(const Eigen::Vector2d& ball_m, const Eigen::Vector2d& target_m,
                                     double behind_m);

/// The angle (deg, 0..180) between the robot's position seen from the ball and the line behind
/// the ball (0 = straight behind it, 180 = between the ball and the target).
double OffLineAngleDeg(const Eigen::Vector2d& self_m, const Eigen::Vector2d& ball_m,
                       const Eigen::Vector2d& target_m);

/// Where to dribble: `goal_m`, or past a blocking opponent. Two robots pushing the ball from
/// opposite sides stall it (the Initial vs Initial traces: the ball stuck between two pushers
/// for the rest of the half), so with an opponent close beyond the ball the line to `goal_m` is
/// turned by `dodge_deg` toward the side of the ball away from it. `dodge_side` is the dodge in
/// force (+1 left, -1 right, 0 none), kept as hysteresis; it is updated.
Eigen::Vector2d DribbleTarget(const DribbleParams& params, const BehaviorView& view,
                              const Eigen::Vector2d& ball_m, const Eigen::Vector2d& goal_m,
                              int& dodge_side);

struct DribblePlan {
  DribblePhase phase = DribblePhase::kApproach;
  MoveGoal goal;
};

/// The next waypoint of a dribble toward `target_m`. `previous` is the last cycle's phase
/// (hysteresis of the push).
DribblePlan PlanDribble(const DribbleParams& params, MovementPolicy policy, const Pose& self,
                        const Eigen::Vector2d& ball_m, const Eigen::Vector2d& target_m,
                        DribblePhase previous);

}  // namespace agent::behavior
