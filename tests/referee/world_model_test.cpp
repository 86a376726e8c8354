// The ODE world: model values reach ODE, joint conventions, readings, beam, ball, failures.

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "agent/nao_model.h"
#include "core/error.h"
#include "referee/physics_bench.h"
#include "referee/world.h"
#include "tests/support/world_test_support.h"

using agent::Body;
using agent::Joint;
using referee::PhysicsProfileKind;
using referee::RobotPose;
using referee::World;
namespace bench = referee::bench;

namespace {

constexpr auto kProfiles = test_support::kBothProfiles;

void HoldPose(World& world, referee::RobotId id, const agent::JointArray<double>& target,
              double seconds) {
  for (int s = 0; s < test_support::Steps(seconds); ++s) {
    world.SetJointVelocities(id, bench::PControl(target, world.Readings(id).joint_rad));
    world.Step();
  }
}

// A pose that moves every joint away from 0, inside every range.
agent::JointArray<double> EveryJointPose() {
  agent::JointArray<double> q = bench::StandPose(0.3);
  auto set = [&](Joint j, double v) { q[agent::Index(j)] = v; };
  set(Joint::kHeadYaw, 0.4);
  set(Joint::kHeadPitch, 0.3);
  set(Joint::kLShoulderPitch, -0.6);
  set(Joint::kLShoulderYaw, 0.4);
  set(Joint::kLArmRoll, 0.5);
  set(Joint::kLArmYaw, -0.6);
  set(Joint::kRShoulderPitch, -0.8);
  set(Joint::kRShoulderYaw, -0.3);
  set(Joint::kRArmRoll, -0.4);
  set(Joint::kRArmYaw, 0.7);
  set(Joint::kLHipYawPitch, -0.15);
  set(Joint::kRHipYawPitch, -0.15);
  set(Joint::kLHipRoll, 0.05);
  set(Joint::kRHipRoll, -0.05);
  set(Joint::kLFootRoll, -0.05);
  set(Joint::kRFootRoll, 0.05);
  return q;
}

}  // namespace

TEST_CASE("model masses reach ODE: 4.6071 kg in both profiles", "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    CAPTURE(referee::ProfileName(profile));
    CHECK(world.RobotMassKg(id) == Approx(agent::NaoTotalMassKg()).epsilon(1e-12));
    CHECK(world.RobotMassKg(id) == Approx(4.6071).margin(1e-9));
  }
}

TEST_CASE("zero pose readings: joint angles 0, parts where the model puts them", "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    const RobotPose pose{Eigen::Vector3d(1.0, 2.0, 0.4), std::numbers::pi / 2};  // faces +y
    const auto id = world.AddRobot(agent::Side::kRight, 5, pose);
    const auto& r = world.Readings(id);
    CAPTURE(referee::ProfileName(profile));
    for (const double a : r.joint_rad) CHECK(a == Approx(0).margin(1e-9));
    CHECK(r.side == agent::Side::kRight);
    CHECK(r.unum == 5);
    CHECK((r.torso_pose.translation() - pose.torso_position_m).norm() < 1e-12);
    // Facing +y means the construction frame is the field frame: parts at the model offsets.
    const Eigen::Vector3d head = agent::Spec(Body::kHead).centre_m + pose.torso_position_m;
    CHECK((r.head_pose.translation() - head).norm() < 1e-9);
    const Eigen::Vector3d lfoot = agent::Spec(Body::kLFoot).centre_m + pose.torso_position_m;
    CHECK((r.part_positions_m[static_cast<size_t>(agent::BodyPart::kLFoot)] - lfoot).norm() < 1e-9);
    CHECK(referee::TorsoUprightness(r) == Approx(1.0));
  }
}

TEST_CASE("heading 0 faces +x: the robot's forward construction axis +y maps to field +x",
          "[world]") {
  World world(referee::Field2011());
  const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
  const Eigen::Vector3d forward = world.Readings(id).torso_pose.linear() * Eigen::Vector3d::UnitY();
  CHECK((forward - Eigen::Vector3d::UnitX()).norm() < 1e-12);
}

