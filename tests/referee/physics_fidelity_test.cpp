// Physics facts in both profiles and the fidelity suite (DESIGN 4): fast against faithful,
// same seeds, same scenarios.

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

using test_support::Steps;
constexpr auto kProfiles = test_support::kBothProfiles;
constexpr uint64_t kSeed = 11;

void ControlAll(World& world, const std::vector<referee::RobotId>& ids,
                const agent::JointArray<double>& target) {
  for (const auto id : ids)
    world.SetJointVelocities(id, bench::PControl(target, world.Readings(id).joint_rad));
}

struct StandResult {
  double settled_z = 0;
  double max_deviation_m = 0;
  double final_z = 0;
  double min_uprightness = 1;
};

// Held in the stand pose for `seconds`; settled height taken at 2 s.
StandResult Stand(PhysicsProfileKind profile, double seconds, double start_z) {
  World world(referee::Field2011(), profile, kSeed);
  const auto id =
      world.AddRobot(agent::Side::kLeft, 1, RobotPose{Eigen::Vector3d(0, 0, start_z), 0.0});
  StandResult r;
  for (int s = 0; s < Steps(seconds); ++s) {
    ControlAll(world, {id}, bench::StandPose());
    world.Step();
    const auto& readings = world.Readings(id);
    const double z = readings.torso_pose.translation().z();
    if (s + 1 == Steps(2.0)) r.settled_z = z;
    if (s + 1 > Steps(2.0))
      r.max_deviation_m = std::max(r.max_deviation_m, std::abs(z - r.settled_z));
    r.min_uprightness = std::min(r.min_uprightness, referee::TorsoUprightness(readings));
    r.final_z = z;
  }
  return r;
}

}  // namespace

TEST_CASE("a robot held in the stand pose stays upright 60 s within 1 cm of its settled height",
          "[physics][fidelity]") {
  std::array<StandResult, 2> results;
  for (size_t p = 0; p < 2; ++p) {
    results[p] = Stand(kProfiles[p], 60.0, RobotPose::kBeamTorsoHeightM);
    CAPTURE(referee::ProfileName(kProfiles[p]), results[p].settled_z, results[p].max_deviation_m);
    CHECK(results[p].max_deviation_m < 0.01);
    CHECK(results[p].min_uprightness > 0.95);
    // Crouched by 0.35 rad: below the zero-pose 0.385 m, well above fallen.
    CHECK(results[p].settled_z < 0.385);
    CHECK(results[p].settled_z > 0.34);
  }
  // Fidelity: fast's torso height within 1 cm of faithful's.
  CHECK(std::abs(results[0].final_z - results[1].final_z) < 0.01);
}

TEST_CASE("fidelity: a robot dropped from 0.1 m rests at the same torso height",
          "[physics][fidelity]") {
  // Sole 0.1 m above the ground at the start (torso 0.385 m above the sole in the zero pose).
  const double start_z = 0.385 + 0.1;
  std::array<StandResult, 2> results;
  for (size_t p = 0; p < 2; ++p) {
    results[p] = Stand(kProfiles[p], 4.0, start_z);
    CAPTURE(referee::ProfileName(kProfiles[p]), results[p].final_z, results[p].min_uprightness);
    CHECK(results[p].final_z > 0.30);  // landed and still standing
    CHECK(results[p].final_z < 0.39);
  }
  CAPTURE(results[0].final_z, results[1].final_z);
  CHECK(std::abs(results[0].final_z - results[1].final_z) < 0.02);
}

TEST_CASE("fidelity: the ball rolls as far after the same impulse", "[physics][fidelity]") {
  std::array<double, 2> distance{};
  for (size_t p = 0; p < 2; ++p) {
    World world(referee::Field2011(), kProfiles[p], kSeed);
    for (int s = 0; s < Steps(0.5); ++s) world.Step();  // settle on the ground
    const Eigen::Vector3d start = world.Ball().position_m;
    world.AddBallImpulse(Eigen::Vector3d(0.026 * 2.0, 0.026 * 0.5, 0));  // 2.06 m/s
    for (int s = 0; s < Steps(20.0); ++s) world.Step();
    const auto ball = world.Ball();
    distance[p] = (ball.position_m - start).head<2>().norm();
    CAPTURE(referee::ProfileName(kProfiles[p]), distance[p]);
    CHECK(ball.velocity_m_s.norm() < 0.05);  // came to rest (rolling friction + drag)
    CHECK(distance[p] > 0.5);
    CHECK(ball.position_m.z() == Approx(world.field().ball_radius_m).margin(0.003));
  }
  CHECK(distance[1] == Approx(distance[0]).epsilon(0.10));
}

