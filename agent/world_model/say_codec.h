#pragma once
// Teammate messages for SimSpark's say/hear (simspark-2011.md 5.4): at most 20 characters of
// printable ASCII without space, "(" and ")"; a listener hears one teammate message per two
// cycles (the first to arrive wins), and the hear percept does not say who spoke.
//
// A message is 18 characters of a 64-letter alphabet (A-Z a-z 0-9 - _), 6 bits each (108
// bits): a 3-bit format tag, the sender's unum, its pose and localisation confidence, whether
// it has fallen, and its ball estimate (position, velocity, age), then a 16-bit check over the
// payload and the team's key. The key (a hash of the team name) makes the other team's
// messages, and anything garbled, fail the check (1 in 65536 slips through).
//
// Layout (bits, most significant first): tag 3 | unum 4 | x 12 | y 12 (1 cm, -20.48..20.47 m)
// | heading 7 (2.8125 deg) | confidence 3 | fallen 1 | ball age 8 (0.1 s; 255 = no ball)
// | ball x 12 | ball y 12 | ball vx 7 | ball vy 7 (0.1 m/s, -6.4..6.3) | check 16 | pad 4 (0).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "agent/percept.h"

namespace agent::world_model {

inline constexpr int kSayMaxChars = 20;      ///< SimSpark's limit
inline constexpr int kSayMessageChars = 18;  ///< this codec's length
inline constexpr int kMaxUnum = 11;          ///< SimSpark allows 11 uniform numbers a team

/// What a teammate says (team frame; the receiver's team frame is the same).
struct SayMessage {
  int unum = 1;  ///< 1..11
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double heading_rad = 0;
  double confidence = 0;  ///< localisation confidence [0, 1], 3 bits
  bool fallen = false;
  bool has_ball = false;  ///< false: the ball fields are not sent
  Eigen::Vector2d ball_position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d ball_velocity_m_s = Eigen::Vector2d::Zero();
  double ball_age_s = 0;  ///< time since the sender last saw the ball (<= 25.4 s)
};

/// The team key for a team name (both ends must use the same name).
uint16_t SayTeamKey(std::string_view team_name);

/// Whether a character may appear in a say message (printable ASCII but space and parentheses).
bool IsSayCharacter(char c);

/// Encodes a message (values are clamped to the ranges above).
std::string EncodeSay(const SayMessage& message, uint16_t team_key);

/// Decodes a message; nullopt for anything that is not a well-formed message of this team.
std::optional<SayMessage> DecodeSay(std::string_view text, uint16_t team_key);

/// Whether the agent `unum` speaks in the cycle at `time_s`: the team takes turns, one speaker
/// every second cycle (the hear capacity), in unum order.
bool IsSayTurn(double time_s, int unum, int team_size);

}  // namespace agent::world_model
