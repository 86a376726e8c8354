#include "agent/behavior/set_switching.h"

#include <cmath>

#include "core/error.h"

namespace agent::behavior {

std::string_view SwitchingRuleName(SwitchingRule rule) {
  switch (rule) {
    case SwitchingRule::kSingle: return "single";
    case SwitchingRule::kSprint: return "sprint";
    case SwitchingRule::kFinal: return "final";
  }
  return "?";
}

SwitchingRule SwitchingRuleByName(std::string_view name) {
  if (name == "single") return SwitchingRule::kSingle;
  if (name == "sprint") return SwitchingRule::kSprint;
  if (name == "final") return SwitchingRule::kFinal;
  throw core::UsageError("switching rule `{}` is unknown; accepted: single (one set), sprint "
                         "(goToTarget + sprint), final (goToTarget + sprint + positioning)",
                         name);
}

std::string_view SetRoleName(SetRole role) {
  switch (role) {
    case SetRole::kWalk: return "walk";
    case SetRole::kGoToTarget: return "goToTarget";
    case SetRole::kSprint: return "sprint";
    case SetRole::kPositioning: return "positioning";
  }
  return "?";
}

SetRole ChooseSet(const SwitchingParams& params, SwitchingRule rule, SetRole current,
                  double ball_distance_m, double target_bearing_deg) {
  if (rule == SwitchingRule::kSingle) return SetRole::kWalk;
  if (rule == SwitchingRule::kFinal) {
    const double limit = current == SetRole::kPositioning ? params.positioning_exit_m
                                                          : params.positioning_enter_m;
    if (ball_distance_m <= limit) return SetRole::kPositioning;
  }
  const double limit =
      current == SetRole::kSprint ? params.sprint_exit_deg : params.sprint_enter_deg;
  return std::abs(target_bearing_deg) <= limit ? SetRole::kSprint : SetRole::kGoToTarget;
}

}  // namespace agent::behavior
