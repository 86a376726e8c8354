#include <catch2/catch.hpp>

#include "agent/fall.h"
#include "agent/getup.h"
#include "agent/nao_model.h"

using agent::FallState;

namespace {

// A percept whose accelerometer reads `robot` (robot frame: x forward, y left, z up), given
// to the detector in SimSpark's torso frame (x right, y forward, z up).
agent::Percept Reading(const Eigen::Vector3d& robot) {
  agent::Percept p;
  p.accel_m_s2 = Eigen::Vector3d(-robot.y(), robot.x(), robot.z());
  REQUIRE((agent::ConstructionToRobot(p.accel_m_s2) - robot).norm() < 1e-12);
  return p;
}

FallState Settle(const agent::FallParams& params, agent::FallDetector& d, const Eigen::Vector3d& robot, int cycles) {
  for (int i = 0; i < cycles; ++i) d = agent::UpdateFallDetector(params, d, Reading(robot));
  return d.state;
}

}  // namespace

TEST_CASE("falls are classified from the accelerometer", "[fall]") {
  const agent::FallParams params;
  const double g = 9.81;
  struct Case {
    Eigen::Vector3d up_in_torso;
    FallState expected;
  };
  for (const auto& c : {Case{{0, 0, g}, FallState::kUpright}, Case{{g, 0, 0}, FallState::kOnBack},
                        Case{{-g, 0, 0}, FallState::kOnFront}, Case{{0, g, 0}, FallState::kOnRight},
                        Case{{0, -g, 0}, FallState::kOnLeft},
                        Case{{g * 0.3, 0, g * 0.95}, FallState::kUpright}}) {
    agent::FallDetector d;
    CHECK(Settle(params, d, c.up_in_torso, 40) == c.expected);
  }
}

TEST_CASE("the fall detector ignores spikes and brief leans, and recovers with hysteresis", "[fall]") {
  const agent::FallParams params;
  agent::FallDetector d;
  Settle(params, d, {0, 0, 9.81}, 10);
  // A contact spike and a NaN reading do nothing.
  d = agent::UpdateFallDetector(params, d, Reading({0, 200, 0}));
  agent::Percept nan;
  nan.accel_m_s2 = Eigen::Vector3d(NAN, 0, 0);
  d = agent::UpdateFallDetector(params, d, nan);
  CHECK(d.state == FallState::kUpright);
  // One cycle lying down is not a fall (low-passed)...
  d = agent::UpdateFallDetector(params, d, Reading({-9.81, 0, 0}));
  CHECK(d.state == FallState::kUpright);
  // ...twenty are.
  CHECK(Settle(params, d, {-9.81, 0, 0}, 20) == FallState::kOnFront);
  // Half way up (45 deg) is still fallen; upright again only near vertical.
  CHECK(Settle(params, d, {-6.0, 0, 6.0}, 60) == FallState::kOnFront);
  CHECK(Settle(params, d, {-1.0, 0, 9.7}, 60) == FallState::kUpright);
}

TEST_CASE("the rest check reads the gyro", "[fall]") {
  agent::Percept p;
  p.gyro_deg_s = Eigen::Vector3d(5, -10, 2);
  CHECK(agent::IsStill({}, p));
  p.gyro_deg_s.y() = -80;
  CHECK_FALSE(agent::IsStill({}, p));
}

TEST_CASE("get-up keyframes stay inside the joint ranges and the player interpolates", "[fall][getup]") {
  for (const agent::GetupMotion* m : {&agent::FrontGetup(), &agent::BackGetup(), &agent::FallenHold()}) {
    REQUIRE_FALSE(m->frames.empty());
    for (const auto& f : m->frames) {
      CHECK(f.duration_s > 0);
      for (int i = 0; i < agent::kNumJoints; ++i) {
        const auto& r = agent::kJointRangeDeg[static_cast<size_t>(i)];
        CHECK(f.angle_deg[static_cast<size_t>(i)] >= r.lo_deg);
        CHECK(f.angle_deg[static_cast<size_t>(i)] <= r.hi_deg);
      }
    }
  }
  // Two frames: 0.1 s to A, 0.2 s to B.
  agent::GetupMotion m{"test", {}};
  agent::JointArray<double> a{}, b{};
  a[0] = 10;
  b[0] = 30;
  m.frames = {{0.1, a}, {0.2, b}};
  auto s = agent::StartMotion({});
  const double rad = std::numbers::pi / 180.0;
  auto out = agent::AdvanceMotion(m, s, 0.05);
  CHECK(out.target_rad[0] == Approx(5 * rad));
  out = agent::AdvanceMotion(m, out.next, 0.05);
  CHECK(out.target_rad[0] == Approx(10 * rad));
  out = agent::AdvanceMotion(m, out.next, 0.1);
  CHECK(out.target_rad[0] == Approx(20 * rad));
  CHECK_FALSE(out.next.done);
  out = agent::AdvanceMotion(m, out.next, 0.2);
  CHECK(out.next.done);
  CHECK(out.target_rad[0] == Approx(30 * rad));
  out = agent::AdvanceMotion(m, out.next, 0.02);
  CHECK(out.target_rad[0] == Approx(30 * rad));
  CHECK(agent::MotionDuration(m) == Approx(0.3));
}
