#pragma once
// Replays: what it takes to draw a game, a speed trial or a course run again, in the compact file
// format holowalk-replay version 1 (docs/replay-format.md). Per robot and frame the torso pose and
// the 22 joint angles, quantised; the 23 bodies follow by forward kinematics (agent/body_pose.h)
// in either physics profile. Per frame also the ball, the score, the clocks and the play mode;
// per run a list of events (goals, play-mode changes, falls and get-ups, referee actions) and a
// JSON object of provenance (seed, profile, build, agents and set hashes, result).
//
//   referee::Replay r = ...;                       // or referee::ReplayRecorder (replay_recorder.h)
//   referee::WriteReplayFile("game.hwr", r);
//   referee::Replay back = referee::ReadReplayFile("game.hwr");  // throws core::Error (usage)
//
// File layout (little-endian): "HWREPLAY", u32 version, u32 header length, the header (UTF-8
// JSON: everything but the frames), u32 raw and u32 deflated length of the frame payload, the
// payload (zlib), u32 CRC-32 of every byte before it. The payload holds one int32 column per
// quantity (frame-major inside a column: all frames of column 0, then column 1, ...), each value
// the zigzag-varint of its difference from the previous frame's. The header lists the columns.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "agent/field_geometry.h"
#include "agent/joints.h"
#include "agent/percept.h"

namespace referee {

inline constexpr std::string_view kReplayMagic = "HWREPLAY";
inline constexpr uint32_t kReplayVersion = 1;
/// Quantisation steps (stored in every header as well).
inline constexpr double kReplayPositionStepM = 0.001;
inline constexpr double kReplayQuaternionStep = 1e-4;
inline constexpr double kReplayJointStepDeg = 0.01;
inline constexpr double kReplayTimeStepS = 0.02;      ///< one cycle
inline constexpr double kReplayGameTimeStepS = 0.001;
/// Recording rates accepted by --replay-hz: 1..50 Hz (50 = every cycle).
inline constexpr double kReplayMinHz = 1.0;
inline constexpr double kReplayMaxHz = 50.0;

/// A robot of the run, in frame order.
struct ReplayRobot {
  agent::Side side = agent::Side::kLeft;
  int unum = 1;
  std::string team;   ///< the team name vision reports
  std::string agent;  ///< agent definition name (params/agents), or the walk set of a trial
  bool operator==(const ReplayRobot&) const = default;
};

struct ReplayRobotSample {
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();  ///< torso centre, field frame
  /// Torso orientation: construction frame to field frame (RobotReadings::torso_pose.linear()).
  Eigen::Quaterniond torso_rotation = Eigen::Quaterniond::Identity();
  agent::JointArray<double> joint_rad{};
  bool fallen = false;  ///< as the world decides it (referee::IsFallen)
  int set_role = -1;    ///< agent::behavior::SetRole of the walk set in use, -1 unknown

  /// The torso pose as an isometry.
  Eigen::Isometry3d TorsoPose() const;
};

struct ReplayFrame {
  double time_s = 0.0;       ///< simulated time
  double game_time_s = 0.0;  ///< the game clock (equal to time_s outside games)
  agent::PlayMode play_mode = agent::PlayMode::kBeforeKickOff;
  int score_left = 0;
  int score_right = 0;
  Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  std::vector<ReplayRobotSample> robots;  ///< Replay::robots order
};

/// Something that happened, at the end of the cycle of simulated time `time_s`.
struct ReplayEvent {
  double time_s = 0.0;
  double game_time_s = 0.0;
  /// goal, play_mode, ball_out, drop_ball, offence, half_time, game_over, fall, get_up,
  /// segment (course runs), trial (speed runs).
  std::string kind;
  std::optional<agent::Side> side;
  int unum = 0;        ///< the player, 0 when none
  std::string detail;  ///< e.g. the new play mode, the offence, the restart
  bool operator==(const ReplayEvent&) const = default;
};

struct Replay {
  std::string kind = "game";  ///< game, speed or course
  double hz = 10.0;           ///< frames per simulated second
  std::string title;
  agent::FieldGeometry field;
  double ball_radius_m = 0.042;
  /// Provenance and result (documented keys: seed, profile, build, teams, result, ...).
  nlohmann::ordered_json info = nlohmann::ordered_json::object();
  std::vector<ReplayRobot> robots;
  std::vector<ReplayFrame> frames;
  std::vector<ReplayEvent> events;
};

/// The replay as the file holds it: values rounded to the quantisation steps.
Replay Quantised(const Replay& replay);

std::vector<uint8_t> EncodeReplay(const Replay& replay);
/// Throws core::Error (usage) naming `source` and what is wrong: not a replay, another version,
/// truncated, checksum mismatch, a malformed header.
Replay DecodeReplay(std::span<const uint8_t> bytes, std::string_view source);

/// Writes atomically (temporary file, then rename).
void WriteReplayFile(const std::filesystem::path& path, const Replay& replay);
std::vector<uint8_t> ReadReplayBytes(const std::filesystem::path& path);
Replay ReadReplayFile(const std::filesystem::path& path);

/// The names of the payload's columns for `num_robots` robots (frame columns, then per robot).
std::vector<std::string> ReplayColumns(int num_robots);

}  // namespace referee