TEST_CASE("velocity commands are clamped to 6.1395 rad/s and persist", "[world]") {
  World world(referee::Field2011());
  const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
  world.SetJointVelocity(id, Joint::kHeadYaw, 100.0);
  world.SetJointVelocity(id, Joint::kHeadPitch, -100.0);
  CHECK(world.JointVelocityCommands(id)[agent::Index(Joint::kHeadYaw)] ==
        agent::kMaxJointSpeedRadS);
  CHECK(world.JointVelocityCommands(id)[agent::Index(Joint::kHeadPitch)] ==
        -agent::kMaxJointSpeedRadS);
  for (int s = 0; s < 5; ++s) world.Step();
  // 5 steps at the clamped speed (persisting, no new command): ~0.614 rad of head yaw.
  CHECK(world.Readings(id).joint_rad[agent::Index(Joint::kHeadYaw)] ==
        Approx(5 * World::kStepS * agent::kMaxJointSpeedRadS).margin(0.05));
}

TEST_CASE("a positive hip pitch swings the leg forward, a positive head yaw turns left",
          "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    agent::JointArray<double> q{};
    q[agent::Index(Joint::kLHipPitch)] = 0.5;
    q[agent::Index(Joint::kHeadYaw)] = 0.5;
    HoldPose(world, id, q, 0.3);
    const auto& r = world.Readings(id);
    const Eigen::Isometry3d to_torso = r.torso_pose.inverse();
    const Eigen::Vector3d lfoot =
        to_torso * r.part_positions_m[static_cast<size_t>(agent::BodyPart::kLFoot)];
    const Eigen::Vector3d rfoot =
        to_torso * r.part_positions_m[static_cast<size_t>(agent::BodyPart::kRFoot)];
    CAPTURE(referee::ProfileName(profile), lfoot, rfoot);
    CHECK(lfoot.y() > rfoot.y() + 0.05);  // construction +y is forward
    // Head yaw +: the head's forward (+y) axis turns toward the robot's left (-x).
    const Eigen::Vector3d head_forward =
        to_torso.linear() * r.head_pose.linear() * Eigen::Vector3d::UnitY();
    CHECK(head_forward.x() < -0.3);
  }
}

TEST_CASE("joint angles and body geometry agree between the profiles", "[world]") {
  // The merged model's universal joints must read and move like the hinge pairs they replace:
  // same commanded pose -> same angles and same part positions in the torso frame.
  const agent::JointArray<double> target = EveryJointPose();
  std::array<referee::RobotReadings, 2> out;
  for (size_t p = 0; p < 2; ++p) {
    World world(referee::Field2011(), kProfiles[p]);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    HoldPose(world, id, target, 1.5);
    out[p] = world.Readings(id);
    for (int j = 0; j < agent::kNumJoints; ++j) {
      CAPTURE(referee::ProfileName(kProfiles[p]), agent::kPerceptorNames[j]);
      CHECK(out[p].joint_rad[j] == Approx(target[j]).margin(0.03));
    }
  }
  for (size_t k = 0; k < agent::kNumBodyParts; ++k) {
    const Eigen::Vector3d a = out[0].torso_pose.inverse() * out[0].part_positions_m[k];
    const Eigen::Vector3d b = out[1].torso_pose.inverse() * out[1].part_positions_m[k];
    CAPTURE(k, a, b);
    CHECK((a - b).norm() < 0.01);
  }
  const Eigen::Matrix3d head_a = out[0].torso_pose.linear().transpose() * out[0].head_pose.linear();
  const Eigen::Matrix3d head_b = out[1].torso_pose.linear().transpose() * out[1].head_pose.linear();
  CHECK((head_a - head_b).norm() < 0.03);
}

TEST_CASE("accelerometer reads about (0, 0, 9.81) and the gyro about 0 at rest", "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    HoldPose(world, id, bench::StandPose(), 3.0);
    const auto& r = world.Readings(id);
    CAPTURE(referee::ProfileName(profile), r.accel_m_s2, r.gyro_deg_s);
    CHECK(r.accel_m_s2.z() == Approx(9.81).margin(0.3));
    CHECK(std::hypot(r.accel_m_s2.x(), r.accel_m_s2.y()) < 0.5);
    CHECK(r.gyro_deg_s.norm() < 2.0);
  }
}

