#pragma once
// What one Nao perceives each 20 ms cycle and what it sends back, with SimSpark's content,
// frames and units (simspark-2011.md 5.2-5.4) as unrounded doubles. Angles are in degrees
// where SimSpark uses degrees. No ground truth reaches an agent except `truth`, which only the
// single-robot protocols (speed runs, learning tasks) fill in (DESIGN 3, 6.3).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/joints.h"

namespace agent {

/// SimSpark's play modes (simspark-2011.md 4.2), in its enum order.
enum class PlayMode : int {
  kBeforeKickOff = 0,
  kKickOffLeft,
  kKickOffRight,
  kPlayOn,
  kKickInLeft,
  kKickInRight,
  kCornerKickLeft,
  kCornerKickRight,
  kGoalKickLeft,
  kGoalKickRight,
  kOffsideLeft,
  kOffsideRight,
  kGameOver,
  kGoalLeft,
  kGoalRight,
  kFreeKickLeft,
  kFreeKickRight,
};

/// The string SimSpark sends in (GS (pm ...)).
std::string_view PlayModeName(PlayMode mode);

enum class Side : int { kLeft = 0, kRight = 1 };

/// A polar observation in the head frame: distance, horizontal angle (positive to the left),
/// vertical angle (positive up).
struct Polar {
  double distance_m = 0.0;
  double horizontal_deg = 0.0;
  double vertical_deg = 0.0;
};

/// The eight landmarks vision reports: four corner flags and four goal-post tops.
enum class Landmark : int { kF1L = 0, kF2L, kF1R, kF2R, kG1L, kG2L, kG1R, kG2R };
inline constexpr int kNumLandmarks = 8;
inline constexpr std::array<std::string_view, kNumLandmarks> kLandmarkNames = {
    "F1L", "F2L", "F1R", "F2R", "G1L", "G2L", "G1R", "G2R"};

/// Body parts of another robot that vision reports.
enum class BodyPart : int { kHead = 0, kRLowerArm, kLLowerArm, kRFoot, kLFoot };
inline constexpr int kNumBodyParts = 5;

struct SeenPlayer {
  std::string team;
  int unum = 0;
  std::array<std::optional<Polar>, kNumBodyParts> parts;
};

struct SeenLine {
  Polar begin;
  Polar end;
};

/// One vision frame (every third cycle): only what lies inside the 120 deg view cones.
struct Vision {
  std::array<std::optional<Polar>, kNumLandmarks> landmarks;
  std::optional<Polar> ball;
  std::vector<SeenPlayer> players;
  std::vector<SeenLine> lines;
};

/// Force resistance perceptor of one foot, present only while the foot touches something.
struct FootForce {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  ///< force-weighted contact centre, foot frame
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();   ///< sum of contact forces, foot frame
};

struct HeardMessage {
  double time_s = 0.0;
  bool self = false;
  double direction_deg = 0.0;  ///< listener-team global frame; 0 when self
  std::string message;
};

/// Ground truth for single-robot protocols only (SimSpark field frame, radians for yaw).
struct GroundTruth {
  Eigen::Vector3d torso_position_m = Eigen::Vector3d::Zero();
  double torso_yaw_rad = 0.0;
  std::optional<Eigen::Vector3d> ball_position_m;
};

struct Percept {
  double time_s = 0.0;       ///< server time (advances in every mode)
  double game_time_s = 0.0;  ///< game clock
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  Side side = Side::kLeft;
  int unum = 0;
  JointArray<double> joint_deg{};
  Eigen::Vector3d gyro_deg_s = Eigen::Vector3d::Zero();     ///< torso frame
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();     ///< torso frame, includes -g
  std::optional<FootForce> left_foot;
  std::optional<FootForce> right_foot;
  std::optional<Vision> vision;
  std::vector<HeardMessage> heard;
  std::optional<GroundTruth> truth;
};

/// beam x y rot: own-team coordinates, metres and degrees (0 faces the opponent goal).
struct Beam {
  double x_m = 0.0;
  double y_m = 0.0;
  double rot_deg = 0.0;
};

struct Action {
  JointArray<double> joint_velocity_rad_s{};  ///< persists in the world until the next Action
  std::optional<Beam> beam;
  std::optional<std::string> say;
};

/// One Nao's mind: a Percept in, an Action out, every 20 ms.
class Agent {
 public:
  virtual ~Agent() = default;
  virtual Action Think(const Percept& percept) = 0;
};

}  // namespace agent
