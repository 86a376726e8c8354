#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "agent/kinematics/body_model.h"
#include "agent/kinematics/leg_kinematics.h"
#include "agent/nao_model.h"
#include "core/random.h"

using agent::Joint;
using agent::kinematics::FootPose;
using agent::kinematics::Leg;
using agent::kinematics::LegAngles;
using agent::kinematics::LegGeometry;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const LegGeometry kRealNao{100.0, 100.0, 0.0, 102.75};

double Range(core::Rng& rng, double lo_deg, double hi_deg) { return rng.Uniform(lo_deg, hi_deg) * kDeg; }

// Random angles inside the model's ranges with the ankle below the hip (the walking workspace,
// where the knee-backward solution is the unique one).
LegAngles RandomAngles(core::Rng& rng, Leg leg) {
  const double s = agent::kinematics::SideSign(leg);
  LegAngles a;
  a.hip_yaw_pitch_rad = Range(rng, -60, 0);
  a.hip_roll_rad = s * Range(rng, -20, 40);
  a.hip_pitch_rad = Range(rng, -25, 70);
  a.knee_pitch_rad = Range(rng, -125, -3);
  a.foot_pitch_rad = Range(rng, -40, 70);
  a.foot_roll_rad = s * Range(rng, -40, 20);
  return a;
}

// The ankle point and foot orientation read off the whole-body FK built from nao_model.h.
FootPose ModelFoot(const agent::JointArray<double>& joints, Leg leg) {
  const auto bodies = agent::kinematics::ForwardBodies(joints);
  const Joint ankle = leg == Leg::kLeft ? Joint::kLFootPitch : Joint::kRFootPitch;
  const agent::Body foot = leg == Leg::kLeft ? agent::Body::kLFoot : agent::Body::kRFoot;
  FootPose pose;
  pose.position_mm = agent::kinematics::ToWalkFrameMm(
      bodies[static_cast<size_t>(foot)] * agent::Spec(ankle).anchor_m);
  pose.rotation = agent::kinematics::ToRobotRotation(bodies[static_cast<size_t>(foot)].rotation());
  return pose;
}

}  // namespace

TEST_CASE("the IK's hip yaw-pitch axes are the model's, turned into the robot frame", "[kinematics]") {
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const Joint j = leg == Leg::kLeft ? Joint::kLHipYawPitch : Joint::kRHipYawPitch;
    const Eigen::Vector3d model = agent::ConstructionToRobot(agent::Spec(j).axis).normalized();
    CHECK((model - agent::kinematics::HipYawPitchAxis(leg)).norm() < 1e-12);
  }
  const auto g = agent::kinematics::SimLegGeometry();
  CHECK(g.hip_separation_mm == Approx(110.0));
  CHECK(g.thigh_mm == Approx(120.0));
  CHECK(g.thigh_forward_mm == Approx(5.0));
  CHECK(g.tibia_mm == Approx(100.0));
}

TEST_CASE("leg IK round-trips through FK within 1e-9 m over random reachable poses", "[kinematics]") {
  core::Rng rng(core::DeriveSeed(42, "ik-round-trip"));
  for (const LegGeometry& g : {kRealNao, agent::kinematics::SimLegGeometry()}) {
    for (Leg leg : {Leg::kLeft, Leg::kRight}) {
      int tried = 0;
      for (int i = 0; i < 2000; ++i) {
        const LegAngles a = RandomAngles(rng, leg);
        const FootPose target = agent::kinematics::LegForward(g, leg, a);
        const auto solution = agent::kinematics::SolveLeg(g, leg, target, a.hip_yaw_pitch_rad);
        REQUIRE(solution.has_value());
        const FootPose back = agent::kinematics::LegForward(g, leg, solution->angles);
        // 1e-9 m = 1e-6 mm.
        REQUIRE((back.position_mm - target.position_mm).norm() < 1e-6);
        REQUIRE((back.rotation - target.rotation).norm() < 1e-9);
        CHECK(std::abs(solution->yaw_error_rad) < 1e-9);
        CHECK(solution->angles.knee_pitch_rad == Approx(a.knee_pitch_rad).margin(1e-9));
        CHECK(solution->angles.hip_pitch_rad == Approx(a.hip_pitch_rad).margin(1e-9));
        ++tried;
      }
      CHECK(tried == 2000);
    }
  }
}

