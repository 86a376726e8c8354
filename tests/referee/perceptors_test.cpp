#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "referee/perceptors.h"

namespace {

constexpr double kPi = std::numbers::pi;

referee::RobotReadings SomeReadings() {
  referee::RobotReadings r;
  r.side = agent::Side::kRight;
  r.unum = 4;
  for (int j = 0; j < agent::kNumJoints; ++j) r.joint_rad[static_cast<size_t>(j)] = 0.01 * j;
  r.gyro_deg_s = {1, 2, 3};
  r.accel_m_s2 = {0.1, 0.2, 9.81};
  r.left_foot = agent::FootForce{Eigen::Vector3d(0.01, 0.02, -0.015), Eigen::Vector3d(0, 0, 22.5)};
  r.torso_pose.translation() = Eigen::Vector3d(1.0, -2.0, 0.35);
  // Facing +x: the construction frame's forward +y turned onto +x, Rz(-90 deg).
  r.torso_pose.linear() = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return r;
}

}  // namespace

TEST_CASE("the percept carries SimSpark's content and units", "[perceptors]") {
  const referee::RobotReadings r = SomeReadings();
  const referee::PerceptClock clock{12.5, 3.25, agent::PlayMode::kPlayOn};
  std::vector<agent::HeardMessage> heard = {{3.25, true, 0.0, "hi"}};
  const agent::Percept p = referee::BuildPercept(r, clock, agent::Vision{}, heard, std::nullopt);
  CHECK(p.time_s == 12.5);
  CHECK(p.game_time_s == 3.25);
  CHECK(p.play_mode == agent::PlayMode::kPlayOn);
  CHECK(p.side == agent::Side::kRight);
  CHECK(p.unum == 4);
  for (int j = 0; j < agent::kNumJoints; ++j) {
    CHECK(p.joint_deg[static_cast<size_t>(j)] == Approx(0.01 * j * 180.0 / kPi));
  }
  CHECK(p.gyro_deg_s == r.gyro_deg_s);
  CHECK(p.accel_m_s2 == r.accel_m_s2);
  REQUIRE(p.left_foot);
  CHECK(p.left_foot->force_n == r.left_foot->force_n);
  CHECK_FALSE(p.right_foot);  // FRP only while the foot touches something
  CHECK(p.vision);
  REQUIRE(p.heard.size() == 1);
  CHECK(p.heard[0].message == "hi");
  CHECK_FALSE(p.truth);
  CHECK_FALSE(referee::BuildPercept(r, clock, std::nullopt, {}, std::nullopt).vision);
}

TEST_CASE("ground truth: torso position and the heading of its forward axis", "[perceptors]") {
  referee::RobotReadings r = SomeReadings();
  agent::GroundTruth truth = referee::TruthOf(r, Eigen::Vector3d(0.5, 0.0, 0.042));
  CHECK(truth.torso_position_m == Eigen::Vector3d(1.0, -2.0, 0.35));
  CHECK(truth.torso_yaw_rad == Approx(0.0).margin(1e-12));
  REQUIRE(truth.ball_position_m);
  CHECK(truth.ball_position_m->x() == 0.5);
  // Unrotated construction frame: the robot faces +y.
  r.torso_pose.linear().setIdentity();
  CHECK(referee::TruthOf(r, std::nullopt).torso_yaw_rad == Approx(kPi / 2));
  CHECK_FALSE(referee::TruthOf(r, std::nullopt).ball_position_m);
  const agent::Percept p = referee::BuildPercept(r, {}, std::nullopt, {}, truth);
  CHECK(p.truth);
}
