#include "referee/rules_config.h"

#include <fmt/format.h>

#include "core/error.h"
#include "referee/field_model.h"

namespace referee {
namespace {

using C = RulesConfig;

constexpr core::Field<RulesConfig> kRulesFields[] = {
    {"name", &C::name, "", 0, 0, "label of the rule set"},
    {"field", &C::field, "", 0, 0, "field model: 2011 (21 x 14) or 2012 (30 x 20)"},
    {"half_time_s", &C::half_time_s, "s", 1, 3600, "length of one half"},
    {"single_half", &C::single_half, "", 0, 1, "GameOver after the first half"},
    {"goal_pause_s", &C::goal_pause_s, "s", 0, 60, "Goal mode length before the kick-off"},
    {"kick_in_pause_s", &C::kick_in_pause_s, "s", 0, 60,
     "kick-in, corner, goal kick: pause before opponents are cleared"},
    {"drop_ball_time_s", &C::drop_ball_time_s, "s", 0, 600,
     "untouched restart this long: drop ball (0 = never)"},
    {"automatic_kick_off", &C::automatic_kick_off, "", 0, 1,
     "kick off automatically after wait_before_kick_off_s of BeforeKickOff"},
    {"wait_before_kick_off_s", &C::wait_before_kick_off_s, "s", 0, 600,
     "BeforeKickOff length with automatic kick-off"},
    {"agent_radius_m", &C::agent_radius_m, "m", 0.1, 2, "beam torso height"},
    {"not_standing_height_m", &C::not_standing_height_m, "m", 0, 1,
     "torso below this: not standing"},
    {"ground_height_m", &C::ground_height_m, "m", 0, 1, "torso below this: on the ground"},
    {"fallen_y_margin_m", &C::fallen_y_margin_m, "m", 0, 10,
     "fallen counts only while |y| < W/2 + this"},
    {"standing_reset_s", &C::standing_reset_s, "s", 0, 60,
     "standing longer than this resets not-standing"},
    {"not_standing_max_s", &C::not_standing_max_s, "s", 0, 3600,
     "field player not standing longer: moved"},
    {"ground_max_s", &C::ground_max_s, "s", 0, 3600, "field player on the ground longer: moved"},
    {"goalie_not_standing_max_s", &C::goalie_not_standing_max_s, "s", 0, 3600,
     "goalie (unum 1) not standing longer: moved"},
    {"goalie_ground_max_s", &C::goalie_ground_max_s, "s", 0, 3600,
     "goalie (unum 1) on the ground longer: moved"},
    {"min_opp_distance_m", &C::min_opp_distance_m, "m", 0, 20,
     "crowding applies when the opponents' closest player is nearer the ball (0 = off)"},
    {"min_2pl_distance_m", &C::min_2pl_distance_m, "m", 0, 20,
     "our 2nd closest must be farther from the ball"},
    {"min_3pl_distance_m", &C::min_3pl_distance_m, "m", 0, 20,
     "our 3rd closest must be farther from the ball"},
    {"max_players_in_own_area", &C::max_players_in_own_area, "", 0, 11,
     "more players inside the own penalty area: one is moved"},
    {"max_touch_group_size", &C::max_touch_group_size, "", 1, 22,
     "joining a touching group larger than this: moved"},
    {"touch_group_rule", &C::touch_group_rule, "", 0, 1,
     "touch-group rule with the June 2011 fix (false = 0.6.5 tag: never fires)"},
    {"referee_moves_in_play_on_only", &C::referee_moves_in_play_on_only, "", 0, 1,
     "2011: offenders are moved in PlayOn only; false: in every mode but BeforeKickOff"},
    {"reposition_x_step_m", &C::reposition_x_step_m, "m", 0, 5,
     "offender x = -+step * (7 - unum)"},
    {"reposition_y_margin_m", &C::reposition_y_margin_m, "m", 0, 10,
     "offender y = +-(W/2 + margin)"},
    {"reposition_z_m", &C::reposition_z_m, "m", 0, 5, "offender torso height"},
    {"corner_kick_at_midpoint", &C::corner_kick_at_midpoint, "", 0, 1,
     "2012 corner position y = +-((W + goal width)/4 - r)"},
};

}  // namespace

RulesConfig Rules2011() { return RulesConfig{}; }

RulesConfig Rules2012() {
  RulesConfig c;
  c.name = "2012";
  c.field = "2012";
  c.wait_before_kick_off_s = 30.0;         // R066 naosoccersim.rb WaitBeforeKickOff
  c.referee_moves_in_play_on_only = false; // 0.6.6 acts whenever the game is running
  c.corner_kick_at_midpoint = true;        // R066 soccerruleaspect.cpp CheckBallLeftField
  return c;
}

RulesConfig RulesByName(const std::string& name) {
  if (name == "2011") return Rules2011();
  if (name == "2012") return Rules2012();
  throw core::UsageError("unknown rule set `{}`; accepted: 2011 (rcssserver3d 0.6.5 with the "
                         "2011 trunk fixes), 2012 (0.6.6 field and referee timing)",
                         name);
}

std::span<const core::Field<RulesConfig>> RulesConfigFields() { return kRulesFields; }

std::vector<std::string> ValidateRules(const RulesConfig& config) {
  std::vector<std::string> problems = core::Validate<RulesConfig>(config, kRulesFields);
  if (config.field != "2011" && config.field != "2012")
    problems.push_back(fmt::format("`field` = \"{}\" is not a field model; accepted: 2011, 2012",
                                   config.field));
  if (config.ground_height_m > config.not_standing_height_m)
    problems.push_back(fmt::format(
        "`ground_height_m` = {} exceeds `not_standing_height_m` = {}; on the ground must be "
        "lower than not standing",
        config.ground_height_m, config.not_standing_height_m));
  return problems;
}

RulesConfig LoadRulesConfig(const core::Document& doc, std::string_view section) {
  RulesConfig config = core::LoadStruct<RulesConfig>(doc, kRulesFields, section);
  const auto problems = ValidateRules(config);
  if (!problems.empty()) core::detail::ThrowProblems(doc.source(), problems);
  return config;
}

}  // namespace referee
