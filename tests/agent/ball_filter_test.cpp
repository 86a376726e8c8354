// The ball filter: its friction model, convergence on a resting ball, tracking and predicting a
// rolling ball, restarting after a kick, and the world model's ball from rendered vision.

#include "agent/world_model/ball_filter.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "agent/world_model/world_model.h"
#include "core/random.h"
#include "tests/agent/world_model_render.h"

using namespace agent::world_model;

namespace {

constexpr double kNoiseM = 0.05;

/// The true rolling ball: v(t) = v0 exp(-c t), p(t) = p0 + v0 (1 - exp(-c t)) / c.
Eigen::Vector2d Rolling(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, double c, double t) {
  return p0 + v0 * (1 - std::exp(-c * t)) / c;
}

}  // namespace

TEST_CASE("the ball's prediction follows the friction model", "[ball]") {
  BallFilterParams params;
  BallState s;
  s.initialised = true;
  s.position_m = {1, 2};
  s.velocity_m_s = {2, -1};
  // Fifty 20 ms steps equal one second in one go and the closed form.
  BallState stepped = s;
  for (int k = 0; k < 50; ++k) stepped = PredictBall(params, stepped, 0.02);
  const Eigen::Vector2d expected =
      Rolling(s.position_m, s.velocity_m_s, params.friction_per_s, 1.0);
  CHECK((stepped.position_m - expected).norm() < 1e-9);
  CHECK((PredictBallPosition(params, s, 1.0) - expected).norm() < 1e-9);
  CHECK((stepped.velocity_m_s - s.velocity_m_s * std::exp(-params.friction_per_s)).norm() < 1e-9);
  CHECK(stepped.var_p > s.var_p);  // uncertainty grows without sightings
  const Eigen::Vector2d rest = s.position_m + s.velocity_m_s / params.friction_per_s;
  CHECK((BallRestPosition(params, s) - rest).norm() < 1e-9);
}

TEST_CASE("the ball filter converges on a resting ball", "[ball]") {
  BallFilterParams params;
  core::Rng rng(3);
  BallState s;
  const Eigen::Vector2d truth(3.0, -1.5);
  for (int k = 0; k < 60; ++k) {
    s = PredictBall(params, s, 0.06);
    // Sightings scattered by 5 cm (the own pose's jitter; vision's own noise is millimetres).
    const Eigen::Vector2d seen =
        truth + Eigen::Vector2d(rng.Normal(0, kNoiseM), rng.Normal(0, kNoiseM));
    s = ObserveBall(params, s, seen, BallMeasurementSigma(params, 3.0), 0.06 * k);
  }
  // Bounds about 1.5 times the worst of 200 seeds.
  CHECK((s.position_m - truth).norm() < 0.08);
  CHECK(s.velocity_m_s.norm() < 0.2);
  CHECK(BallConfidence(params, s, 0.06 * 59) > 0.8);
  CHECK(BallConfidence(params, s, 0.06 * 59 + 5.0) < 0.3);  // five seconds unseen
}

TEST_CASE("the ball filter tracks a rolling ball and predicts where it goes", "[ball]") {
  BallFilterParams params;
  core::Rng rng(5);
  const Eigen::Vector2d p0(-2, 1), v0(1.8, -0.6);
  // The real ball decays 20 % faster than the filter's model assumes.
  const double c_true = params.friction_per_s * 1.2;
  BallState s;
  const double frame = 0.06;
  double t = 0;
  for (int k = 0; k < 20; ++k, t += frame) {  // 1.2 s of sightings every vision frame
    s = PredictBall(params, s, k == 0 ? 0 : frame);
    const Eigen::Vector2d truth = Rolling(p0, v0, c_true, t);
    const Eigen::Vector2d seen =
        truth + Eigen::Vector2d(rng.Normal(0, kNoiseM), rng.Normal(0, kNoiseM));
    s = ObserveBall(params, s, seen, BallMeasurementSigma(params, 2.0), t);
  }
  t -= frame;
  const Eigen::Vector2d v_truth = v0 * std::exp(-c_true * t);
  INFO("velocity " << s.velocity_m_s.transpose() << " truth " << v_truth.transpose());
  CHECK((s.position_m - Rolling(p0, v0, c_true, t)).norm() < 0.1);
  // Bounds about 1.5 times the worst of 200 seeds.
  CHECK((s.velocity_m_s - v_truth).norm() < 0.25);
  // One second ahead, unseen.
  const Eigen::Vector2d ahead = PredictBallPosition(params, s, 1.0);
  const double error = (ahead - Rolling(p0, v0, c_true, t + 1.0)).norm();
  std::cout << "rolling ball: 1 s prediction error " << error << " m\n";
  CHECK(error < 0.3);
}

TEST_CASE("a kicked ball restarts the filter", "[ball]") {
  BallFilterParams params;
  BallState s;
  for (int k = 0; k < 20; ++k)
    s = ObserveBall(params, PredictBall(params, s, 0.06), {1, 1}, 0.05, 0.06 * k);
  REQUIRE(s.sightings == 20);
  s = ObserveBall(params, PredictBall(params, s, 0.06), {3, 1}, 0.05, 1.26);
  CHECK(s.sightings == 1);
  CHECK((s.position_m - Eigen::Vector2d(3, 1)).norm() < 1e-9);
}

TEST_CASE("the world model follows a rolling ball it sees", "[ball]") {
  auto map = BuildFieldMap(FieldDims2011());
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 9, map);
  wm_test::Renderer render(agent::Side::kLeft, 10);
  const wm_test::TruePose pose{-2, 0, 0};
  wm.ResetPose({pose.x_m, pose.y_m, pose.heading_rad});
  const double c = wm.config().ball.friction_per_s;
  const Eigen::Vector2d p0(0.5, 1.5), v0(0.8, -0.5);
  double max_error = 0;
  for (int k = 0; k < 150; ++k) {
    const double t = 0.02 * k;
    wm_test::BodyPose body;
    body.head_yaw_deg = 0;  // looks ahead, the ball in view
    const Eigen::Vector2d truth = Rolling(p0, v0, c, t);
    wm.Update(render.Make(t, pose, body, k % 3 == 0, Eigen::Vector3d(truth.x(), truth.y(), 0.042)),
              Odometry{});
    if (t > 1.0) max_error = std::max(max_error, (wm.state().ball.position_m - truth).norm());
  }
  const auto& ball = wm.state().ball;
  CHECK(ball.known);
  CHECK(max_error < 0.15);
  CHECK((ball.velocity_m_s - v0 * std::exp(-c * 2.98)).norm() < 0.2);
  CHECK(ball.age_s < 0.07);
  CHECK(ball.confidence > 0.5);
  // Relative to the robot at (-2, 0) facing +x.
  CHECK((ball.relative_m - (ball.position_m - Eigen::Vector2d(-2, 0))).norm() < 0.05);
}
