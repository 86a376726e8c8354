#include <catch2/catch.hpp>

#include <cmath>

#include "agent/kinematics/body_model.h"
#include "agent/walk/walk_engine.h"
#include "tests/agent/walk_test_params.h"

using agent::walk::Sensed;
using agent::walk::StepSize;
using agent::walk::WalkState;

namespace {

Sensed Upright(const agent::JointArray<double>& joints) {
  Sensed s;
  s.joint_rad = joints;
  s.accel_m_s2 = Eigen::Vector3d(0, 0, 9.81);
  return s;
}

}  // namespace

TEST_CASE("the walk engine is a pure function of its inputs", "[walk][engine]") {
  const auto p = walk_test::PosT0();
  WalkState s = agent::walk::InitialWalkState();
  const Sensed in = Upright(agent::walk::StandPosture(p));
  for (int i = 0; i < 7; ++i) s = agent::walk::StepWalk(p, s, {60, 20, 0.2}, in, 0.02).next;
  const auto a = agent::walk::StepWalk(p, s, {60, 20, 0.2}, in, 0.02);
  const auto b = agent::walk::StepWalk(p, s, {60, 20, 0.2}, in, 0.02);
  CHECK(a.joint_targets_rad == b.joint_targets_rad);
  CHECK(a.next.phase == b.next.phase);
  CHECK(a.next.step == b.next.step);
}

TEST_CASE("with perfect tracking the walk runs without slowing down", "[walk][engine]") {
  for (const auto& p : {walk_test::Initial(), walk_test::PosT0()}) {
    WalkState s = agent::walk::InitialWalkState();
    agent::JointArray<double> joints = agent::walk::StandPosture(p);
    int switches = 0;
    double min_factor = 1.0;
    for (int i = 0; i < 500; ++i) {
      // The robot is where the previous cycle's targets asked (one cycle of delay).
      const auto out = agent::walk::StepWalk(p, s, {p.max_step_x_mm, 0, 0}, Upright(joints), 0.02);
      for (double v : out.joint_targets_rad) REQUIRE(std::isfinite(v));
      switches += out.support_switched;
      if (i > 50) min_factor = std::min(min_factor, out.slow_down_factor);
      joints = out.joint_targets_rad;
      s = out.next;
    }
    CHECK(switches > 20);
    // Sensed = expected one cycle late = the released 0.02 s delay: the only error left is
    // the COM feedback's offset of the commanded feet, well under err_norm for these sets.
    CHECK(min_factor == Approx(1.0));
    CHECK(s.step.x_mm == Approx(p.max_step_x_mm).epsilon(0.02));
  }
}

TEST_CASE("a large COM error slows the steps toward walking in place", "[walk][engine]") {
  const auto p = walk_test::Initial();
  WalkState s = agent::walk::InitialWalkState();
  agent::JointArray<double> joints = agent::walk::StandPosture(p);
  double factor = 1.0;
  for (int i = 0; i < 300; ++i) {
    Sensed in = Upright(joints);
    if (i > 100) in.accel_m_s2 = Eigen::Vector3d(0, 9.81 * std::sin(0.3), 9.81 * std::cos(0.3));  // leaning
    const auto out = agent::walk::StepWalk(p, s, {50, 0, 0}, in, 0.02);
    factor = out.slow_down_factor;
    joints = out.joint_targets_rad;
    s = out.next;
  }
  CHECK(factor < 0.1);
  CHECK(std::abs(s.step.x_mm) < 10.0);
}

TEST_CASE("the expected COM is taken com_delay_s back, interpolated", "[walk][engine]") {
  WalkState s;
  for (int i = 0; i < 10; ++i) {
    s.expected_com_mm[static_cast<size_t>(s.expected_next)] = Eigen::Vector3d(i, 0, 0);
    s.expected_next = (s.expected_next + 1) % agent::walk::kComHistory;
    s.expected_count++;
  }
  CHECK(agent::walk::DelayedExpectedCom(s, 0).x() == 9.0);
  CHECK(agent::walk::DelayedExpectedCom(s, 1).x() == 8.0);  // 0.02 s at 20 ms
  CHECK(agent::walk::DelayedExpectedCom(s, 4).x() == 5.0);  // the paper's ~0.08 s
  CHECK(agent::walk::DelayedExpectedCom(s, 2.5).x() == Approx(6.5));
  CHECK(agent::walk::DelayedExpectedCom(s, 30).x() == 0.0);  // oldest available
}

TEST_CASE("the engine's COM model uses the simulated Nao's masses", "[walk][engine]") {
  // Zero pose: 16 mm forward of the torso centre, the torso centre 10 mm ahead of the hips
  // and 115 mm above them (agent/nao_model.h).
  const Eigen::Vector3d com = agent::kinematics::CentreOfMassWalkFrame({});
  CHECK(com.x() == Approx(26.0).margin(1.5));
  CHECK(com.y() == Approx(0.0).margin(1e-9));
  CHECK(com.z() == Approx(307.0 - 385.0 + 115.0).margin(1.5));
}

TEST_CASE("the stand posture puts the feet where the parameters say", "[walk][engine]") {
  const auto p = walk_test::Initial();
  const auto joints = agent::walk::StandPosture(p);
  const auto g = agent::walk::IkGeometry(p);
  const auto left = agent::kinematics::LegForward(g, agent::kinematics::Leg::kLeft,
                                                  agent::kinematics::ReadLeg(joints, agent::kinematics::Leg::kLeft));
  CHECK(left.position_mm.x() == Approx(p.x_offset_mm));
  CHECK(left.position_mm.y() == Approx(0.5 * p.foot_separation_mm));
  CHECK(left.position_mm.z() == Approx(-p.torso_height_mm));
}
