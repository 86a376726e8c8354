#pragma once
// Which walk parameter set an agent uses now (DESIGN 5, paper 5.2-5.3):
// * single: its one set;
// * sprint (the Sprint agent): sprint when the bearing to the target is within 15 deg of the
//   heading, else goToTarget;
// * final (the Final agent): positioning within 0.8 m of the ball; else as sprint.
// Each threshold has a small hysteresis: the set in use keeps until its exit threshold.

#include <string_view>

namespace agent::behavior {

enum class SwitchingRule { kSingle = 0, kSprint, kFinal };
std::string_view SwitchingRuleName(SwitchingRule rule);
/// "single", "sprint" or "final"; anything else is a usage error.
SwitchingRule SwitchingRuleByName(std::string_view name);

/// The roles a parameter set plays in an agent.
enum class SetRole { kWalk = 0, kGoToTarget, kSprint, kPositioning };
inline constexpr int kNumSetRoles = 4;
/// The key of the role in agent files: walk, goToTarget, sprint, positioning.
std::string_view SetRoleName(SetRole role);

struct SwitchingParams {
  double positioning_enter_m = 0.8;   ///< DESIGN 5
  double positioning_exit_m = 0.95;
  double sprint_enter_deg = 15.0;     ///< DESIGN 5
  double sprint_exit_deg = 20.0;
};

/// The set to use given the one in use, the distance to the ball (m; infinity when unknown) and
/// the bearing of the walk target relative to the heading (deg).
SetRole ChooseSet(const SwitchingParams& params, SwitchingRule rule, SetRole current,
                  double ball_distance_m, double target_bearing_deg);

}  // namespace agent::behavior