TEST_CASE("foot force sensors carry the robot's weight while standing, nothing in the air",
          "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    CHECK_FALSE(world.Readings(id).left_foot.has_value());  // before touching anything
    HoldPose(world, id, bench::StandPose(), 2.0);
    const auto& r = world.Readings(id);
    REQUIRE(r.left_foot.has_value());
    REQUIRE(r.right_foot.has_value());
    const double weight = world.RobotMassKg(id) * 9.81;
    const double fz = r.left_foot->force_n.z() + r.right_foot->force_n.z();
    CAPTURE(referee::ProfileName(profile), r.left_foot->force_n, r.right_foot->force_n,
            r.left_foot->centre_m);
    CHECK(fz == Approx(weight).epsilon(0.1));
    // The centre lies on the sole (foot box 0.08 x 0.16 x 0.03: sole at z = -0.015).
    CHECK(r.left_foot->centre_m.z() == Approx(-0.015).margin(0.003));
    CHECK(std::abs(r.left_foot->centre_m.x()) < 0.04);
    CHECK(std::abs(r.left_foot->centre_m.y()) < 0.08);
    // Lift the robot: no contact, no reading.
    world.MoveRobot(id, RobotPose{Eigen::Vector3d(0, 0, 1.5), 0.0});
    world.Step();
    CHECK_FALSE(world.Readings(id).left_foot.has_value());
    CHECK_FALSE(world.Readings(id).right_foot.has_value());
  }
}

TEST_CASE("beam: torso at z 0.4 with a pure yaw, joints kept, velocities zeroed", "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    HoldPose(world, id, EveryJointPose(), 1.0);
    const auto before = world.Readings(id).joint_rad;
    world.Beam(id, -3.0, 2.0, 0.7);
    const auto& r = world.Readings(id);
    CAPTURE(referee::ProfileName(profile));
    CHECK((r.torso_pose.translation() - Eigen::Vector3d(-3.0, 2.0, 0.4)).norm() < 1e-12);
    CHECK(referee::TorsoUprightness(r) == Approx(1.0));
    const Eigen::Vector3d forward = r.torso_pose.linear() * Eigen::Vector3d::UnitY();
    CHECK(std::atan2(forward.y(), forward.x()) == Approx(0.7));
    for (int j = 0; j < agent::kNumJoints; ++j)
      CHECK(r.joint_rad[j] == Approx(before[j]).margin(1e-6));
    CHECK(r.gyro_deg_s.norm() == 0.0);
  }
}

TEST_CASE("a dropped ball comes to rest at z = radius", "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    world.SetBall(Eigen::Vector3d(1, 1, 0.5), Eigen::Vector3d::Zero());
    for (int s = 0; s < 250; ++s) world.Step();
    const auto ball = world.Ball();
    CAPTURE(referee::ProfileName(profile), ball.position_m);
    CHECK(ball.position_m.z() == Approx(world.field().ball_radius_m).margin(0.003));
    CHECK(ball.velocity_m_s.norm() < 0.02);
    CHECK((ball.position_m.head<2>() - Eigen::Vector2d(1, 1)).norm() < 1e-6);
  }
}

TEST_CASE("ball touches and robot contacts are reported", "[world]") {
  World world(referee::Field2011());
  const auto a =
      world.AddRobot(agent::Side::kLeft, 1, RobotPose{Eigen::Vector3d(-0.3, 0, 0.4), 0.0});
  const auto b = world.AddRobot(agent::Side::kRight, 1,
                                RobotPose{Eigen::Vector3d(0.5, 0.0, 0.4), std::numbers::pi});
  CHECK_FALSE(world.LastBallTouch().has_value());
  world.SetBall(Eigen::Vector3d(-0.1, 0, 0.042), Eigen::Vector3d(-1.0, 0, 0));  // into a's feet
  bool touched = false;
  for (int s = 0; s < 50 && !touched; ++s) {
    world.Step();
    touched = world.LastBallTouch().has_value();
  }
  REQUIRE(touched);
  CHECK(world.LastBallTouch()->robot == a);
  CHECK(world.LastBallTouch()->time_s > 0);
  CHECK(world.RobotContacts().empty());
  world.MoveRobot(b,
                  RobotPose{Eigen::Vector3d(-0.16, 0.0, 0.5), std::numbers::pi});  // back to back
  bool contact = false;
  for (int s = 0; s < 20 && !contact; ++s) {
    world.Step();
    contact = !world.RobotContacts().empty();
  }
  REQUIRE(contact);
  CHECK(world.RobotContacts().front() == std::make_pair(a, b));
}

TEST_CASE("duplicate robots are refused", "[world]") {
  World world(referee::Field2011());
  world.AddRobot(agent::Side::kLeft, 3, RobotPose{});
  CHECK_THROWS_AS(world.AddRobot(agent::Side::kLeft, 3, RobotPose{}), core::Error);
  CHECK_NOTHROW(world.AddRobot(agent::Side::kRight, 3, RobotPose{Eigen::Vector3d(2, 0, 0.4), 0}));
}

