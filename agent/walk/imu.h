#pragma once
// Torso tilt and roll from the gyro and the accelerometer (a complementary filter standing in
// for the released 4-state Kalman filter, utaustinvilla-walk.md 2.6; the 2011 simulator's IMU
// has no noise and no bias). Robot frame: tilt = rotation about y (positive = leaning forward),
// roll = rotation about x (positive = leaning right, the left side up).

#include <Eigen/Core>

namespace agent::walk {

struct ImuEstimate {
  double tilt_rad = 0;
  double roll_rad = 0;
  bool initialised = false;
  bool operator==(const ImuEstimate&) const = default;
};

/// Weight of the gyro-integrated estimate per 20 ms cycle (time constant ~0.4 s).
inline constexpr double kImuGyroWeight = 0.95;

/// The tilt and roll the accelerometer alone gives (SimSpark torso frame, m/s^2; at rest
/// (0, 0, +9.81)).
Eigen::Vector2d AccelTiltRoll(const Eigen::Vector3d& accel_m_s2);

/// One cycle: percept gyro (deg/s) and accelerometer (m/s^2), SimSpark's torso frame (x right,
/// y forward, z up). Readings that are not finite or implausibly large are skipped.
ImuEstimate UpdateImu(const ImuEstimate& estimate, const Eigen::Vector3d& gyro_deg_s,
                      const Eigen::Vector3d& accel_m_s2, double dt_s);

/// Torso orientation (robot frame, torso to gravity-aligned): Ry(tilt) Rx(roll).
Eigen::Matrix3d TorsoRotation(const ImuEstimate& estimate);

}  // namespace agent::walk
