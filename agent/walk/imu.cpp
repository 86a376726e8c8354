#include "agent/walk/imu.h"

#include <cmath>
#include <numbers>

#include "agent/kinematics/leg_kinematics.h"
#include "agent/nao_model.h"

namespace agent::walk {

Eigen::Vector2d AccelTiltRoll(const Eigen::Vector3d& accel_m_s2) {
  const Eigen::Vector3d a = ConstructionToRobot(accel_m_s2);
  // Up in the torso frame is Ry(-tilt) Rx(-roll) e_z ~ (-sin tilt, sin roll, cos).
  return {std::atan2(-a.x(), a.z()), std::atan2(a.y(), a.z())};
}

ImuEstimate UpdateImu(const ImuEstimate& estimate, const Eigen::Vector3d& gyro_deg_s,
                      const Eigen::Vector3d& accel_m_s2, double dt_s) {
  ImuEstimate out = estimate;
  const bool accel_ok = accel_m_s2.allFinite() && accel_m_s2.norm() < 30.0 && accel_m_s2.norm() > 1.0;
  const bool gyro_ok = gyro_deg_s.allFinite() && gyro_deg_s.norm() < 2000.0;
  if (!out.initialised) {
    if (!accel_ok) return out;
    const Eigen::Vector2d tr = AccelTiltRoll(accel_m_s2);
    out.tilt_rad = tr.x();
    out.roll_rad = tr.y();
    out.initialised = true;
    return out;
  }
  if (gyro_ok) {
    const Eigen::Vector3d w = ConstructionToRobot(gyro_deg_s) * (std::numbers::pi / 180.0);
    out.tilt_rad += w.y() * dt_s;
    out.roll_rad += w.x() * dt_s;
  }
  if (accel_ok) {
    const Eigen::Vector2d tr = AccelTiltRoll(accel_m_s2);
    const double g = gyro_ok ? kImuGyroWeight : 0.0;
    out.tilt_rad = g * out.tilt_rad + (1.0 - g) * tr.x();
    out.roll_rad = g * out.roll_rad + (1.0 - g) * tr.y();
  }
  return out;
}

Eigen::Matrix3d TorsoRotation(const ImuEstimate& e) {
  return kinematics::Rotation(Eigen::Vector3d::UnitY(), e.tilt_rad) *
         kinematics::Rotation(Eigen::Vector3d::UnitX(), e.roll_rad);
}

}  // namespace agent::walk
