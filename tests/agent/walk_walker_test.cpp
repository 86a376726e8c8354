#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "agent/walker.h"
#include "tests/agent/walk_test_params.h"

using agent::WalkerMode;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// An ideal robot for the agent loop: joints move at the commanded velocities, clamped to their
// ranges, one cycle after the command (DESIGN 3); the accelerometer reads `up`.
struct IdealRobot {
  agent::JointArray<double> angle_rad{};
  agent::JointArray<double> pending{};
  Eigen::Vector3d up_robot = Eigen::Vector3d(0, 0, 9.81);

  agent::Percept Sense(double time_s) const {
    agent::Percept p;
    p.time_s = time_s;
    for (size_t i = 0; i < angle_rad.size(); ++i) p.joint_deg[i] = angle_rad[i] * kRadToDeg;
    p.accel_m_s2 = Eigen::Vector3d(-up_robot.y(), up_robot.x(), up_robot.z());
    return p;
  }
  void Step(const agent::Action& action) {
    for (size_t i = 0; i < angle_rad.size(); ++i) {
      const auto& r = agent::kJointRangeDeg[i];
      angle_rad[i] = std::clamp(angle_rad[i] + pending[i] * 0.02, r.lo_deg / kRadToDeg, r.hi_deg / kRadToDeg);
    }
    pending = action.joint_velocity_rad_s;
  }
};

void Run(agent::Walker& walker, IdealRobot& robot, double& time, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds / 0.02 + 0.5); ++i) {
    const agent::Action a = walker.Think(robot.Sense(time));
    for (double v : a.joint_velocity_rad_s) {
      REQUIRE(std::isfinite(v));
      REQUIRE(std::abs(v) <= agent::kMaxJointSpeedRadS);
    }
    REQUIRE_FALSE(a.beam.has_value());
    robot.Step(a);
    time += 0.02;
  }
}

}  // namespace

TEST_CASE("the walker stands, walks on a command and stands again", "[walk][walker]") {
  for (const auto& params : {walk_test::Initial(), walk_test::PosT0()}) {
    agent::Walker walker(params);
    IdealRobot robot;
    double time = 0;
    Run(walker, robot, time, 1.0);
    CHECK(walker.status().mode == WalkerMode::kStanding);
    // The robot reaches the stand posture.
    const auto stand = agent::walk::StandPosture(params);
    const int knee = agent::Index(agent::Joint::kLKneePitch);
    CHECK(robot.angle_rad[static_cast<size_t>(knee)] == Approx(stand[static_cast<size_t>(knee)]).margin(1e-3));

    walker.SetCommand({40, -20, 10});
    Run(walker, robot, time, 4.0);
    CHECK(walker.status().mode == WalkerMode::kWalking);
    CHECK(walker.status().step.x_mm == Approx(40).margin(2.0));
    CHECK(walker.status().step.y_mm == Approx(-20).margin(2.0));
    CHECK(walker.status().step.turn_rad == Approx(10 * std::numbers::pi / 180).margin(0.02));

    // A zero command walks in place for 0.5 s, then stands.
    walker.SetCommand({});
    Run(walker, robot, time, 0.3);
    CHECK(walker.status().mode == WalkerMode::kWalking);
    Run(walker, robot, time, 0.4);
    CHECK(walker.status().mode == WalkerMode::kStanding);

    walker.SetCommand({30, 0, 0});
    Run(walker, robot, time, 0.5);
    CHECK(walker.status().mode == WalkerMode::kWalking);
    walker.Stand();
    Run(walker, robot, time, 0.1);
    CHECK(walker.status().mode == WalkerMode::kStanding);
    CHECK(walker.status().falls == 0);
  }
}

TEST_CASE("the walker detects a fall and plays the matching get-up", "[walk][walker][fall]") {
  struct Case {
    Eigen::Vector3d up;
    const agent::GetupMotion* motion;
  };
  for (const auto& c : {Case{{-9.81, 0, 0}, &agent::FrontGetup()}, Case{{9.81, 0, 0}, &agent::BackGetup()},
                        Case{{0, 9.81, 0}, &agent::BackGetup()}}) {
    agent::Walker walker(walk_test::Initial());
    IdealRobot robot;
    double time = 0;
    walker.SetCommand({50, 0, 0});
    Run(walker, robot, time, 1.0);
    robot.up_robot = c.up;
    Run(walker, robot, time, 0.6);
    CHECK(walker.status().mode == WalkerMode::kFallen);
    CHECK(walker.status().falls == 1);
    Run(walker, robot, time, 0.4);
    REQUIRE(walker.status().mode == WalkerMode::kGettingUp);
    // The robot is moved through the motion; pretend it got up.
    robot.up_robot = Eigen::Vector3d(0, 0, 9.81);
    // Play until the motion ends; its last targets are the last keyframe.
    int cycles = 0;
    while (walker.status().mode == WalkerMode::kGettingUp && cycles < 500) {
      Run(walker, robot, time, 0.02);
      ++cycles;
    }
    CHECK(cycles * 0.02 < agent::MotionDuration(*c.motion));
    CHECK(walker.status().mode == WalkerMode::kSettling);
    const auto& last = c.motion->frames.back().angle_deg;
    for (int i = 0; i < agent::kNumJoints; ++i) {
      CHECK(walker.status().joint_targets_rad[static_cast<size_t>(i)] * kRadToDeg ==
            Approx(last[static_cast<size_t>(i)]).margin(1.0));
    }
    Run(walker, robot, time, 1.2);
    CHECK(walker.status().mode != WalkerMode::kFallen);
    Run(walker, robot, time, 1.0);
    // Upright and still: standing, then walking on the command it still holds.
    CHECK(walker.status().mode == WalkerMode::kWalking);
    CHECK(walker.status().falls == 1);
  }
}

TEST_CASE("a target command walks straight at the target and slows near it", "[walk][walker]") {
  const auto p = walk_test::Initial();
  agent::TargetCommand target;
  target.x_m = 2.0;
  target.y_m = 2.0;
  auto step = agent::StepTowardTarget(p, target);
  const auto v = agent::walk::NominalVelocity(p, step);
  CHECK(std::atan2(v.y_mm, v.x_mm) == Approx(std::numbers::pi / 4));
  CHECK(step.turn_rad == 0.0);
  target.x_m = 0.25;
  target.y_m = 0.0;
  const auto near = agent::StepTowardTarget(p, target);
  CHECK(near.x_mm == Approx(0.5 * p.max_step_x_mm));
  target.x_m = 0.01;
  target.heading_deg = 90.0;
  const auto there = agent::StepTowardTarget(p, target);
  CHECK(there.x_mm == 0.0);
  CHECK(there.turn_rad > 0.0);
  CHECK(there.turn_rad <= p.max_step_turn_rad);
}

TEST_CASE("the walker rejects parameter sets that fail validation", "[walk][walker]") {
  auto p = walk_test::Initial();
  p.com_error_max_mm = p.com_error_normal_mm;
  CHECK_THROWS_WITH(agent::Walker(p), Catch::Contains("com_error_max_mm"));
}
