// Self-localisation on synthetic percepts (tests/agent/world_model_render.h): convergence from a
// known start and from a uniform start, tracking a walking robot with imperfect odometry,
// recovery after an unannounced teleport, and the right team's mirrored frame.

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "agent/world_model/world_model.h"
#include "core/random.h"
#include "tests/agent/world_model_render.h"

using agent::Side;
using agent::world_model::Odometry;
using agent::world_model::Pose2;
using agent::world_model::WorldModel;
using agent::world_model::WorldModelConfig;
using wm_test::BodyPose;
using wm_test::TruePose;

namespace {

constexpr double kDt = 0.02;

std::shared_ptr<const agent::world_model::FieldMap> Map() {
  static const auto map = agent::world_model::BuildFieldMap(agent::world_model::FieldDims2011());
  return map;
}

/// The head pans +-110 deg over 4 s, looking slightly down.
BodyPose Scanning(double t) {
  BodyPose b;
  b.head_yaw_deg = 110 * std::sin(2 * wm_test::kPi * t / 4.0);
  b.head_pitch_deg = -10;
  return b;
}

struct Errors {
  double position_m = 0;
  double heading_rad = 0;
};

Errors ErrorOf(const WorldModel& wm, const TruePose& truth) {
  const Pose2 p = wm.state().self.pose;
  return {std::hypot(p.x_m - truth.x_m, p.y_m - truth.y_m),
          std::abs(wm_test::HeadingError(p.heading_rad, truth.heading_rad))};
}

/// Runs a standing, scanning robot for `seconds`; returns the first time it was within the
/// bounds and stayed there to the end (or a negative value).
double TimeToConverge(WorldModel& wm, wm_test::Renderer& render, const TruePose& truth,
                      double seconds, int& cycle, double max_m = 0.3,
                      double max_rad = 10 * wm_test::kDeg) {
  double converged_at = -1;
  const int cycles = static_cast<int>(seconds / kDt);
  for (int k = 0; k < cycles; ++k, ++cycle) {
    const double t = cycle * kDt;
    wm.Update(render.Make(t, truth, Scanning(t), cycle % 3 == 0), Odometry{});
    const Errors e = ErrorOf(wm, truth);
    const bool ok = e.position_m < max_m && e.heading_rad < max_rad;
    if (ok && converged_at < 0) converged_at = t;
    if (!ok) converged_at = -1;
  }
  return converged_at;
}

}  // namespace

TEST_CASE("the localiser stays on the truth from a known start", "[localizer]") {
  core::Rng rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const TruePose truth{rng.Uniform(-9, 9), rng.Uniform(-6, 6), rng.Uniform(-3.1, 3.1)};
    WorldModel wm(WorldModelConfig{.team_name = "us"}, core::DeriveSeed(7, trial), Map());
    // The beam put it 0.1 m and 3 deg off (it dropped and wobbled).
    wm.ResetPose({truth.x_m + 0.1, truth.y_m, truth.heading_rad + 3 * wm_test::kDeg});
    wm_test::Renderer render(Side::kLeft, core::DeriveSeed(8, trial));
    int cycle = 0;
    const double t = TimeToConverge(wm, render, truth, 4.0, cycle, 0.1, 3 * wm_test::kDeg);
    const Errors e = ErrorOf(wm, truth);
    INFO("trial " << trial << " truth " << truth.x_m << " " << truth.y_m << " " << truth.heading_rad
                  << " error " << e.position_m << " m " << e.heading_rad / wm_test::kDeg << " deg");
    CHECK(t >= 0);
    CHECK(t < 2.0);
    CHECK(e.position_m < 0.1);
    CHECK(e.heading_rad < 3 * wm_test::kDeg);
  }
}

TEST_CASE("the localiser converges from a uniform start", "[localizer]") {
  core::Rng rng(21);
  double worst_time = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const TruePose truth{rng.Uniform(-10, 10), rng.Uniform(-6.5, 6.5), rng.Uniform(-3.1, 3.1)};
    WorldModel wm(WorldModelConfig{.team_name = "us"}, core::DeriveSeed(17, trial), Map());
    wm_test::Renderer render(Side::kLeft, core::DeriveSeed(18, trial));
    int cycle = 0;
    const double t = TimeToConverge(wm, render, truth, 8.0, cycle);
    const Errors e = ErrorOf(wm, truth);
    INFO("trial " << trial << " truth " << truth.x_m << " " << truth.y_m << " " << truth.heading_rad
                  << " converged at " << t << " s, final error " << e.position_m << " m "
                  << e.heading_rad / wm_test::kDeg << " deg");
    REQUIRE(t >= 0);
    CHECK(t < 6.0);
    CHECK(e.position_m < 0.3);
    CHECK(e.heading_rad < 10 * wm_test::kDeg);
    worst_time = std::max(worst_time, t);
  }
  std::cout << "uniform start: worst convergence time " << worst_time << " s\n";
}