TEST_CASE("NaN injection ends the run with a physics failure naming the body", "[world]") {
  for (const auto profile : kProfiles) {
    {
      World world(referee::Field2011(), profile);
      world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
      world.Step();
      world.SetBall(Eigen::Vector3d(3, 0, 0.042), Eigen::Vector3d(std::nan(""), 0, 0));
      try {
        world.Step();
        FAIL("no physics failure");
      } catch (const core::Error& e) {
        CHECK(e.kind() == core::ErrorKind::kPhysics);
        CHECK_THAT(e.what(), Catch::Contains("ball") && Catch::Contains("not finite"));
      }
      CHECK_THROWS_AS(world.Step(), core::Error);  // stays failed
    }
    {
      World world(referee::Field2011(), profile);
      const auto id = world.AddRobot(agent::Side::kLeft, 7, RobotPose{});
      world.SetExternalForce(id, Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0));
      try {
        for (int s = 0; s < 3; ++s) world.Step();
        FAIL("no physics failure");
      } catch (const core::Error& e) {
        CHECK(e.kind() == core::ErrorKind::kPhysics);
        CHECK_THAT(e.what(), Catch::Contains("left#7"));
      }
    }
    {
      // An absurd (finite) speed is an explosion too.
      World world(referee::Field2011(), profile);
      world.SetBall(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1e4, 0, 0));
      try {
        world.Step();
        FAIL("no physics failure");
      } catch (const core::Error& e) {
        CHECK(e.kind() == core::ErrorKind::kPhysics);
        CHECK_THAT(e.what(), Catch::Contains("m/s"));
      }
    }
  }
}

TEST_CASE("the state hash tells states apart", "[world]") {
  World a(referee::Field2011()), b(referee::Field2011());
  a.AddRobot(agent::Side::kLeft, 1, RobotPose{});
  b.AddRobot(agent::Side::kLeft, 1, RobotPose{});
  CHECK(a.StateHash() == b.StateHash());
  a.Step();
  CHECK(a.StateHash() != b.StateHash());
  b.Step();
  CHECK(a.StateHash() == b.StateHash());
  b.SetBall(Eigen::Vector3d(0, 0, 0.042), Eigen::Vector3d(1e-9, 0, 0));
  CHECK(a.StateHash() != b.StateHash());
}

TEST_CASE("accelerometer reads about 0 in free fall", "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    const auto id =
        world.AddRobot(agent::Side::kLeft, 1, RobotPose{Eigen::Vector3d(0, 0, 5.0), 0.3});
    for (int s = 0; s < 10; ++s) world.Step();
    CAPTURE(referee::ProfileName(profile), world.Readings(id).accel_m_s2);
    CHECK(world.Readings(id).accel_m_s2.norm() < 0.2);
  }
}

TEST_CASE("faithful auto-disables a robot at rest, a nonzero command wakes it, fast never sleeps",
          "[world]") {
  for (const auto profile : kProfiles) {
    World world(referee::Field2011(), profile);
    const auto id = world.AddRobot(agent::Side::kLeft, 1, RobotPose{});
    HoldPose(world, id, bench::StandPose(), 2.0);
    world.SetJointVelocities(id, agent::JointArray<double>{});  // all zero from now on
    for (int s = 0; s < 50; ++s) world.Step();
    const Eigen::Vector3d before = world.Readings(id).torso_pose.translation();
    world.Step();
    const bool frozen = world.Readings(id).torso_pose.translation() == before;
    CAPTURE(referee::ProfileName(profile));
    CHECK(frozen == (profile == PhysicsProfileKind::kFaithful));
    const double yaw0 = world.Readings(id).joint_rad[agent::Index(Joint::kHeadYaw)];
    world.SetJointVelocity(id, Joint::kHeadYaw, 1.0);
    for (int s = 0; s < 10; ++s) world.Step();
    CHECK(world.Readings(id).joint_rad[agent::Index(Joint::kHeadYaw)] - yaw0 ==
          Approx(0.2).margin(0.03));
  }
}

TEST_CASE("FindRobot finds robots by side and uniform number", "[world]") {
  World world(referee::Field2011());
  const auto a = world.AddRobot(agent::Side::kLeft, 2, RobotPose{});
  const auto b = world.AddRobot(agent::Side::kRight, 2, RobotPose{Eigen::Vector3d(3, 0, 0.4), 0});
  CHECK(world.FindRobot(agent::Side::kLeft, 2) == a);
  CHECK(world.FindRobot(agent::Side::kRight, 2) == b);
  CHECK_FALSE(world.FindRobot(agent::Side::kRight, 3).has_value());
  CHECK(world.num_robots() == 2);
}
