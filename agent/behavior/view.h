#pragma once
// What the soccer behaviour reads each cycle: the agent's own estimates in its team frame (own
// goal at -x, opponent goal at +x, y to the left when facing the opponent goal), as a small
// value that a world model fills (agent/soccer_agent.cpp converts world_model::WorldState) and
// tests build by hand. Nothing here is ground truth (DESIGN 3).

#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "agent/percept.h"

namespace agent::behavior {

/// Uniform numbers a team may use (SimSpark: 1..11); games field 9.
inline constexpr int kMaxTeamSize = 11;

/// A pose on the ground in the team frame: position and heading (rad, 0 faces the opponent goal,
/// counter-clockwise positive).
struct Pose {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
};

/// Another player as this agent believes it to be.
struct PlayerView {
  bool known = false;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double age_s = 1e9;    ///< time since the estimate was last refreshed
  bool fallen = false;   ///< as last heard (teammates only)
};

struct BallView {
  bool known = false;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_m_s = Eigen::Vector2d::Zero();
  double age_s = 1e9;  ///< time since the last sighting (own or heard)
};

struct BehaviorView {
  double time_s = 0.0;       ///< server time
  double game_time_s = 0.0;  ///< game clock
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  Side side = Side::kLeft;
  int unum = 0;
  bool fallen = false;       ///< lying or getting up: no behaviour beyond the get-up
  Pose self;
  double self_confidence = 1.0;  ///< localisation confidence [0, 1]
  BallView ball;
  std::array<PlayerView, kMaxTeamSize> teammates{};  ///< index unum - 1; own entry unused
  std::array<PlayerView, kMaxTeamSize> opponents{};  ///< index unum - 1
};

/// Angle wrapped to [-pi, pi].
inline double Wrap(double rad) { return std::remainder(rad, 2.0 * std::numbers::pi); }
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// A team-frame point in the robot frame of `pose` (x forward, y left).
inline Eigen::Vector2d ToRobot(const Pose& pose, const Eigen::Vector2d& team_m) {
  const Eigen::Vector2d d = team_m - pose.position_m;
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

/// The team-frame direction (rad) from `from` to `to`.
inline double Direction(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

}  // namespace agent::behavior