TEST_CASE("unreachable ankle targets are reported and the clamped solver stretches the leg", "[kinematics]") {
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const double y = agent::kinematics::SideSign(leg) * 50.0;
    FootPose far;
    far.position_mm = Eigen::Vector3d(0, y, -210.0);  // reach is 202.75
    CHECK_FALSE(agent::kinematics::SolveLeg(kRealNao, leg, far, 0.0).has_value());
    FootPose near;
    near.position_mm = Eigen::Vector3d(0, y, -1.0);  // closer than |thigh - tibia| = 2.75
    CHECK_FALSE(agent::kinematics::SolveLeg(kRealNao, leg, near, 0.0).has_value());
    FootPose nan;
    nan.position_mm = Eigen::Vector3d(NAN, y, -150.0);
    CHECK_FALSE(agent::kinematics::SolveLeg(kRealNao, leg, nan, 0.0).has_value());
    const auto clamped = agent::kinematics::SolveLegClamped(kRealNao, leg, far, 0.0);
    CHECK(clamped.angles.knee_pitch_rad == Approx(0.0).margin(1e-9));
    const FootPose reached = agent::kinematics::LegForward(kRealNao, leg, clamped.angles);
    CHECK(reached.position_mm.z() == Approx(-202.75).margin(1e-6));
    FootPose edge;
    edge.position_mm = Eigen::Vector3d(0, y, -202.75);
    CHECK(agent::kinematics::SolveLeg(kRealNao, leg, edge, 0.0).has_value());
  }
}

TEST_CASE("the leg FK matches the whole-body FK built from the 2011 model", "[kinematics]") {
  core::Rng rng(core::DeriveSeed(7, "leg-vs-model"));
  const auto g = agent::kinematics::SimLegGeometry();
  for (int i = 0; i < 500; ++i) {
    agent::JointArray<double> joints{};
    for (Leg leg : {Leg::kLeft, Leg::kRight}) {
      agent::kinematics::WriteLeg(joints, leg, RandomAngles(rng, leg));
    }
    for (Leg leg : {Leg::kLeft, Leg::kRight}) {
      const FootPose mine = agent::kinematics::LegForward(g, leg, agent::kinematics::ReadLeg(joints, leg));
      const FootPose model = ModelFoot(joints, leg);
      // The model's axes are given to 4 digits (0.7071); normalised they are exact.
      REQUIRE((mine.position_mm - model.position_mm).norm() < 1e-9);
      REQUIRE((mine.rotation - model.rotation).norm() < 1e-12);
    }
  }
}

TEST_CASE("IK solutions written onto the SimSpark joints put the model's feet on target", "[kinematics]") {
  const auto g = agent::kinematics::SimLegGeometry();
  for (double yaw_pitch_deg : {0.0, -20.0}) {
    for (Leg leg : {Leg::kLeft, Leg::kRight}) {
      FootPose target;
      target.position_mm = Eigen::Vector3d(30.0, agent::kinematics::SideSign(leg) * 70.0, -190.0);
      const auto solution = agent::kinematics::SolveLeg(g, leg, target, yaw_pitch_deg * kDeg);
      REQUIRE(solution);
      agent::JointArray<double> joints{};
      agent::kinematics::WriteLeg(joints, leg, solution->angles);
      const FootPose model = ModelFoot(joints, leg);
      CHECK((model.position_mm - target.position_mm).norm() < 1e-9);
      // The sole stays flat (its normal is up) whatever the fixed yaw-pitch does to the yaw.
      CHECK((model.rotation.col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-9);
      // A bent, crouched leg: knee negative, hip pitch positive (thigh forward).
      CHECK(solution->angles.knee_pitch_rad < 0);
      CHECK(solution->angles.hip_pitch_rad > 0);
    }
  }
}

TEST_CASE("joint signs follow the model's axes by the right-hand rule", "[kinematics]") {
  const auto g = agent::kinematics::SimLegGeometry();
  const auto straight = [&](Leg leg) { return agent::kinematics::LegForward(g, leg, {}); };
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    LegAngles a;
    a.hip_pitch_rad = 0.3;  // thigh forward
    CHECK(agent::kinematics::LegForward(g, leg, a).position_mm.x() > straight(leg).position_mm.x() + 50);
    a = {};
    a.knee_pitch_rad = -0.5;  // shank backward
    CHECK(agent::kinematics::LegForward(g, leg, a).position_mm.x() < straight(leg).position_mm.x() - 30);
    a = {};
    a.hip_roll_rad = 0.2;  // toward +y (left) for both legs
    CHECK(agent::kinematics::LegForward(g, leg, a).position_mm.y() > straight(leg).position_mm.y() + 30);
    a = {};
    a.foot_pitch_rad = 0.3;  // toe up
    CHECK(agent::kinematics::LegForward(g, leg, a).rotation.col(0).z() > 0.25);
    a = {};
    a.hip_yaw_pitch_rad = -0.4;  // both toes out: left foot yaws left, right foot right
    const double toe_y = agent::kinematics::LegForward(g, leg, a).rotation.col(0).y();
    CHECK(toe_y * agent::kinematics::SideSign(leg) > 0.2);
  }
  // The same checks through the model FK: raj1 = -90 points the right arm down.
  agent::JointArray<double> joints{};
  joints[static_cast<size_t>(agent::Index(Joint::kRShoulderPitch))] = -90 * kDeg;
  const auto bodies = agent::kinematics::ForwardBodies(joints);
  const Eigen::Vector3d hand = bodies[static_cast<size_t>(agent::Body::kRLowerArm)] *
                               agent::Spec(agent::Body::kRLowerArm).centre_m;
  CHECK(hand.z() < 0.0);
}
