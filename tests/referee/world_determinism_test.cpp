// Determinism: the same scenario twice gives the same state hash, step for step.

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "referee/physics_bench.h"
#include "referee/world.h"
#include "tests/support/world_test_support.h"

using referee::PhysicsProfileKind;
using referee::RobotPose;
using referee::World;
namespace bench = referee::bench;

namespace {

// 18 robots: 14 spread and stepping in place, four starting 0.35 m from the ball (arms forward,
// not overlapping) pushed 15 N onto it, and the ball
// kicked into the pile at t = 0.5 s.
uint64_t MixedScenarioHash(PhysicsProfileKind profile, double seconds, uint64_t seed) {
  World world(referee::Field2011(), profile, seed);
  std::vector<RobotPose> poses = bench::SpreadPoses(world.field());
  const std::array<size_t, 4> pile = {4, 7, 13, 16};
  for (size_t k = 0; k < pile.size(); ++k) {
    const double a = static_cast<double>(k) * std::numbers::pi / 2;
    poses[pile[k]] = RobotPose{Eigen::Vector3d(0.35 * std::cos(a), 0.35 * std::sin(a), 0.4),
                               a + std::numbers::pi};
  }
  std::vector<referee::RobotId> ids;
  for (size_t i = 0; i < poses.size(); ++i) {
    ids.push_back(world.AddRobot(i < 9 ? agent::Side::kLeft : agent::Side::kRight,
                                 static_cast<int>(i % 9) + 1, poses[i]));
  }
  for (size_t k = 0; k < pile.size(); ++k) {
    const Eigen::Vector3d p = poses[pile[k]].torso_position_m;
    world.SetExternalForce(ids[pile[k]], -15.0 * Eigen::Vector3d(p.x(), p.y(), 0).normalized());
  }
  const int steps = test_support::Steps(seconds);
  for (int s = 0; s < steps; ++s) {
    if (s == 25) world.SetBall(world.Ball().position_m, Eigen::Vector3d(0.8, 0.5, 0));
    for (size_t i = 0; i < ids.size(); ++i) {
      const bool in_pile = std::find(pile.begin(), pile.end(), i) != pile.end();
      const auto target = in_pile ? bench::StandPose() : bench::SteppingPose(world.time_s());
      world.SetJointVelocities(ids[i], bench::PControl(target, world.Readings(ids[i]).joint_rad));
    }
    world.Step();
  }
  return world.StateHash();
}

}  // namespace

TEST_CASE("determinism: 18 robots stepping, a pile and a moving ball, 4 s, twice",
          "[world][determinism]") {
  for (const auto profile : {PhysicsProfileKind::kFast, PhysicsProfileKind::kFaithful}) {
    CAPTURE(referee::ProfileName(profile));
    const uint64_t first = MixedScenarioHash(profile, 4.0, 5);
    const uint64_t second = MixedScenarioHash(profile, 4.0, 5);
    CHECK(first == second);
  }
}

TEST_CASE("determinism: the same scenario, 30 s, twice", "[world][determinism][.slow]") {
  for (const auto profile : {PhysicsProfileKind::kFast, PhysicsProfileKind::kFaithful}) {
    CAPTURE(referee::ProfileName(profile));
    CHECK(MixedScenarioHash(profile, 30.0, 5) == MixedScenarioHash(profile, 30.0, 5));
  }
}

TEST_CASE("determinism: bench scenarios repeat their state hash", "[world][determinism]") {
  const auto a = bench::RunScenario(bench::Scenario::kS18W, PhysicsProfileKind::kFast, 2.0, 3);
  const auto b = bench::RunScenario(bench::Scenario::kS18W, PhysicsProfileKind::kFast, 2.0, 3);
  CHECK(a.state_hash == b.state_hash);
  CHECK_FALSE(a.failed);
}