TEST_CASE("the localiser tracks a walking robot with biased odometry", "[localizer]") {
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 31, Map());
  wm_test::Renderer render(Side::kLeft, 32);
  core::Rng noise(33);
  TruePose truth{-8, -4, 0.3};
  wm.ResetPose({truth.x_m, truth.y_m, truth.heading_rad});
  double max_pos = 0, max_head = 0, sum_sq = 0;
  int samples = 0;
  const int cycles = static_cast<int>(40.0 / kDt);
  for (int k = 0; k < cycles; ++k) {
    const double t = k * kDt;
    // A loop around the field: forward 0.3 m/s (sideways drift 0.05 m/s), turning 0.12 rad/s.
    const double forward = 0.3 * kDt, left = 0.05 * kDt, turn = 0.12 * kDt;
    BodyPose body = Scanning(t);
    body.turn_rate_rad_s = turn / kDt;
    // Walking sway: the torso rocks +-2 deg sideways and +-1 deg forward at the step rate.
    body.roll_rad = 2 * wm_test::kDeg * std::sin(2 * wm_test::kPi * t / 0.76);
    body.tilt_rad = 1 * wm_test::kDeg * std::sin(4 * wm_test::kPi * t / 0.76);
    // The sway's accelerations (+-1 m/s^2 sideways, +-0.5 forward) mislead the IMU's tilt.
    body.accel_extra_m_s2 = {0.5 * std::sin(4 * wm_test::kPi * t / 0.76),
                             1.0 * std::sin(2 * wm_test::kPi * t / 0.76), 0};
    const double c = std::cos(truth.heading_rad), s = std::sin(truth.heading_rad);
    truth = {truth.x_m + c * forward - s * left, truth.y_m + s * forward + c * left,
             truth.heading_rad + turn};
    // The odometry overestimates forward by 20 %, misses the drift, and is noisy.
    const Odometry odo{forward * 1.2 + noise.Normal(0, 0.002), noise.Normal(0, 0.002), 0};
    wm.Update(render.Make(t + kDt, truth, body, k % 3 == 0), odo);
    const Errors e = ErrorOf(wm, truth);
    max_pos = std::max(max_pos, e.position_m);
    max_head = std::max(max_head, e.heading_rad);
    sum_sq += e.position_m * e.position_m;
    ++samples;
  }
  std::cout << "walking 40 s: max error " << max_pos << " m, " << max_head / wm_test::kDeg
            << " deg; rms " << std::sqrt(sum_sq / samples) << " m\n";
  CHECK(max_pos < 0.3);
  CHECK(max_head < 10 * wm_test::kDeg);
}

TEST_CASE("the localiser recovers after an unannounced teleport", "[localizer]") {
  core::Rng rng(41);
  for (int trial = 0; trial < 4; ++trial) {
    WorldModel wm(WorldModelConfig{.team_name = "us"}, core::DeriveSeed(42, trial), Map());
    wm_test::Renderer render(Side::kLeft, core::DeriveSeed(43, trial));
    const TruePose before{rng.Uniform(-8, 8), rng.Uniform(-5, 5), rng.Uniform(-3, 3)};
    wm.ResetPose({before.x_m, before.y_m, before.heading_rad});
    int cycle = 0;
    REQUIRE(TimeToConverge(wm, render, before, 2.0, cycle) >= 0);
    // The referee moves it to the touch line (and turns it), without telling the agent.
    const TruePose after{rng.Uniform(-8, 8), trial % 2 ? 7.5 : -7.5, rng.Uniform(-3, 3)};
    const double t0 = cycle * kDt;
    const double t = TimeToConverge(wm, render, after, 10.0, cycle);
    const Errors e = ErrorOf(wm, after);
    INFO("trial " << trial << " moved to " << after.x_m << " " << after.y_m << " "
                  << after.heading_rad << ": back within bounds " << t - t0 << " s after; error "
                  << e.position_m << " m");
    REQUIRE(t >= 0);
    CHECK(t - t0 < 6.0);
    CHECK(e.position_m < 0.3);
    CHECK(e.heading_rad < 10 * wm_test::kDeg);
  }
}

TEST_CASE("a right-team robot localises in its own team frame", "[localizer]") {
  // Own goal at -x for the right team too: at team (-5, 2) facing +x it stands in the field's
  // +x half, facing -x.
  const TruePose truth{-5, 2, 0.2};
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 51, Map());
  wm_test::Renderer render(Side::kRight, 52);
  int cycle = 0;
  const double t = TimeToConverge(wm, render, truth, 8.0, cycle);
  const Errors e = ErrorOf(wm, truth);
  INFO("error " << e.position_m << " m " << e.heading_rad / wm_test::kDeg << " deg");
  REQUIRE(t >= 0);
  CHECK(e.position_m < 0.3);
  CHECK(wm.state().side == Side::kRight);
}

TEST_CASE("a wrong landmark sighting does not drag the estimate away", "[localizer]") {
  // Every frame also reports F2R where F1R is (a mislabelled flag): the capped measurement
  // terms keep the other landmarks and the lines in charge.
  const TruePose truth{-2, 1, 0.3};
  WorldModel wm(WorldModelConfig{.team_name = "us"}, 61, Map());
  wm.ResetPose({truth.x_m, truth.y_m, truth.heading_rad});
  wm_test::Renderer render(Side::kLeft, 62);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    const double t = k * kDt;
    agent::Percept p = render.Make(t, truth, Scanning(t), k % 3 == 0);
    if (p.vision && p.vision->landmarks[2]) p.vision->landmarks[3] = p.vision->landmarks[2];
    wm.Update(p, Odometry{});
    worst = std::max(worst, ErrorOf(wm, truth).position_m);
  }
  // About 2 cm with the capped terms; uncapped Gaussians let the fake pull it about 0.2 m.
  CHECK(worst < 0.1);
}

TEST_CASE("the same seed and percepts give the same estimates", "[localizer][determinism]") {
  auto run = [](uint64_t seed) {
    WorldModel wm(WorldModelConfig{.team_name = "us"}, seed, Map());
    wm_test::Renderer render(Side::kLeft, 72);
    int cycle = 0;
    TimeToConverge(wm, render, {3, -2, 1.0}, 2.0, cycle);
    return wm.state().self.pose;
  };
  CHECK(run(71) == run(71));
  CHECK_FALSE(run(71) == run(73));
}
