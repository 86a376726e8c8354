#pragma once
// Role assignment from one agent's own estimates (teammates' positions as it believes them):
// unum 1 is the goalie; the player closest to the ball goes to it (the goalie only when the ball
// is in or near its penalty area); the others take supporter spots relative to the ball, filled
// in kSupportPriority order and assigned greedily by distance, as UT's simple-soccer does
// (utaustinvilla-walk.md 5). Every agent runs this itself; estimates differ, so two agents may
// briefly both go to the ball.

#include <array>

#include "agent/behavior/formation.h"
#include "agent/behavior/view.h"

namespace agent::behavior {

struct RoleParams {
  int team_size = 9;
  double teammate_max_age_s = 4.0;   ///< older estimates fall back to the kick-off spot
  double on_ball_hysteresis_m = 0.4; ///< the current on-ball player counts this much closer
  double fallen_penalty_m = 3.0;     ///< a teammate heard fallen counts this much farther
  double goalie_ball_margin_m = 0.5; ///< the goalie goes to a ball this close to its area
};

struct RoleAssignment {
  int on_ball_unum = 0;  ///< 0: nobody (ball unknown)
  std::array<Role, kMaxTeamSize> roles{};  ///< index unum - 1, for unums 1..team_size
  Role Of(int unum) const { return roles[static_cast<size_t>(unum - 1)]; }
};

/// Where this agent believes teammate `unum` is (itself: its own pose; unknown or stale: its
/// kick-off spot).
Eigen::Vector2d TeammatePosition(const FieldGeometry& field, const RoleParams& params,
                                 const BehaviorView& view, int unum);

/// The roles of the whole team as this agent sees it. `was_on_ball`: this agent had the on-ball
/// role last cycle (hysteresis).
RoleAssignment AssignRoles(const FieldGeometry& field, const RoleParams& params,
                           const BehaviorView& view, bool was_on_ball, bool own_half_only);

}  // namespace agent::behavior
