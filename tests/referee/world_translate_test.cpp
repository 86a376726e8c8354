// World::TranslateRobot, SimSpark's referee move: every body moves by the same translation, the
// orientation and the joints are kept (a fallen robot stays fallen), velocities are zeroed.

#include <catch2/catch.hpp>
#include <cmath>

#include "agent/nao_model.h"
#include "referee/physics_bench.h"
#include "referee/world.h"

using referee::PhysicsProfileKind;
using referee::RobotPose;
using referee::World;
namespace bench = referee::bench;

namespace {

void Hold(World& world, referee::RobotId id, int steps) {
  const agent::JointArray<double> stand = bench::StandPose(0.3);
  for (int s = 0; s < steps; ++s) {
    world.SetJointVelocities(id, bench::PControl(stand, world.Readings(id).joint_rad));
    world.Step();
  }
}

}  // namespace

TEST_CASE("TranslateRobot moves every body rigidly and zeroes velocities", "[world]") {
  for (const auto profile : {PhysicsProfileKind::kFaithful, PhysicsProfileKind::kFast}) {
    World world(referee::Field2011(), profile, 7);
    RobotPose pose;
    pose.torso_position_m = {1.0, 2.0, RobotPose::kBeamTorsoHeightM};
    const referee::RobotId id = world.AddRobot(agent::Side::kLeft, 1, pose);
    // Pushed over: the torso ends up tilted (MoveRobot would upright it, a translation keeps it).
    world.SetExternalForce(id, {0.0, 40.0, 0.0});
    Hold(world, id, 25);
    world.SetExternalForce(id, Eigen::Vector3d::Zero());
    Hold(world, id, 100);
    const referee::RobotReadings before = world.Readings(id);
    REQUIRE(before.torso_pose.linear().col(2).z() < 0.9);

    // Lifted 1 m into the air and moved aside.
    const Eigen::Vector3d shift(-0.7, -1.5, 1.0);
    world.TranslateRobot(id, shift);
    const referee::RobotReadings after = world.Readings(id);
    CHECK((after.torso_pose.translation() - (before.torso_pose.translation() + shift)).norm() <
          1e-9);
    CHECK((after.torso_pose.linear() - before.torso_pose.linear()).norm() < 1e-9);
    for (size_t p = 0; p < before.part_positions_m.size(); ++p)
      CHECK((after.part_positions_m[p] - (before.part_positions_m[p] + shift)).norm() < 1e-9);
    for (size_t j = 0; j < before.joint_rad.size(); ++j)
      CHECK(after.joint_rad[j] == Approx(before.joint_rad[j]).margin(1e-9));

    // Falling freely for 10 steps, then translated again: the next step starts from rest (moves
    // about g dt^2 / 2 = 2 mm), not at the ~2 m/s the fall had reached (4 cm a step).
    Hold(world, id, 10);
    const Eigen::Vector3d z0 = world.Readings(id).torso_pose.translation();
    Hold(world, id, 1);
    const double falling_step_m = (world.Readings(id).torso_pose.translation() - z0).norm();
    REQUIRE(falling_step_m > 0.02);
    world.TranslateRobot(id, Eigen::Vector3d(0.0, 0.0, 0.2));
    const Eigen::Vector3d z1 = world.Readings(id).torso_pose.translation();
    Hold(world, id, 1);
    const double rest_step_m = (world.Readings(id).torso_pose.translation() - z1).norm();
    CHECK(rest_step_m < 0.2 * falling_step_m);
  }
}
