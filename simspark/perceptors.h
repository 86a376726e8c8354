#pragma once
// SimSpark's perceptor messages (server -> agent) to and from holowalk's agent::Percept
// (simspark-2011.md 5.2-5.4, checked against rcssserver3d 0.7.0's perceptors). Units and frames
// are SimSpark's on both sides, so the conversion is a reading, not a transformation:
//   (time (now T))                          -> time_s
//   (GS (unum N) (team left|right) (sl N) (sr N) (t T) (pm MODE))
//                                           -> game_time_s, play_mode; side and unum (sent once,
//                                              after init: PerceptTracker keeps them); score
//   (GYR (n torso) (rt x y z))              -> gyro_deg_s (deg/s, torso frame)
//   (ACC (n torso) (a x y z))               -> accel_m_s2 (m/s^2, torso frame, includes -g)
//   (HJ (n hj1) (ax A))                     -> joint_deg (deg), 22 names of agent/joints.h
//   (FRP (n lf|rf) (c x y z) (f x y z))     -> left_foot / right_foot (m, N; foot frame)
//   (See (F1L (pol d t p)) ... (B (pol ..)) (P (team T) (id N) (head (pol ..)) ...)
//        (L (pol ..) (pol ..)))             -> vision (landmarks, ball, players' parts, lines)
//   (hear T self|DIR MSG)  (2011)  or  (hear TEAM T self|DIR MSG)  (0.6.7 on)
//                                           -> heard
// Perceptors and vision items holowalk has no place for (a toe's joint and FRP, mypos, an
// unknown name) are skipped and listed in PerceptorMessage::skipped. A vision item the server
// sends as (pol nan nan nan), which rcssserver3d does for what it cannot place (a line's
// degenerate end, several times a minute in a 9 vs 9 game), is not seen this cycle and listed
// there too ("See L (pol nan)"). A known perceptor with a wrong shape or a bad value (any other
// number that is not finite) is a simspark::MessageError naming the byte offset and an excerpt.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/percept.h"

namespace simspark {

/// One perceptor message, read.
struct PerceptorMessage {
  agent::Percept percept;  ///< what the message carried; side and unum only if GS had them
  bool has_time = false;
  bool has_game_state = false;
  std::optional<agent::Side> side;  ///< (GS (team ...)), sent once after init
  std::optional<int> unum;          ///< (GS (unum ...))
  std::optional<int> score_left;    ///< (GS (sl ...)), servers from 2014
  std::optional<int> score_right;
  std::string play_mode_name;       ///< as sent (direct_free_kick_* map to free kicks)
  int joints = 0;                   ///< HJ entries with one of the 22 names
  std::vector<std::string> hear_teams;  ///< team label of each heard message ("" if none)
  std::vector<std::string> skipped;     ///< names of perceptors / vision items not used
};

/// Reads a perceptor message. Throws simspark::MessageError on malformed input.
PerceptorMessage ReadPerceptors(std::string_view message);

/// The play mode of a GS (pm NAME) name; nullopt for a name SimSpark does not send.
std::optional<agent::PlayMode> PlayModeFromName(std::string_view name);

/// What the server says once and the agent must remember: side and unum (from the first GS
/// after init), and the latest score.
class PerceptTracker {
 public:
  /// The message's percept with side and unum as last announced.
  agent::Percept Complete(const PerceptorMessage& message);
  std::optional<agent::Side> side() const { return side_; }
  std::optional<int> unum() const { return unum_; }
  int score_left() const { return score_left_; }
  int score_right() const { return score_right_; }

 private:
  std::optional<agent::Side> side_;
  std::optional<int> unum_;
  int score_left_ = 0;
  int score_right_ = 0;
};

/// How a server writes perceptors.
struct PerceptorStyle {
  /// (hear TEAM T ...) as servers since 0.6.7 (true), or 2011's (hear T ...) (false).
  bool label_hear = false;
  /// (sl N) (sr N) in GS, as servers since 2014.
  bool score = false;
};

/// What a server's perceptor message carries beyond the agent::Percept.
struct PerceptorExtras {
  bool announce_side_unum = false;  ///< the first GS after init: (unum N) (team left|right)
  int score_left = 0;
  int score_right = 0;
  /// Team label per heard message (PerceptorStyle::label_hear); missing entries write "unknown".
  std::vector<std::string> hear_teams;
  /// Ground truth in vision messages, as rcssserver3d writes it with setSenseMyPos,
  /// setSenseMyOrien and setSenseBallPos on (UT Austin Villa's optimisation set-up): appended to
  /// See as (mypos x y z) (myorien DEG) (ballpos x y z), in the agent's team frame (the right
  /// team's mirrored), mypos the head centre, myorien the head's facing (0 = +x).
  struct SeeTruth {
    Eigen::Vector3d my_pos_m = Eigen::Vector3d::Zero();
    double my_orien_deg = 0.0;
    Eigen::Vector3d ball_pos_m = Eigen::Vector3d::Zero();
  };
  std::optional<SeeTruth> see_truth;
};

/// A perceptor message as SimSpark writes it: numbers fixed-point with 2 decimals through float,
/// predicates in the order time, GS, GYR, ACC, HJ (agent/joints.h order), FRP, See, hear.
std::string WritePerceptors(const agent::Percept& percept, const PerceptorStyle& style,
                            const PerceptorExtras& extras);

}  // namespace simspark