TEST_CASE("fidelity: a robot pushed into a standing one moves it as far", "[physics][fidelity]") {
  // Robot b stands at the centre facing +x; robot a stands 0.3 m behind it and is pushed with
  // 15 N toward +x from t = 1 s. The struck robot's torso displacement over the 1 s after the
  // first robot-robot contact is compared.
  std::array<double, 2> displacement{};
  for (size_t p = 0; p < 2; ++p) {
    World world(referee::Field2011(), kProfiles[p], kSeed);
    const auto b = world.AddRobot(agent::Side::kLeft, 1, RobotPose{Eigen::Vector3d(0, 0, 0.4), 0});
    const auto a =
        world.AddRobot(agent::Side::kLeft, 2, RobotPose{Eigen::Vector3d(-0.3, 0, 0.4), 0});
    double contact_t = -1;
    Eigen::Vector3d b_start = Eigen::Vector3d::Zero();
    for (int s = 0; s < Steps(4.0); ++s) {
      ControlAll(world, {a, b}, bench::StandPose());
      if (s == Steps(1.0)) world.SetExternalForce(a, Eigen::Vector3d(15, 0, 0));
      world.Step();
      if (contact_t < 0 && !world.RobotContacts().empty()) {
        contact_t = world.time_s();
        b_start = world.Readings(b).torso_pose.translation();
      }
      if (contact_t > 0 && world.time_s() >= contact_t + 1.0 - 1e-9) break;
    }
    REQUIRE(contact_t > 0);
    displacement[p] = (world.Readings(b).torso_pose.translation() - b_start).head<2>().norm();
    CAPTURE(referee::ProfileName(kProfiles[p]), contact_t, displacement[p]);
    CHECK(displacement[p] > 0.02);  // the push does move the struck robot
  }
  CHECK(displacement[1] == Approx(displacement[0]).epsilon(0.25));
}

TEST_CASE("stepping in place: both profiles stay up and track the joint targets",
          "[physics][fidelity]") {
  for (const auto profile : kProfiles) {
    const auto result = bench::RunScenario(bench::Scenario::kS1W, profile, 10.0, kSeed);
    CAPTURE(referee::ProfileName(profile), result.failure);
    CHECK_FALSE(result.failed);
    CHECK(result.standing == 1);
  }
}

TEST_CASE("a robot pushed over falls and lies on the ground without a physics failure",
          "[physics]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile, kSeed);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    for (int s = 0; s < Steps(6.0); ++s) {
      ControlAll(world, {id}, bench::StandPose());
      world.SetExternalForce(id, s >= Steps(1.0) && s < Steps(1.5) ? Eigen::Vector3d(40, 10, 0)
                                                                   : Eigen::Vector3d::Zero());
      world.Step();  // throws on a physics failure
    }
    const auto& r = world.Readings(id);
    CAPTURE(referee::ProfileName(profile), r.torso_pose.translation());
    CHECK(r.torso_pose.translation().z() < 0.2);   // on the ground
    CHECK(r.torso_pose.translation().z() > 0.03);  // not through it
    CHECK_FALSE(bench::IsStanding(r));
  }
}

TEST_CASE("in the zero pose the torso centre rests 0.385 m above the ground", "[physics]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile, kSeed);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    for (int s = 0; s < Steps(2.0); ++s) {
      ControlAll(world, {id}, agent::JointArray<double>{});
      world.Step();
    }
    const double z = world.Readings(id).torso_pose.translation().z();
    CAPTURE(referee::ProfileName(profile), z);
    CHECK(z == Approx(0.385).margin(0.003));  // sole depth 0.385 m (simspark-2011.md 1.2)
  }
}

TEST_CASE("the ball bounces off a goal post and stops at the boundary wall", "[physics]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile, kSeed);
    const auto& f = world.field();
    // At the right goal's post (y = +1.07), from the field side: the post reflects it.
    world.SetBall(Eigen::Vector3d(f.half_length_m() - 0.5, f.goal_width_m / 2 + 0.02, 0.3),
                  Eigen::Vector3d(4.0, 0, 0));
    bool reflected = false;
    for (int s = 0; s < Steps(1.0) && !reflected; ++s) {
      world.Step();
      reflected = world.Ball().velocity_m_s.x() < -0.5;
    }
    CAPTURE(referee::ProfileName(profile), world.Ball().position_m);
    CHECK(reflected);
    CHECK(world.Ball().position_m.x() < f.half_length_m() + 0.1);
    // Far beyond the touch line, the side wall (inner face y = 17.0) keeps it in.
    world.SetBall(Eigen::Vector3d(0, f.side_wall_y_m - 2.0, 0.042), Eigen::Vector3d(0, 6.0, 0));
    double max_y = 0;
    for (int s = 0; s < Steps(3.0); ++s) {
      world.Step();
      max_y = std::max(max_y, world.Ball().position_m.y());
    }
    CHECK(max_y < f.side_wall_y_m - 0.5 + 0.01);
    CHECK(max_y > f.side_wall_y_m - 0.5 - 0.05);
  }
}
