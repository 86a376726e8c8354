#include "agent/kinematics/leg_kinematics.h"

#include <algorithm>
#include <cmath>

#include "agent/nao_model.h"

namespace agent::kinematics {

namespace {

const Eigen::Vector3d kRollAxis(1, 0, 0);
const Eigen::Vector3d kPitchAxis(0, -1, 0);

Eigen::Vector3d HipPosition(const LegGeometry& g, Leg leg) {
  return Eigen::Vector3d(0, SideSign(leg) * 0.5 * g.hip_separation_mm, 0);
}

// Angle of a vector in the x-z plane measured forward from straight down.
double ForwardAngle(double x, double z) { return std::atan2(x, -z); }

LegSolution Solve(const LegGeometry& g, Leg leg, const FootPose& target, double yaw_pitch) {
  LegSolution out;
  LegAngles& a = out.angles;
  a.hip_yaw_pitch_rad = yaw_pitch;
  const Eigen::Matrix3d r0 = Rotation(HipYawPitchAxis(leg), yaw_pitch);
  // Ankle in the frame after the fixed yaw-pitch: q = Rx(roll) Ry(-pitch) (thigh + Ry(-knee) tibia).
  const Eigen::Vector3d q = r0.transpose() * (target.position_mm - HipPosition(g, leg));
  a.hip_roll_rad = std::atan2(q.y(), -q.z());
  const double wz = -std::hypot(q.y(), q.z());  // the leg plane after removing the roll
  const double d2 = q.squaredNorm();
  const double l1 = std::hypot(g.thigh_mm, g.thigh_forward_mm);
  const double beta = std::atan2(g.thigh_forward_mm, g.thigh_mm);
  const double c = std::clamp((d2 - l1 * l1 - g.tibia_mm * g.tibia_mm) / (2 * l1 * g.tibia_mm), -1.0, 1.0);
  a.knee_pitch_rad = beta - std::acos(c);
  const double vx = g.thigh_forward_mm + g.tibia_mm * std::sin(a.knee_pitch_rad);
  const double vz = -g.thigh_mm - g.tibia_mm * std::cos(a.knee_pitch_rad);
  a.hip_pitch_rad = ForwardAngle(q.x(), wz) - ForwardAngle(vx, vz);
  // Ankle: the sole normal in the shank frame is Ry(-pitch) Rx(roll) e_z.
  const Eigen::Matrix3d shank = r0 * Rotation(kRollAxis, a.hip_roll_rad) *
                                Rotation(kPitchAxis, a.hip_pitch_rad + a.knee_pitch_rad);
  const Eigen::Vector3d n = shank.transpose() * target.rotation.col(2);
  a.foot_pitch_rad = std::atan2(-n.x(), n.z());
  a.foot_roll_rad = std::atan2(-n.y(), std::hypot(n.x(), n.z()));
  // The yaw the fixed hip yaw-pitch left over, about the target's sole normal.
  const Eigen::Matrix3d achieved =
      shank * Rotation(kPitchAxis, a.foot_pitch_rad) * Rotation(kRollAxis, a.foot_roll_rad);
  const Eigen::Vector3d want = target.rotation.col(0), got = achieved.col(0);
  out.yaw_error_rad = std::atan2(got.cross(want).dot(target.rotation.col(2)), got.dot(want));
  return out;
}

}  // namespace

Eigen::Matrix3d Rotation(const Eigen::Vector3d& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

LegGeometry SimLegGeometry() {
  const Eigen::Vector3d hip_l = Spec(Joint::kLHipPitch).anchor_m;
  const Eigen::Vector3d hip_r = Spec(Joint::kRHipPitch).anchor_m;
  const Eigen::Vector3d knee = ConstructionToRobot(Spec(Joint::kLKneePitch).anchor_m - hip_l);
  const Eigen::Vector3d ankle =
      ConstructionToRobot(Spec(Joint::kLFootPitch).anchor_m - Spec(Joint::kLKneePitch).anchor_m);
  LegGeometry g;
  g.hip_separation_mm = 1000.0 * (hip_r - hip_l).norm();
  g.thigh_mm = -1000.0 * knee.z();
  g.thigh_forward_mm = 1000.0 * knee.x();
  g.tibia_mm = -1000.0 * ankle.z();
  return g;
}

Eigen::Vector3d HipYawPitchAxis(Leg leg) {
  return Eigen::Vector3d(0, 1, -SideSign(leg)).normalized();
}

FootPose LegForward(const LegGeometry& g, Leg leg, const LegAngles& a) {
  const Eigen::Matrix3d thigh = Rotation(HipYawPitchAxis(leg), a.hip_yaw_pitch_rad) *
                                Rotation(kRollAxis, a.hip_roll_rad) *
                                Rotation(kPitchAxis, a.hip_pitch_rad);
  const Eigen::Matrix3d shank = thigh * Rotation(kPitchAxis, a.knee_pitch_rad);
  FootPose pose;
  pose.position_mm = HipPosition(g, leg) + thigh * Eigen::Vector3d(g.thigh_forward_mm, 0, -g.thigh_mm) +
                     shank * Eigen::Vector3d(0, 0, -g.tibia_mm);
  pose.rotation = shank * Rotation(kPitchAxis, a.foot_pitch_rad) * Rotation(kRollAxis, a.foot_roll_rad);
  return pose;
}

std::optional<LegSolution> SolveLeg(const LegGeometry& g, Leg leg, const FootPose& target,
                                    double hip_yaw_pitch_rad) {
  const double d = (target.position_mm - HipPosition(g, leg)).norm();
  const double l1 = std::hypot(g.thigh_mm, g.thigh_forward_mm);
  const double tolerance = 1e-9 * (l1 + g.tibia_mm);
  if (d > l1 + g.tibia_mm + tolerance || d < std::abs(l1 - g.tibia_mm) - tolerance) return std::nullopt;
  if (!target.position_mm.allFinite() || !target.rotation.allFinite()) return std::nullopt;
  return Solve(g, leg, target, hip_yaw_pitch_rad);
}

LegSolution SolveLegClamped(const LegGeometry& g, Leg leg, const FootPose& target,
                            double hip_yaw_pitch_rad) {
  if (!target.position_mm.allFinite() || !target.rotation.allFinite()) {
    LegSolution zero;
    zero.angles.hip_yaw_pitch_rad = std::isfinite(hip_yaw_pitch_rad) ? hip_yaw_pitch_rad : 0.0;
    return zero;
  }
  return Solve(g, leg, target, hip_yaw_pitch_rad);
}

std::array<Joint, 6> LegJoints(Leg leg) {
  if (leg == Leg::kLeft)
    return {Joint::kLHipYawPitch, Joint::kLHipRoll,   Joint::kLHipPitch,
            Joint::kLKneePitch,   Joint::kLFootPitch, Joint::kLFootRoll};
  return {Joint::kRHipYawPitch, Joint::kRHipRoll,   Joint::kRHipPitch,
          Joint::kRKneePitch,   Joint::kRFootPitch, Joint::kRFootRoll};
}

void WriteLeg(JointArray<double>& joints_rad, Leg leg, const LegAngles& a) {
  const auto j = LegJoints(leg);
  const double values[6] = {a.hip_yaw_pitch_rad, a.hip_roll_rad,   a.hip_pitch_rad,
                            a.knee_pitch_rad,    a.foot_pitch_rad, a.foot_roll_rad};
  for (int i = 0; i < 6; ++i) joints_rad[static_cast<size_t>(Index(j[static_cast<size_t>(i)]))] = values[i];
}

LegAngles ReadLeg(const JointArray<double>& joints_rad, Leg leg) {
  const auto j = LegJoints(leg);
  auto at = [&](int i) { return joints_rad[static_cast<size_t>(Index(j[static_cast<size_t>(i)]))]; };
  return {at(0), at(1), at(2), at(3), at(4), at(5)};
}

}  // namespace agent::kinematics
