#pragma once
// The 2011 simulated Nao (RoboCup 3D, rcssserver3d 0.6.5) as a model value: bodies, masses,
// shapes, joint anchors, axes and ranges. Values copied into the project from the reference
// simulator's robot files (R065 data/rsg/agent/nao/nao.rsg, naoneckhead.rsg, naoarm.rsg,
// naoleg.rsg, hingejoint.rsg), as tabulated in simspark-2011.md sections 1.2-1.4.
//
// Frame: SimSpark's construction frame. The robot faces +y, +x is its right, +z is up; every
// position is relative to the torso centre in the zero pose (all joint angles 0: legs straight,
// arms pointing forward). The world (referee/) builds ODE bodies from this; the agent's own
// kinematics and centre-of-mass model read the same values.

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "agent/joints.h"

namespace agent {

enum class Shape { kBox, kSphere, kCapsule };

enum class Body : int {
  kTorso = 0, kNeck, kHead,
  kLShoulder, kLUpperArm, kLElbow, kLLowerArm,
  kRShoulder, kRUpperArm, kRElbow, kRLowerArm,
  kLHip1, kLHip2, kLThigh, kLShank, kLAnkle, kLFoot,
  kRHip1, kRHip2, kRThigh, kRShank, kRAnkle, kRFoot,
};
inline constexpr int kNumBodies = 23;

struct BodySpec {
  std::string_view name;
  Body parent;            ///< parent body (the torso is its own parent)
  Eigen::Vector3d centre_m;  ///< body centre relative to the torso centre, construction frame
  Shape shape;
  Eigen::Vector3d size_m;  ///< box: x, y, z lengths; sphere: (r, 0, 0); capsule: (r, length, 0) along z
  double mass_kg;
  bool collides;           ///< has a collision geometry (joint spheres are mass-only)
};

struct JointSpec {
  Joint joint;
  Body child;              ///< body1 in ODE (the hinge angle is child relative to parent)
  Body parent;             ///< body2
  Eigen::Vector3d anchor_m;  ///< relative to the torso centre, construction frame
  Eigen::Vector3d axis;      ///< unit axis, construction frame
};

/// The 23 bodies in Body order. Positions are the derived "rel. torso centre" column.
const std::array<BodySpec, kNumBodies>& NaoBodies();

/// The 22 hinges in Joint order.
const std::array<JointSpec, kNumJoints>& NaoJoints();

const BodySpec& Spec(Body body);
const JointSpec& Spec(Joint joint);

/// Total mass: 4.6071 kg.
double NaoTotalMassKg();

/// Torso centre height above the sole in the zero pose: 0.385 m.
inline constexpr double kTorsoAboveSoleZeroPoseM = 0.385;

/// Joint motor and limit settings shared by all 22 hinges (hingejoint.rsg).
struct MotorSpec {
  double fmax_nm = 10.0;
  double joint_cfm = 1e-8;
  double stop_cfm = 1e-8;
  double stop_erp = 0.8;
  double fudge_factor = 1e-5;
  double stop_bounce = 1.0;
};

/// Construction frame (x right, y forward, z up) to the robot frame used by the agent's
/// kinematics (x forward, y left, z up).
inline Eigen::Vector3d ConstructionToRobot(const Eigen::Vector3d& v) {
  return Eigen::Vector3d(v.y(), -v.x(), v.z());
}

}  // namespace agent
