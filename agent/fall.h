#pragma once
// Fall detection from the robot's own sensors: the accelerometer (low-passed), with the gyro
// to tell when a fallen robot has come to rest. Robot frame (x forward, y left, z up): an
// upright torso reads +g on z; lying on the back, x (the chest) points up and reads +g; on
// the front x reads -g; on the right side y (the left) points up and reads +g.
// Thresholds after the released detector (utaustinvilla-walk.md 5: low-pass 0.9/0.1, 6.5 m/s^2
// on the horizontal axes, spurious readings dropped), restated in holowalk's frames.

#include <Eigen/Core>

#include "agent/percept.h"

namespace agent {

enum class FallState { kUpright, kOnFront, kOnBack, kOnLeft, kOnRight };

std::string_view FallStateName(FallState state);

struct FallParams {
  double low_pass = 0.1;             ///< weight of a new reading
  double fallen_accel_m_s2 = 6.5;    ///< |a_x| or |a_y| beyond this: fallen (~41 deg of lean)
  double upright_accel_m_s2 = 8.0;   ///< a_z above this: upright again
  double spurious_accel_m_s2 = 30.0;  ///< readings beyond this (contact spikes) are dropped
  double still_gyro_deg_s = 30.0;    ///< every gyro axis below this: at rest
};

struct FallDetector {
  Eigen::Vector3d accel_robot_m_s2 = Eigen::Vector3d(0, 0, 9.81);  ///< low-passed
  bool initialised = false;
  FallState state = FallState::kUpright;
};

/// One cycle from the percept's accelerometer (SimSpark torso frame).
FallDetector UpdateFallDetector(const FallParams& params, const FallDetector& detector,
                                const Percept& percept);

/// Classifies a low-passed robot-frame acceleration (the largest horizontal component wins;
/// fallen needs it beyond the threshold, recovery needs a_z above the upright threshold).
FallState ClassifyFall(const FallParams& params, const Eigen::Vector3d& accel_robot_m_s2,
                       FallState previous);

/// Every gyro axis below the rest threshold.
bool IsStill(const FallParams& params, const Percept& percept);

}  // namespace agent
