#pragma once
// Forward kinematics of the 2011 Nao (agent/nao_model.h): the field-frame poses of all 23 bodies
// from the torso's pose and the 22 hinge angles. Both physics profiles share these kinematics
// (the fast profile's universal joints turn about the same two axes as the hinges they merge),
// so a replay that stores only the torso pose and the joint angles redraws every body of either.
//
//   const auto poses = agent::BodyPoses(readings.torso_pose, readings.joint_rad);
//   poses[static_cast<int>(agent::Body::kHead)].translation()  // head centre, field frame
//
// A body's pose is its construction frame (x right, y forward, z up in the zero pose) at the
// body's centre; in the zero pose every body frame is parallel to the torso's.

#include <array>

#include <Eigen/Geometry>

#include "agent/joints.h"
#include "agent/nao_model.h"

namespace agent {

/// The hinge that moves `body` relative to its parent (a Joint index); -1 for the torso.
int JointOfBody(Body body);

/// Poses of the 23 bodies in Body order. `torso_pose` maps the torso's construction frame to the
/// field frame (RobotReadings::torso_pose); `joint_rad` are SimSpark's hinge angles (child
/// relative to parent about the model axis).
std::array<Eigen::Isometry3d, kNumBodies> BodyPoses(const Eigen::Isometry3d& torso_pose,
                                                    const JointArray<double>& joint_rad);

}  // namespace agent
