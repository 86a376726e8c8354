#pragma once
// What the world reads off one robot after a physics step: the raw material perceptors turn into
// a Percept. The world (ODE) fills it; vision and the percept builder consume it, so neither
// needs ODE.

#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "agent/nao_model.h"
#include "agent/percept.h"

namespace referee {

struct RobotReadings {
  agent::Side side = agent::Side::kLeft;
  int unum = 0;
  Eigen::Isometry3d torso_pose = Eigen::Isometry3d::Identity();  ///< torso body frame in field frame
  Eigen::Isometry3d head_pose = Eigen::Isometry3d::Identity();   ///< head body frame (camera)
  /// Field-frame positions of the parts other robots see: head, r/l lower arm, r/l foot.
  std::array<Eigen::Vector3d, agent::kNumBodyParts> part_positions_m{};
  agent::JointArray<double> joint_rad{};
  Eigen::Vector3d gyro_deg_s = Eigen::Vector3d::Zero();   ///< torso frame
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();   ///< torso frame, finite difference - g
  std::optional<agent::FootForce> left_foot;              ///< foot frame; only while in contact
  std::optional<agent::FootForce> right_foot;
};

}  // namespace referee
