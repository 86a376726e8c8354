#pragma once
// Leg forward and inverse kinematics of the Nao (hip yaw-pitch about a 45 deg axis, hip roll,
// hip pitch, knee, ankle pitch, ankle roll), with the link lengths a parameter.
//
// Frame: the robot frame (x forward, y left, z up), millimetres, origin at the midpoint between
// the two hip joints, torso fixed. Angles are the SimSpark hinge angles of the 2011 model
// (agent/nao_model.h), so a solution is written straight onto the 22 joints: every axis below
// is the model's axis (construction frame, child relative to parent, right-hand rule) turned
// into the robot frame with agent::ConstructionToRobot:
//   hip yaw-pitch  left (0, 1, -1)/sqrt2, right (0, 1, 1)/sqrt2   (model: (-h,0,-h), (-h,0,h))
//   hip roll, ankle roll   (1, 0, 0): positive moves the leg (foot) toward +y, the left
//   hip pitch, knee, ankle pitch  (0, -1, 0): positive swings the thigh/shank forward and lifts
//                                  the toe; the knee bends with negative angles (-130..1)
// Both hip yaw-pitch joints at the same negative angle turn both feet outward (toe out): the
// left axis points down (yaw +|a| of the left foot), the right axis up (yaw -|a|).
//
// The released UT code works in the B-Human/UT joint convention and maps with a sign table
// (utaustinvilla-walk.md 2.9, whose left-leg roll signs of -1 disagree with the model's axes
// and ranges); holowalk solves in the model's convention directly and tests it against FK built
// from agent/nao_model.h.

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agent/joints.h"

namespace agent::kinematics {

enum class Leg { kLeft = 0, kRight = 1 };

/// +1 for the left leg (+y), -1 for the right.
constexpr double SideSign(Leg leg) { return leg == Leg::kLeft ? 1.0 : -1.0; }

struct LegGeometry {
  double hip_separation_mm = 100.0;  ///< distance between the two hip joints
  double thigh_mm = 100.0;           ///< hip to knee, downward component in the straight leg
  double thigh_forward_mm = 0.0;     ///< knee forward of the hip in the straight leg
  double tibia_mm = 102.75;          ///< knee to ankle (straight down)
  bool operator==(const LegGeometry&) const = default;
};

/// The simulated 2011 Nao's legs, read off agent/nao_model.h: hips 110 mm apart, hip-knee
/// (5 mm forward, 120 mm down), knee-ankle 100 mm.
LegGeometry SimLegGeometry();

/// One leg's six hinge angles, SimSpark convention, radians.
struct LegAngles {
  double hip_yaw_pitch_rad = 0;
  double hip_roll_rad = 0;
  double hip_pitch_rad = 0;
  double knee_pitch_rad = 0;
  double foot_pitch_rad = 0;
  double foot_roll_rad = 0;
  bool operator==(const LegAngles&) const = default;
};

/// Pose of the ankle joint (the foot-pitch/roll anchor) and of the foot, relative to the hip
/// midpoint in the robot frame. The rotation is the foot's orientation (identity = flat, facing
/// forward).
struct FootPose {
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

/// The hip yaw-pitch axis of a leg in the robot frame (unit).
Eigen::Vector3d HipYawPitchAxis(Leg leg);

/// Forward kinematics of one leg.
FootPose LegForward(const LegGeometry& geometry, Leg leg, const LegAngles& angles);

struct LegSolution {
  LegAngles angles;
  /// Foot yaw the fixed hip yaw-pitch could not give (target minus achieved, about the sole
  /// normal); the sole normal and the ankle position are always met exactly.
  double yaw_error_rad = 0;
};

/// Inverse kinematics with the hip yaw-pitch fixed (the walk's "groin" angle, shared by both
/// legs): ankle position exact, sole parallel to the target's sole, knee bent backward.
/// nullopt when the ankle is out of the leg's reach (too far from or too near the hip).
std::optional<LegSolution> SolveLeg(const LegGeometry& geometry, Leg leg, const FootPose& target,
                                    double hip_yaw_pitch_rad);

/// As SolveLeg, but an unreachable ankle is moved along the hip-ankle line to the nearest
/// reachable distance (the leg stretched or folded toward it); for the walker's hot loop.
LegSolution SolveLegClamped(const LegGeometry& geometry, Leg leg, const FootPose& target,
                            double hip_yaw_pitch_rad);

/// The joint of each angle of a leg, in LegAngles order.
std::array<Joint, 6> LegJoints(Leg leg);

/// Writes/reads a leg's angles (radians) into/from a 22-joint array.
void WriteLeg(JointArray<double>& joints_rad, Leg leg, const LegAngles& angles);
LegAngles ReadLeg(const JointArray<double>& joints_rad, Leg leg);

/// Rotation about an axis through the origin (right-hand rule).
Eigen::Matrix3d Rotation(const Eigen::Vector3d& axis, double angle_rad);

}  // namespace agent::kinematics
