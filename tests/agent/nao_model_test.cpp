#include <catch2/catch.hpp>

#include "agent/nao_model.h"

using agent::Body;
using agent::Joint;

TEST_CASE("the 2011 Nao model matches the reference masses and geometry", "[agent][model]") {
  CHECK(agent::NaoTotalMassKg() == Approx(4.6071).margin(1e-9));
  // The sole is 0.385 m below the torso centre in the zero pose: foot centre z - half height.
  const auto& foot = agent::Spec(Body::kRFoot);
  CHECK(-(foot.centre_m.z() - foot.size_m.z() / 2) == Approx(agent::kTorsoAboveSoleZeroPoseM));
  // Zero-pose centre of mass: 0.307 m above the ground, 0.016 m forward of the torso centre.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (const auto& b : agent::NaoBodies()) com += b.mass_kg * b.centre_m;
  com /= agent::NaoTotalMassKg();
  CHECK(com.z() + agent::kTorsoAboveSoleZeroPoseM == Approx(0.307).margin(0.0015));
  CHECK(com.y() == Approx(0.016).margin(0.0015));
  CHECK(com.x() == Approx(0.0).margin(1e-12));
}

TEST_CASE("joints have the reference axes, anchors and asymmetric ranges", "[agent][model]") {
  CHECK(agent::Spec(Joint::kRHipYawPitch).axis.isApprox(Eigen::Vector3d(-0.7071, 0, 0.7071)));
  CHECK(agent::Spec(Joint::kLHipYawPitch).axis.isApprox(Eigen::Vector3d(-0.7071, 0, -0.7071)));
  CHECK(agent::Spec(Joint::kLKneePitch).anchor_m.isApprox(Eigen::Vector3d(-0.055, -0.005, -0.235)));
  CHECK(agent::kJointRangeDeg[agent::Index(Joint::kRHipRoll)].lo_deg == -45);
  CHECK(agent::kJointRangeDeg[agent::Index(Joint::kLHipRoll)].hi_deg == 45);
  CHECK(agent::kJointRangeDeg[agent::Index(Joint::kRShoulderYaw)].lo_deg == -95);
  CHECK(agent::kJointRangeDeg[agent::Index(Joint::kLArmYaw)].lo_deg == -90);
  for (int i = 0; i < agent::kNumJoints; ++i) {
    const auto& j = agent::NaoJoints()[static_cast<size_t>(i)];
    CHECK(agent::Index(j.joint) == i);
    CHECK(j.axis.norm() == Approx(1.0).margin(1e-4));
    // The child hangs off its parent: the child's own parent entry names the same body.
    CHECK(agent::Spec(j.child).parent == j.parent);
  }
}
