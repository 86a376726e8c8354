#pragma once
// Forward kinematics of the whole simulated 2011 Nao, built from agent/nao_model.h: each body's
// rigid motion from its zero pose for given hinge angles (child relative to parent about the
// model's axis through the model's anchor, right-hand rule, as ODE measures SimSpark's hinges),
// and the centre of mass with the simulated robot's masses. The walk engine's sensed and
// expected COM use this, not the real Nao's masses (DESIGN 8).

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agent/joints.h"
#include "agent/nao_model.h"

namespace agent::kinematics {

/// Rigid motion of every body from the zero pose, torso fixed, construction frame, metres.
using BodyMotions = std::array<Eigen::Isometry3d, kNumBodies>;

BodyMotions ForwardBodies(const JointArray<double>& joints_rad);

/// Centre of mass in the construction frame relative to the torso centre, metres.
Eigen::Vector3d CentreOfMassConstruction(const BodyMotions& motions);

/// The midpoint between the hip joints relative to the torso centre, construction frame, m.
Eigen::Vector3d HipMidpointConstruction();

/// A point relative to the torso centre (construction frame, m) as the robot frame relative to
/// the hip midpoint in mm (the walk engine's and leg IK's frame).
Eigen::Vector3d ToWalkFrameMm(const Eigen::Vector3d& construction_m);

/// A rotation in the construction frame expressed in the robot frame.
Eigen::Matrix3d ToRobotRotation(const Eigen::Matrix3d& construction);

/// Centre of mass in the walk frame (robot frame, hip midpoint, mm), torso upright.
Eigen::Vector3d CentreOfMassWalkFrame(const JointArray<double>& joints_rad);

/// Lowest point of the two foot soles (box corners) in the walk frame, z in mm, after rotating
/// the torso by `torso_rotation` (robot frame; identity = upright).
double LowestSoleZMm(const BodyMotions& motions, const Eigen::Matrix3d& torso_rotation);

}  // namespace agent::kinematics
