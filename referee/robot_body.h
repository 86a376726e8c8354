#pragma once
// One Nao built in ODE from agent/nao_model.h (internal to referee/). Faithful: 23 bodies and
// 22 hinges exactly as SimSpark. Merged (fast): the mass-only joint spheres are merged into a
// neighbour (14 bodies), pairs of hinges with a common point become universal joints; the
// kinematics, joint angles and total mass distribution are the same.

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <array>
#include <deque>
#include <string>
#include <vector>

#include "agent/nao_model.h"
#include "referee/ode_world.h"
#include "referee/physics_profile.h"

namespace referee {

/// What a geom is, for the collision callback (stored as the geom's data pointer).
enum class GeomKind { kGround, kStatic, kBall, kRobotPart };
struct GeomTag {
  GeomKind kind = GeomKind::kStatic;
  int robot = -1;  ///< robot index for kRobotPart
  agent::Body part = agent::Body::kTorso;
  int foot = -1;  ///< 0 left foot, 1 right foot, -1 not a foot
};

/// One hinge DOF in ODE: a hinge, or axis 1 or 2 of a universal joint, with the sign that
/// turns ODE's angle into SimSpark's (child relative to parent about the model axis).
struct JointDof {
  dJointID joint = nullptr;
  bool universal = false;
  int axis = 1;  ///< universal: 1 or 2
  double sign = 1.0;
};

/// A model body's frame: the ODE body carrying it and the model body's pose in that body frame.
struct PartFrame {
  int body = 0;  ///< index into RobotBody::bodies
  Eigen::Isometry3d in_body = Eigen::Isometry3d::Identity();
};

struct RobotBody {
  std::vector<BodyId> bodies;  ///< torso first
  std::array<PartFrame, agent::kNumBodies> parts{};
  agent::JointArray<JointDof> dofs{};
  dSpaceID space = nullptr;    ///< the robot's own space (never collided with itself)
  std::vector<GeomTag*> tags;  ///< owned by the caller's storage
};

/// Builds the robot in the zero pose with the torso centre at `torso_pose` (its rotation maps
/// construction-frame axes to the field frame). `tag_storage` keeps the geom tags alive at
/// stable addresses.
RobotBody BuildRobot(OdeWorld& ode, const PhysicsProfile& profile, int robot_index,
                     const std::string& robot_name, const Eigen::Isometry3d& torso_pose,
                     std::deque<GeomTag>& tag_storage);

/// SimSpark's hinge angle of one DOF (rad).
double DofAngle(const JointDof& dof);
/// Writes a velocity command (rad/s, SimSpark's sense) to the DOF's motor.
void SetDofVelocity(const JointDof& dof, double velocity_rad_s);

/// Pose of a model body in the field frame.
Eigen::Isometry3d PartPose(const OdeWorld& ode, const RobotBody& robot, agent::Body part);

}  // namespace referee
