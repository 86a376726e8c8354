#pragma once
// SimSpark's say effector and hear perceptor as pure functions: message validation, the 50 m
// broadcast, the per-listener hear capacity and the direction to the speaker. Behaviour
// paraphrased from rcssserver3d 0.6.5 (R065 plugin/soccer/sayeffector/sayeffector.cpp,
// soccerruleaspect.cpp Broadcast, agentstate/agentstate.cpp AddMessage/GetMessage,
// hearperceptor/hearperceptor.cpp), as tabulated in simspark-2011.md 5.4 and section 8 item 36.
// Values copied into the project.
//
// Timing in SimSpark: a say is broadcast when the action is realised (start of cycle k); the
// listener's hear perceptor collects it when the percept is built (end of cycle k), so it is
// delivered in cycle k+1, stamped with the game time at that percept build.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "agent/percept.h"

namespace referee {

struct HearConfig {
  int max_message_chars = 20;  ///< longer messages are dropped (SayMsgSize)
  double range_m = 50.0;       ///< audio cut distance, torso to torso
  int capacity_max = 2;        ///< hear capacity ceiling, per listener and per kind (mate/opponent)
  int capacity_gain = 1;       ///< regained at every percept build
  int capacity_cost = 2;       ///< spent by each message heard
};

/// Why a say is rejected, or nullopt when it is accepted: 1 to max_message_chars printable ASCII
/// characters (0x21-0x7E) other than '(' and ')'. Spaces, parentheses and control characters
/// are rejected.
std::optional<std::string> SayProblem(const HearConfig& config, std::string_view message);

/// One listener's hear state between percept builds (SimSpark's AgentState hear fields).
struct HearState {
  int mate_capacity = 2;
  int opponent_capacity = 2;
  std::optional<std::string> self_message;
  std::optional<std::string> mate_message;
  double mate_direction_deg = 0.0;
  std::optional<std::string> opponent_message;
  double opponent_direction_deg = 0.0;
};

/// A listener's state at the start of a match: full capacity, no messages.
HearState InitialHearState(const HearConfig& config);

/// A robot as the broadcast sees it: team, unum and torso position in the field frame.
struct HearBody {
  agent::Side side = agent::Side::kLeft;
  int unum = 0;
  Eigen::Vector3d torso_position_m = Eigen::Vector3d::Zero();
};

/// Direction (deg) from listener to speaker in the listener team's global frame: the field frame
/// for the left team, the field frame turned by 180 deg (x and y negated) for the right team.
double HearDirectionDeg(agent::Side listener_side, const Eigen::Vector3d& listener_m,
                        const Eigen::Vector3d& speaker_m);

/// Broadcasts one accepted message: the speaker (same side and unum) gets a self copy; every
/// other robot within range_m gets it as a teammate or opponent message if its capacity of that
/// kind allows (first arrival wins). `states[i]` belongs to `robots[i]`. Messages that fail
/// SayProblem are ignored.
void Broadcast(const HearConfig& config, const HearBody& speaker, std::string_view message,
               const std::vector<HearBody>& robots, std::vector<HearState>& states);

/// The hear percept of one listener at a percept build: self, then teammate, then opponent
/// message, each stamped `game_time_s`. Regains capacity and empties the state's messages.
std::vector<agent::HeardMessage> CollectHeard(const HearConfig& config, HearState& state,
                                              double game_time_s);

}  // namespace referee
