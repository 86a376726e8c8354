#include "agent/kinematics/body_model.h"

#include <limits>

namespace agent::kinematics {

namespace {

// For each body, the hinge that attaches it to its parent (-1 for the torso).
std::array<int, kNumBodies> JointOfBody() {
  std::array<int, kNumBodies> out{};
  out.fill(-1);
  for (const auto& j : NaoJoints()) out[static_cast<size_t>(j.child)] = Index(j.joint);
  return out;
}

Eigen::Matrix3d ConstructionToRobotMatrix() {
  Eigen::Matrix3d m;
  m << 0, 1, 0, -1, 0, 0, 0, 0, 1;  // (x, y, z) -> (y, -x, z)
  return m;
}

}  // namespace

BodyMotions ForwardBodies(const JointArray<double>& joints_rad) {
  static const auto joint_of_body = JointOfBody();
  BodyMotions m;
  for (int b = 0; b < kNumBodies; ++b) {
    const auto& spec = NaoBodies()[static_cast<size_t>(b)];
    const int j = joint_of_body[static_cast<size_t>(b)];
    if (j < 0) {
      m[static_cast<size_t>(b)] = Eigen::Isometry3d::Identity();
      continue;
    }
    // Parents precede children in Body order (nao_model.cpp), so the parent is ready.
    const auto& joint = NaoJoints()[static_cast<size_t>(j)];
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translate(joint.anchor_m);
    local.rotate(Eigen::AngleAxisd(joints_rad[static_cast<size_t>(j)], joint.axis.normalized()));
    local.translate(-joint.anchor_m);
    m[static_cast<size_t>(b)] = m[static_cast<size_t>(spec.parent)] * local;
  }
  return m;
}

Eigen::Vector3d CentreOfMassConstruction(const BodyMotions& motions) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0;
  for (int b = 0; b < kNumBodies; ++b) {
    const auto& spec = NaoBodies()[static_cast<size_t>(b)];
    sum += spec.mass_kg * (motions[static_cast<size_t>(b)] * spec.centre_m);
    mass += spec.mass_kg;
  }
  return sum / mass;
}

Eigen::Vector3d HipMidpointConstruction() {
  return 0.5 * (Spec(Joint::kLHipPitch).anchor_m + Spec(Joint::kRHipPitch).anchor_m);
}

Eigen::Vector3d ToWalkFrameMm(const Eigen::Vector3d& construction_m) {
  return 1000.0 * ConstructionToRobot(construction_m - HipMidpointConstruction());
}

Eigen::Matrix3d ToRobotRotation(const Eigen::Matrix3d& construction) {
  static const Eigen::Matrix3d t = ConstructionToRobotMatrix();
  return t * construction * t.transpose();
}

Eigen::Vector3d CentreOfMassWalkFrame(const JointArray<double>& joints_rad) {
  return ToWalkFrameMm(CentreOfMassConstruction(ForwardBodies(joints_rad)));
}

double LowestSoleZMm(const BodyMotions& motions, const Eigen::Matrix3d& torso_rotation) {
  double lowest = std::numeric_limits<double>::infinity();
  for (Body foot : {Body::kLFoot, Body::kRFoot}) {
    const auto& spec = Spec(foot);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d offset(((corner & 1) ? 0.5 : -0.5) * spec.size_m.x(),
                                   ((corner & 2) ? 0.5 : -0.5) * spec.size_m.y(),
                                   ((corner & 4) ? 0.5 : -0.5) * spec.size_m.z());
      const Eigen::Vector3d p =
          torso_rotation * ToWalkFrameMm(motions[static_cast<size_t>(foot)] * (spec.centre_m + offset));
      lowest = std::min(lowest, p.z());
    }
  }
  return lowest;
}

}  // namespace agent::kinematics
