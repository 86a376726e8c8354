#pragma once
// Formation: where each uniform number beams before a kick-off and the supporter spots relative
// to the ball, for the 2011 field (21 x 14 m). The roles and their spots follow the released UT
// simple-soccer behaviour (utaustinvilla-walk.md 5: SUPPORTER (-2, 0), BACK (-10, +-3), MID
// (-1, +-2), WING (0, +-7), FORWARD (5, +-3) relative to the ball on the 30 x 20 field, GOALIE
// fixed near the goal), scaled to the 21 x 14 field and kept outside the own penalty area so that
// the illegal-defence rule (more than 3 in the own area, simspark-2011.md 4.10) stays quiet.

#include <string_view>

#include <Eigen/Core>

#include "agent/behavior/view.h"

namespace agent::behavior {

/// The field as the behaviour needs it (team frame). Defaults: the 2011 field
/// (simspark-2011.md 3.1, 4.1).
struct FieldGeometry {
  double half_length_m = 10.5;
  double half_width_m = 7.0;
  double goal_half_width_m = 1.05;
  double penalty_depth_m = 1.8;       ///< rule area depth from the goal line
  double penalty_half_width_m = 3.0;  ///< rule area half width
  double free_kick_distance_m = 1.3;  ///< opponents are cleared from this radius
  double spot_margin_m = 0.5;         ///< spots stay this far inside the touch and goal lines

  Eigen::Vector2d OpponentGoal() const { return {half_length_m, 0.0}; }
  Eigen::Vector2d OwnGoal() const { return {-half_length_m, 0.0}; }
  /// Whether a team-frame point lies in the own penalty area (with `margin_m` added around it).
  bool InOwnPenaltyArea(const Eigen::Vector2d& p, double margin_m = 0.0) const {
    return p.x() < -half_length_m + penalty_depth_m + margin_m &&
           std::abs(p.y()) < penalty_half_width_m + margin_m;
  }
};

enum class Role {
  kGoalie = 0,
  kOnBall,
  kSupporter,
  kMidLeft,
  kMidRight,
  kBackLeft,
  kBackRight,
  kForwardLeft,
  kForwardRight,
  kWingLeft,
  kWingRight,
};
inline constexpr int kNumRoles = 11;
std::string_view RoleName(Role role);

/// Supporter roles in the order they are filled when a team has fewer players than roles.
inline constexpr Role kSupportPriority[] = {
    Role::kSupporter,   Role::kMidLeft,      Role::kMidRight, Role::kBackLeft, Role::kBackRight,
    Role::kForwardLeft, Role::kForwardRight, Role::kWingLeft, Role::kWingRight};

/// The beam pose of `unum` before a kick-off (team frame, inside the own half): the kicker
/// (unum 2) beside the ball for the own kick-off, outside the centre circle otherwise.
Pose KickOffPose(const FieldGeometry& field, int unum, bool our_kick_off);

/// The spot of a supporter role for a ball position (team frame), clipped to the field, out of
/// the own penalty area (field players), and to the own half when `own_half_only`.
Eigen::Vector2d RoleSpot(const FieldGeometry& field, Role role, const Eigen::Vector2d& ball_m,
                         bool own_half_only);

/// The goalie's spot: on the line from the goal centre to the ball, `depth_m` in front of the goal
/// line, within the posts.
Eigen::Vector2d GoalieSpot(const FieldGeometry& field, const Eigen::Vector2d& ball_m,
                           double depth_m = 0.6);

}  // namespace agent::behavior
