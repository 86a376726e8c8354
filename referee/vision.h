#pragma once
// SimSpark's RestrictedVisionPerceptor as pure functions (no ODE): what one robot's camera sees
// of landmarks, lines, the ball and the robots' visible parts, in head-relative polar
// coordinates with SimSpark's noise. Behaviour paraphrased from rcssserver3d 0.6.5
// (R065 plugin/soccer/restrictedvisionperceptor/restrictedvisionperceptor.cpp, DynamicAxisPercept
// and SenseLine; settings from R065 data/rsg/agent/nao/naoneckhead.rsg), as tabulated in
// simspark-2011.md 5.3 and section 8 items 24-26. Values copied into the project.
//
// Camera frame: the head body frame in SimSpark's construction convention: the head faces its
// local +y, +x is its right, +z up. The camera sits at the head centre.
//
// Polar output: distance (m), horizontal angle theta (deg, 0 straight ahead, positive to the
// left), vertical angle phi (deg, positive up), unrounded doubles.
//
// SimSpark quirks kept on purpose:
// * For objects (flags, ball, players) the reported distance is that of the true relative
//   vector; the calibration offset moves only the angles (and the 0.1 m cut). For lines the
//   offset is subtracted from the camera position, so it moves distances too.
// * A player is listed when its torso centre (where SimSpark's AgentState sits) or any of its
//   five parts is visible; a listed player can therefore have no parts.
// * The agent itself is among the robots: its own lower arms and feet appear when visible.
// * A line with one endpoint visible and the other behind or outside the view is clipped to the
//   view rectangle on the 0.1 m focal plane; a line none of whose clipped points is visible is
//   dropped.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "agent/percept.h"
#include "core/random.h"
#include "referee/field_model.h"

namespace referee {

/// Settings of the vision perceptor. The defaults are the 2011 Nao's.
struct VisionConfig {
  double horizontal_cone_deg = 120.0;  ///< full view cone; kept if |theta| <= half of it
  double vertical_cone_deg = 120.0;    ///< full view cone; kept if |phi| <= half of it
  double min_distance_m = 0.1;         ///< objects at or closer than this are dropped
  double focal_length_m = 0.1;         ///< focal plane used to clip lines
  bool add_noise = true;               ///< noise and calibration offset (addNoise true)
  bool sense_lines = true;             ///< report field lines (setSenseLine true)
  double distance_sigma_percent = 0.0965;  ///< d += N(0, sigma) * d / 100
  double theta_sigma_deg = 0.1480;     ///< horizontal angle noise
  double phi_sigma_deg = 0.1225;       ///< vertical angle noise
  double calibration_error_m = 0.005;  ///< offset drawn U(-e, e) per axis once per robot
  int interval_cycles = 3;             ///< a vision frame every third cycle (setInterval 3)
};

/// What another robot (or the viewer itself) shows to a camera.
struct VisibleRobot {
  std::string team;
  int unum = 0;
  Eigen::Vector3d torso_position_m = Eigen::Vector3d::Zero();  ///< field frame
  /// Field-frame positions of head, r/l lower arm, r/l foot (agent::BodyPart order).
  std::array<Eigen::Vector3d, agent::kNumBodyParts> part_positions_m{};
};

/// Everything in the world vision can report, in the field frame.
struct VisionScene {
  std::array<Eigen::Vector3d, agent::kNumLandmarks> landmarks_m{};
  std::vector<LineSegment> lines;
  std::optional<Eigen::Vector3d> ball_m;  ///< absent when no ball is on the field
  std::vector<VisibleRobot> robots;
};

/// The static part of a scene for a field: landmark positions and the lines vision reports.
VisionScene StaticScene(const FieldModel& field);

/// The per-robot calibration offset, U(-e, e) m per axis (x, y, z drawn in that order); zero
/// when noise is off. Draw it once per robot per match from that robot's own stream.
Eigen::Vector3d DrawCalibrationOffset(const VisionConfig& config, core::Rng& rng);

/// Polar coordinates of a camera-frame vector (no cone test, no noise).
agent::Polar ToPolar(const Eigen::Vector3d& camera_vector_m);

/// Whether a polar lies inside the view cones and beyond the minimum distance.
bool InView(const VisionConfig& config, const agent::Polar& polar);

/// Adds SimSpark's noise to one polar: distance, then theta, then phi from `rng`.
agent::Polar AddNoise(const VisionConfig& config, const agent::Polar& polar, core::Rng& rng);

/// One point object (flag, ball, body part) seen from the camera: world-frame relative vector
/// plus the calibration offset, rotated into the camera frame; nullopt outside the view. No
/// noise. The distance is the true one (see the header comment).
std::optional<agent::Polar> SeePoint(const VisionConfig& config,
                                     const Eigen::Isometry3d& camera_pose,
                                     const Eigen::Vector3d& calibration_offset_m,
                                     const Eigen::Vector3d& point_m);

/// One line segment given in the camera frame, clipped to the view as SimSpark does; nullopt
/// when nothing of it is reported. No noise.
std::optional<agent::SeenLine> ClipLine(const VisionConfig& config,
                                        const Eigen::Vector3d& begin_camera_m,
                                        const Eigen::Vector3d& end_camera_m);

/// A full vision frame for a camera. Noise (when config.add_noise) comes from `rng`, drawn in
/// the order landmarks, ball, robots (parts in BodyPart order), lines (begin, then end).
agent::Vision See(const VisionConfig& config, const VisionScene& scene,
                  const Eigen::Isometry3d& camera_pose,
                  const Eigen::Vector3d& calibration_offset_m, core::Rng& rng);

/// Whether the cycle with this index (0 = first) carries a vision frame.
inline bool IsVisionCycle(const VisionConfig& config, int64_t cycle) {
  return cycle % config.interval_cycles == 0;
}

}  // namespace referee
