#include "agent/percept.h"

namespace agent {

std::string_view PlayModeName(PlayMode mode) {
  static constexpr std::array<std::string_view, 17> kNames = {
      "BeforeKickOff",    "KickOff_Left",      "KickOff_Right",   "PlayOn",
      "KickIn_Left",      "KickIn_Right",      "corner_kick_left", "corner_kick_right",
      "goal_kick_left",   "goal_kick_right",   "offside_left",    "offside_right",
      "GameOver",         "Goal_Left",         "Goal_Right",      "free_kick_left",
      "free_kick_right"};
  return kNames[static_cast<size_t>(mode)];
}

}  // namespace agent
