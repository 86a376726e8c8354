#include "agent/world_model/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "agent/kinematics/body_model.h"
#include "agent/nao_model.h"

namespace agent::world_model {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kGravityM_S2 = 9.81;
/// Accelerometer readings farther than this from 1 g do not correct the tilt estimate.
constexpr double kAccelGateM_S2 = 1.5;
}  // namespace

CameraPose CameraInTorso(double head_yaw_deg, double head_pitch_deg) {
  const JointSpec& yaw = Spec(Joint::kHeadYaw);
  const JointSpec& pitch = Spec(Joint::kHeadPitch);
  const Eigen::Vector3d neck = ConstructionToRobot(yaw.anchor_m);
  const Eigen::Vector3d pivot = ConstructionToRobot(pitch.anchor_m);
  const Eigen::Vector3d head = ConstructionToRobot(Spec(Body::kHead).centre_m);
  const Eigen::Matrix3d r_yaw =
      Eigen::AngleAxisd(head_yaw_deg * kDegToRad, ConstructionToRobot(yaw.axis)).toRotationMatrix();
  const Eigen::Matrix3d r_pitch =
      Eigen::AngleAxisd(head_pitch_deg * kDegToRad, ConstructionToRobot(pitch.axis))
          .toRotationMatrix();
  CameraPose pose;
  pose.rotation = r_yaw * r_pitch;
  pose.position_m = neck + r_yaw * ((pivot - neck) + r_pitch * (head - pivot));
  return pose;
}

CameraPose CameraInLevel(const CameraPose& in_torso, const Eigen::Matrix3d& torso_rotation) {
  return {torso_rotation * in_torso.rotation, torso_rotation * in_torso.position_m};
}

Eigen::Vector3d PolarToCamera(const Polar& polar) {
  const double theta = polar.horizontal_deg * kDegToRad, phi = polar.vertical_deg * kDegToRad;
  const double c = std::cos(phi);
  return polar.distance_m *
         Eigen::Vector3d(c * std::cos(theta), c * std::sin(theta), std::sin(phi));
}

Eigen::Vector3d ObservationVector(const CameraPose& camera, const Polar& polar) {
  return camera.position_m + camera.rotation * PolarToCamera(polar);
}

double TorsoHeightM(const JointArray<double>& joint_deg, const Eigen::Matrix3d& torso_rotation) {
  JointArray<double> rad{};
  for (int j = 0; j < kNumJoints; ++j) rad[j] = joint_deg[j] * kDegToRad;
  const kinematics::BodyMotions motions = kinematics::ForwardBodies(rad);
  double lowest = std::numeric_limits<double>::infinity();
  for (Body foot : {Body::kLFoot, Body::kRFoot}) {
    const BodySpec& spec = Spec(foot);
    const Eigen::Isometry3d& m = motions[static_cast<size_t>(foot)];
    // The four corners of the sole (the box's bottom face).
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector3d offset(((corner & 1) ? 0.5 : -0.5) * spec.size_m.x(),
                                   ((corner & 2) ? 0.5 : -0.5) * spec.size_m.y(),
                                   -0.5 * spec.size_m.z());
      const double z = (torso_rotation * ConstructionToRobot(m * (spec.centre_m + offset))).z();
      lowest = std::min(lowest, z);
    }
  }
  return -lowest;
}

BodyEstimate UpdateBody(const BodyEstimate& previous, const Percept& percept, double dt_s,
                        bool with_height) {
  BodyEstimate out = previous;
  // Only readings near 1 g correct the tilt: foot impacts and the fast walks' torso
  // accelerations point the accelerometer far from gravity (traced: Fast's tilt estimate ran to
  // 85 deg against a true 18 deg within 1 s of walking, and the pitched camera lost the pose).
  // Other cycles integrate the gyro only (a non-finite reading is skipped by UpdateImu).
  const bool quasi_static = !previous.imu.initialised ||
                            std::abs(percept.accel_m_s2.norm() - kGravityM_S2) <= kAccelGateM_S2;
  const Eigen::Vector3d accel =
      quasi_static ? percept.accel_m_s2
                   : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  out.imu = walk::UpdateImu(previous.imu, percept.gyro_deg_s, accel, dt_s);
  out.torso_rotation = walk::TorsoRotation(out.imu);
  out.camera = CameraInLevel(CameraInTorso(percept.joint_deg[Index(Joint::kHeadYaw)],
                                           percept.joint_deg[Index(Joint::kHeadPitch)]),
                             out.torso_rotation);
  if (with_height) out.torso_height_m = TorsoHeightM(percept.joint_deg, out.torso_rotation);
  out.camera_height_m = out.torso_height_m + out.camera.position_m.z();
  return out;
}

}  // namespace agent::world_model
