#include "agent/body_pose.h"

namespace agent {

namespace {

std::array<int, kNumBodies> MakeJointOfBody() {
  std::array<int, kNumBodies> joint_of{};
  joint_of.fill(-1);
  for (const JointSpec& j : NaoJoints()) joint_of[static_cast<size_t>(j.child)] = Index(j.joint);
  return joint_of;
}

// Rotation by `angle_rad` about the line through `anchor` along `axis` (zero-pose frame).
Eigen::Isometry3d AboutAnchor(const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis,
                              double angle_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(anchor);
  t.rotate(Eigen::AngleAxisd(angle_rad, axis.normalized()));
  t.translate(-anchor);
  return t;
}

}  // namespace

int JointOfBody(Body body) {
  static const auto joint_of = MakeJointOfBody();
  return joint_of[static_cast<size_t>(body)];
}

std::array<Eigen::Isometry3d, kNumBodies> BodyPoses(const Eigen::Isometry3d& torso_pose,
                                                    const JointArray<double>& joint_rad) {
  // motion[b] maps zero-pose torso coordinates of body b's points to the field frame. Bodies come
  // after their parents in Body order.
  std::array<Eigen::Isometry3d, kNumBodies> motion;
  std::array<Eigen::Isometry3d, kNumBodies> poses;
  const auto& bodies = NaoBodies();
  for (int i = 0; i < kNumBodies; ++i) {
    const BodySpec& spec = bodies[static_cast<size_t>(i)];
    const int joint = JointOfBody(static_cast<Body>(i));
    if (joint < 0) {
      motion[0] = torso_pose * Eigen::Translation3d(-spec.centre_m);
    } else {
      const JointSpec& j = NaoJoints()[static_cast<size_t>(joint)];
      motion[i] = motion[static_cast<size_t>(j.parent)] *
                  AboutAnchor(j.anchor_m, j.axis, joint_rad[static_cast<size_t>(joint)]);
    }
    poses[i] = motion[i] * Eigen::Translation3d(spec.centre_m);
  }
  return poses;
}

}  // namespace agent
