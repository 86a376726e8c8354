// Head and camera kinematics: the camera pose from the head joints, the torso height from the
// legs, and vision polars turned into level-frame vectors (checked against the test renderer,
// which builds the camera from the model's numbers independently).

#include <catch2/catch.hpp>
#include <cmath>

#include "agent/world_model/camera.h"
#include "tests/agent/world_model_render.h"

using namespace agent::world_model;
using Approx = Catch::Detail::Approx;

TEST_CASE("the camera sits at the head centre and turns with the head joints", "[camera]") {
  const CameraPose zero = CameraInTorso(0, 0);
  CHECK(zero.position_m.isApprox(Eigen::Vector3d(0, 0, 0.155), 1e-12));
  CHECK(zero.rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12));

  // Yaw 90 deg: the camera looks left; the head centre stays on the neck axis.
  const CameraPose left = CameraInTorso(90, 0);
  CHECK(left.rotation.col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  CHECK(left.position_m.isApprox(Eigen::Vector3d(0, 0, 0.155), 1e-12));

  // Positive pitch looks up, and swings the head centre (5 mm above the pitch hinge) back.
  const CameraPose up = CameraInTorso(0, 30);
  CHECK(up.rotation.col(0).z() == Approx(std::sin(30 * wm_test::kDeg)));
  CHECK(up.position_m.x() == Approx(-0.005 * std::sin(30 * wm_test::kDeg)));
  CHECK(up.position_m.z() == Approx(0.15 + 0.005 * std::cos(30 * wm_test::kDeg)));
}

TEST_CASE("a polar observation becomes the vector the renderer started from", "[camera]") {
  const Eigen::Vector3d v(2.0, 1.0, -0.4);
  const agent::Polar polar{v.norm(), std::atan2(v.y(), v.x()) / wm_test::kDeg,
                           std::atan2(v.z(), std::hypot(v.x(), v.y())) / wm_test::kDeg};
  CHECK(PolarToCamera(polar).isApprox(v, 1e-12));
}

TEST_CASE("the torso height comes from the legs", "[camera]") {
  agent::JointArray<double> joints{};
  // Zero pose: the torso centre is 0.385 m above the soles (agent/nao_model.h).
  CHECK(TorsoHeightM(joints, Eigen::Matrix3d::Identity()) == Approx(0.385).margin(1e-9));
  // Bent legs, feet flat (the renderer's stance): hip-knee (5 mm forward, 120 mm down) turned
  // by 25 deg, knee-ankle 100 mm turned by -25 deg, ankle 50 mm above the sole.
  for (int j : {8, 14}) joints[static_cast<size_t>(j)] = 25;
  for (int j : {9, 15}) joints[static_cast<size_t>(j)] = -50;
  for (int j : {10, 16}) joints[static_cast<size_t>(j)] = 25;
  const double a = 25 * wm_test::kDeg;
  const double expected =
      0.115 + (0.12 * std::cos(a) - 0.005 * std::sin(a)) + 0.1 * std::cos(a) + 0.05;
  CHECK(TorsoHeightM(joints, Eigen::Matrix3d::Identity()) == Approx(expected).margin(1e-6));
  // Leaning forward 10 deg with the legs as they are puts the robot on its toes: the toe edge
  // (about 0.1 m ahead of the torso centre) drops by about 0.1 sin 10 deg.
  const double leaning = TorsoHeightM(joints, wm_test::Ry(10 * wm_test::kDeg));
  CHECK(leaning > expected + 0.005);
  CHECK(leaning < expected + 0.03);
}

TEST_CASE("observations land where the landmarks are, with a tilted torso and a turned head",
          "[camera]") {
  wm_test::Renderer render(agent::Side::kLeft, 1, /*noise=*/false);
  const wm_test::TruePose pose{-3.0, 1.0, 0.4};
  wm_test::BodyPose body;
  body.head_yaw_deg = 35;
  body.head_pitch_deg = -20;
  body.tilt_rad = 6 * wm_test::kDeg;
  body.roll_rad = -3 * wm_test::kDeg;
  BodyEstimate estimate;
  agent::Percept percept;
  for (int k = 0; k < 100; ++k) {  // let the IMU filter settle
    percept = render.Make(0.02 * k, pose, body, true);
    estimate = UpdateBody(estimate, percept, 0.02, true);
  }
  CHECK(estimate.imu.tilt_rad == Approx(body.tilt_rad).margin(1e-3));
  CHECK(estimate.imu.roll_rad == Approx(body.roll_rad).margin(1e-3));
  const auto landmarks = wm_test::Landmarks2011();
  int seen = 0;
  for (size_t i = 0; i < landmarks.size(); ++i) {
    const auto& polar = percept.vision->landmarks[i];
    if (!polar) continue;
    ++seen;
    const Eigen::Vector3d v = ObservationVector(estimate.camera, *polar);
    // Into the field: rotate by the heading, add the torso centre.
    const Eigen::Vector3d field = wm_test::Rz(pose.heading_rad) * v +
                                  Eigen::Vector3d(pose.x_m, pose.y_m, estimate.torso_height_m);
    INFO("landmark " << i);
    CHECK((field - landmarks[i]).head<2>().norm() < 0.01);
    // The renderer keeps the torso height of the upright stance; the legs' kinematics of the
    // tilted torso put it on its toes, about 1.5 cm higher.
    CHECK(std::abs(field.z() - landmarks[i].z()) < 0.03);
  }
  CHECK(seen >= 1);
}
