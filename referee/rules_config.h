#pragma once
// The soccer rules' parameters: what the 2011 server read from naosoccersim.rb (RuleHalfTime,
// RuleGoalPauseTime, ... the automatic referee's limits), plus the few thresholds its code had
// as literals. Field dimensions and the field's rule distances (free-kick distance 1.3, move
// distance 1.5, goal-kick distance 1.0, penalty area) are not repeated here: they live in
// referee::FieldModel, chosen by `field` (referee/field_model.h).
//
// Values copied from rcssserver3d 0.6.5 (R065 rcssserver3d/naosoccersim.rb and
// plugin/soccer/soccerruleaspect/soccerruleaspect.cpp) and 0.6.6 for the 2012 configuration,
// as tabulated in simspark-2011.md sections 3.2, 4.1-4.11 and 8 (items 27-35). Automatic
// kick-off is on by DESIGN 6.5 (the 2011 server left the kick-off to a human referee).

#include <span>
#include <string>
#include <vector>

#include "core/fields.h"

namespace referee {

struct RulesConfig {
  std::string name = "2011";
  std::string field = "2011";        ///< referee::FieldByName: "2011" (21 x 14) or "2012"

  // Clock and halves (R065 RuleHalfTime, SingleHalfTime, gamestateaspect.cpp).
  double half_time_s = 300.0;        ///< length of one half; the game ends at 2 x this
  bool single_half = false;          ///< true: GameOver after the first half

  // Pauses and restarts.
  double goal_pause_s = 3.0;         ///< Goal_Left/Right lasts this long, then kick-off
  double kick_in_pause_s = 1.0;      ///< kick-in, corner and goal kick: nothing happens at first
  double drop_ball_time_s = 15.0;    ///< untouched kick-off/kick-in/... this long: drop ball
  bool automatic_kick_off = true;    ///< DESIGN 6.5; the 2011 server had false (human referee)
  double wait_before_kick_off_s = 2.0;  ///< BeforeKickOff lasts this long with automatic kick-off
  double agent_radius_m = 0.4;       ///< beam torso height (AgentRadius)

  // Automatic referee: fallen players (R065 ProcessAgentState, AnalyseFaults).
  double not_standing_height_m = 0.25;  ///< torso centre below this: not standing
  double ground_height_m = 0.15;        ///< torso centre below this: on the ground
  double fallen_y_margin_m = 0.1;       ///< counted only while |y| < W/2 + this
  double standing_reset_s = 0.5;        ///< standing longer than this resets not-standing
  double not_standing_max_s = 30.0;     ///< field player: not standing longer -> moved
  double ground_max_s = 15.0;           ///< field player: on the ground longer -> moved
  double goalie_not_standing_max_s = 60.0;  ///< goalie (unum 1)
  double goalie_ground_max_s = 30.0;        ///< goalie (unum 1)

  // Automatic referee: crowding and illegal defence.
  double min_opp_distance_m = 0.8;   ///< crowding applies when the opponents' closest is nearer
  double min_2pl_distance_m = 0.4;   ///< our 2nd closest must be farther than this from the ball
  double min_3pl_distance_m = 1.0;   ///< our 3rd closest must be farther than this
  int max_players_in_own_area = 3;   ///< more inside the own penalty area: one is moved

  // Automatic referee: touch groups (new in 0.6.5, with the June 2011 trunk fix).
  int max_touch_group_size = 2;      ///< joining a touching group larger than this -> moved
  bool touch_group_rule = true;      ///< false: the 0.6.5 tag, whose check never fires

  // Automatic referee: where offenders go and when.
  bool referee_moves_in_play_on_only = true;  ///< 2011: moves in PlayOn only; 2012: any mode
  double reposition_x_step_m = 0.6;  ///< x = -+step * (7 - unum) (RepositionOutsidePos)
  double reposition_y_margin_m = 0.5;  ///< y = +-(W/2 + margin), opposite the ball's side
  double reposition_z_m = 1.0;       ///< torso height of the reposition (the robot drops)

  // Restart positions that changed between versions.
  bool corner_kick_at_midpoint = false;  ///< 2012: y = +-((W + goal width)/4 - r)

  friend bool operator==(const RulesConfig&, const RulesConfig&) = default;
};

/// The 2011 competition rules (rcssserver3d 0.6.5 plus the trunk fixes of May/June 2011:
/// goal counting and touch groups), with automatic kick-off (DESIGN 6.5).
RulesConfig Rules2011();
/// The 2012 rules as far as this project models them: 30 x 20 field, WaitBeforeKickOff 30,
/// the referee moves offenders in every running mode, corner kick at the midpoint. Not modelled:
/// side swap at half time, no direct goal from kick-off, kicker double touch.
RulesConfig Rules2012();
/// "2011" or "2012"; any other name is a usage error naming what is accepted.
RulesConfig RulesByName(const std::string& name);

/// The field list of RulesConfig (load, save, validate).
std::span<const core::Field<RulesConfig>> RulesConfigFields();

/// Every problem with a configuration (ranges, an unknown field name, inconsistent limits).
std::vector<std::string> ValidateRules(const RulesConfig& config);

/// Loads a RulesConfig from `doc` under `section` (every key stated) and validates it; errors
/// are usage errors naming the key, the value and the file.
RulesConfig LoadRulesConfig(const core::Document& doc, std::string_view section = "rules");

}  // namespace referee
