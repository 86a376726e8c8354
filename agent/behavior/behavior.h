#pragma once
// The soccer behaviour of one agent: each cycle, from a BehaviorView, what to do now.
// * BeforeKickOff and after goals: beam once to the formation's kick-off pose, then stand.
// * Roles (roles.h): the goalie (unum 1) blocks on the line from its goal to the ball; the player
//   closest to the ball dribbles it toward the opponent goal (dribble.h); the others go to their
//   supporter spots and face the ball. The opponents' kick-offs and restarts: keep clear of the
//   ball (the referee's clearing distance). Ball not seen for a while: turn to look for it.
// * Moving under the agent's policy (movement.h), stepping around nearby teammates, with the
//   agent's parameter-set switching (set_switching.h). Getting up is the walker's business.
// Pure logic: no world model, no walker; agent/soccer_agent.* wires those.

#include <optional>

#include "agent/behavior/dribble.h"
#include "agent/behavior/formation.h"
#include "agent/behavior/movement.h"
#include "agent/behavior/roles.h"
#include "agent/behavior/set_switching.h"
#include "agent/behavior/view.h"
#include "agent/percept.h"
#include "agent/walker.h"

namespace agent::behavior {

struct AvoidParams {
  double radius_m = 0.7;         ///< teammates nearer than this in the walking direction
  double cone_deg = 60.0;        ///< ... within this angle of it
  double sidestep_m = 0.6;       ///< the target is shifted this far sideways
  double max_age_s = 2.0;        ///< only fresh estimates count
};

struct BehaviorParams {
  FieldGeometry field;
  RoleParams roles;
  MovementParams movement;
  DribbleParams dribble;
  SwitchingParams switching;
  AvoidParams avoid;
  double ball_lost_s = 4.0;          ///< ball older than this: search for it
  double restart_clearance_m = 1.6;  ///< distance kept from the ball at the opponents' restarts
  double spot_face_ball_m = 0.5;     ///< supporters face the ball within this of their spot
  /// Localisation confidence below this: stand still (the head keeps scanning) until it is back
  /// above `relocalised_confidence`. Off (0) by default: stopping and restarting toppled the
  /// fast set more often than a poor pose estimate hurt.
  double lost_confidence = 0.0;
  double relocalised_confidence = 0.4;
};

struct BehaviorConfig {
  MovementPolicy policy = MovementPolicy::kTurnToward;
  SwitchingRule switching = SwitchingRule::kSingle;
  BehaviorParams params;
};

struct Decision {
  std::optional<Beam> beam;       ///< send this beam now
  bool stand = false;             ///< stand still (no walk)
  TargetCommand target;           ///< else walk to this (robot frame)
  SetRole set = SetRole::kWalk;   ///< the parameter set to use
  Role role = Role::kSupporter;
  std::optional<DribblePhase> dribble;  ///< when dribbling
  bool searching = false;         ///< ball lost: turning to find it
  bool relocalising = false;      ///< standing still until the own pose is known again
};

/// Whether the team on `side` takes the restart of `mode` (kick-off, kick-in, corner, goal kick,
/// free kick); nullopt for modes that are no restart.
std::optional<bool> OwnRestart(PlayMode mode, Side side);

/// Whether the own team kicks off next in a beam mode: before the first half the left team,
/// before the second the right (DESIGN 6.5), after a goal the team that conceded.
bool OurKickOffNext(const BehaviorView& view);

/// Shifts a walk target sideways around teammates that stand in the way.
Eigen::Vector2d AvoidTeammates(const AvoidParams& params, const BehaviorView& view,
                               const Eigen::Vector2d& target_m);

class Behavior {
 public:
  explicit Behavior(BehaviorConfig config);
  Decision Decide(const BehaviorView& view);
  const BehaviorConfig& config() const { return config_; }

 private:
  Decision Play(const BehaviorView& view);
  void Finish(const BehaviorView& view, Decision& decision, const MoveGoal& goal, bool avoid);

  BehaviorConfig config_;
  bool was_on_ball_ = false;
  DribblePhase dribble_ = DribblePhase::kApproach;
  int dodge_side_ = 0;  ///< DribbleTarget's dodge in force
  SetRole set_ = SetRole::kWalk;
  std::optional<PlayMode> beamed_in_;  ///< the beam mode a beam was sent in
  bool relocalising_ = false;
};

}  // namespace agent::behavior
