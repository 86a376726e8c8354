// Forward kinematics of the 2011 Nao (agent/body_pose.h): known poses computed by hand.
#include <catch2/catch.hpp>

#include <numbers>

#include "agent/body_pose.h"

namespace {

using agent::Body;
using agent::Joint;
constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Vector3d Centre(const std::array<Eigen::Isometry3d, agent::kNumBodies>& poses, Body b) {
  return poses[static_cast<size_t>(b)].translation();
}

}  // namespace

TEST_CASE("in the zero pose every body sits at its model centre, parallel to the torso") {
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.translate(Eigen::Vector3d(1.0, -2.0, 0.4));
  torso.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const auto poses = agent::BodyPoses(torso, agent::JointArray<double>{});
  for (int i = 0; i < agent::kNumBodies; ++i) {
    const auto& spec = agent::NaoBodies()[static_cast<size_t>(i)];
    CHECK((poses[i].translation() - torso * spec.centre_m).norm() < 1e-12);
    CHECK((poses[i].linear() - torso.linear()).norm() < 1e-12);
  }
}

TEST_CASE("bending a knee by -90 deg swings the shank and foot backward about the knee") {
  agent::JointArray<double> q{};
  q[agent::Index(Joint::kLKneePitch)] = -90 * kDeg;
  const auto poses = agent::BodyPoses(Eigen::Isometry3d::Identity(), q);
  // Knee anchor (-0.055, -0.005, -0.235), axis +x. The foot centre is 0.03 m forward of and
  // 0.135 m below the knee in the zero pose; turned -90 deg about +x it lies 0.135 m behind
  // (-y: the robot faces +y) and 0.03 m below the knee.
  const Eigen::Vector3d foot = Centre(poses, Body::kLFoot);
  CHECK(foot.x() == Approx(-0.055).margin(1e-12));
  CHECK(foot.y() == Approx(-0.005 - 0.135).margin(1e-12));
  CHECK(foot.z() == Approx(-0.235 - 0.03).margin(1e-12));
  // The foot turned with the shank: its forward axis (+y) now points down.
  const Eigen::Vector3d forward = poses[static_cast<size_t>(Body::kLFoot)].linear() * Eigen::Vector3d::UnitY();
  CHECK((forward - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  // The thigh and the other leg did not move.
  CHECK((Centre(poses, Body::kLThigh) - agent::Spec(Body::kLThigh).centre_m).norm() < 1e-12);
  CHECK((Centre(poses, Body::kRFoot) - agent::Spec(Body::kRFoot).centre_m).norm() < 1e-12);
}

TEST_CASE("a head yaw of 90 deg turns the head to face the robot's left") {
  agent::JointArray<double> q{};
  q[agent::Index(Joint::kHeadYaw)] = 90 * kDeg;
  const auto poses = agent::BodyPoses(Eigen::Isometry3d::Identity(), q);
  const Eigen::Vector3d facing = poses[static_cast<size_t>(Body::kHead)].linear() * Eigen::Vector3d::UnitY();
  // Construction frame: +y forward, +x right, so the left is -x.
  CHECK((facing - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);
  // The head centre is on the yaw axis: it does not move.
  CHECK((Centre(poses, Body::kHead) - agent::Spec(Body::kHead).centre_m).norm() < 1e-12);
}

TEST_CASE("every body but the torso has the hinge that moves it") {
  CHECK(agent::JointOfBody(Body::kTorso) == -1);
  for (int i = 1; i < agent::kNumBodies; ++i) {
    const int j = agent::JointOfBody(static_cast<Body>(i));
    REQUIRE(j >= 0);
    CHECK(static_cast<int>(agent::NaoJoints()[static_cast<size_t>(j)].child) == i);
  }
}
