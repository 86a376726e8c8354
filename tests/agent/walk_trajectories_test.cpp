#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "agent/walk/phase.h"
#include "agent/walk/trajectories.h"
#include "tests/agent/walk_test_params.h"

using agent::walk::FeetTargets;
using agent::walk::PhaseState;
using agent::walk::StepSize;
using agent::walk::WalkParams;

namespace {

struct Jumps {
  double position_mm = 0;  // largest change of either foot between samples
  double rotation = 0;
  double hip_yaw_pitch_rad = 0;
  double at_exchange_mm = 0;  // largest change at a support exchange
  int exchanges = 0;
};

// Samples the nominal targets with a fine time step (1 ms) for `seconds` at a fixed step size.
Jumps Sample(const WalkParams& p, const StepSize& step, double seconds) {
  const double dt = 0.001, k = agent::walk::PendulumK(p);
  PhaseState s;
  FeetTargets last = agent::walk::NominalFeet(p, s, step);
  Jumps j;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    const auto adv = agent::walk::AdvancePhase(s, dt / p.phase_length_s, k);
    s = adv.next;
    const FeetTargets now = agent::walk::NominalFeet(p, s, step);
    const double dp = std::max((now.left.position_mm - last.left.position_mm).norm(),
                               (now.right.position_mm - last.right.position_mm).norm());
    // The first exchange follows the fixed start window; skip the start-up transient.
    if (i > static_cast<int>(1.0 / dt)) {
      j.position_mm = std::max(j.position_mm, dp);
      j.rotation = std::max({j.rotation, (now.left.rotation - last.left.rotation).norm(),
                             (now.right.rotation - last.right.rotation).norm()});
      j.hip_yaw_pitch_rad = std::max(j.hip_yaw_pitch_rad, std::abs(now.hip_yaw_pitch_rad - last.hip_yaw_pitch_rad));
      if (adv.switched) {
        j.at_exchange_mm = std::max(j.at_exchange_mm, dp);
        ++j.exchanges;
      }
    }
    last = now;
  }
  return j;
}

}  // namespace

TEST_CASE("foot trajectories are continuous where the fractions make them so", "[walk][trajectories]") {
  // f_g >= 0 with f_a = 1 - 2 f_g, and f_m = 1 - 2 f_s.
  WalkParams p = walk_test::Initial();
  SECTION("initial") {}
  SECTION("other continuous fractions") {
    p.fraction_on_ground = 0.1;
    p.fraction_in_air = 0.8;
    p.fraction_still = 0.05;
    p.fraction_moving = 0.9;
    p.phase_length_s = 0.25;
  }
  for (const StepSize step : {StepSize{50, 0, 0}, StepSize{-40, 30, 0.5}, StepSize{20, -40, -1.0}}) {
    const Jumps j = Sample(p, step, 6.0);
    CHECK(j.exchanges > 10);
    // The fastest curve (the normalised sigmoid, slope 2.5 (1 + 2 f_s) step_x per unit of t)
    // moves a few tenths of a mm per millisecond; a discontinuity would be millimetres.
    CHECK(j.position_mm < 1.0);
    CHECK(j.at_exchange_mm < 1.0);
    CHECK(j.rotation < 0.01);
    CHECK(j.hip_yaw_pitch_rad < 0.02);
  }
}

TEST_CASE("with f_g < 0 and f_a > 1 the swing foot is off the ground at both ends", "[walk][trajectories]") {
  const WalkParams p = walk_test::PosT0();
  const double h0 = agent::walk::SwingHeightFrac(0.0, p.fraction_on_ground, p.fraction_in_air);
  const double h1 = agent::walk::SwingHeightFrac(1.0, p.fraction_on_ground, p.fraction_in_air);
  CHECK(h0 > 0.0);
  CHECK(h1 > 0.05);  // the reference derives ~8 % of step_height at t = 1
  CHECK(h1 < 0.12);
  // So the support exchange drops the landing foot by step_height * h1 and lifts the other.
  PhaseState end{0.5 - 1e-9, -0.5, 0.5, true};
  const FeetTargets before = agent::walk::NominalFeet(p, end, {});
  const FeetTargets after = agent::walk::NominalFeet(
      p, agent::walk::RestartPhase(end, 0.5 + 1e-9, agent::walk::PendulumK(p)), {});
  CHECK(before.left.position_mm.z() - after.left.position_mm.z() == Approx(p.step_height_mm * h1).epsilon(1e-6));
  CHECK(after.right.position_mm.z() - before.right.position_mm.z() == Approx(p.step_height_mm * h0).epsilon(1e-6));
  // Its swing ankle bump is absent (F = 2 (1 - f_g - f_a) < 0).
  for (double t = 0; t <= 1.0; t += 0.05) CHECK(agent::walk::SwingAnkleFrac(t, p.fraction_on_ground, p.fraction_in_air) == 0.0);
}

TEST_CASE("with f_m != 1 - 2 f_s the swing foot's forward curve jumps at the window's end", "[walk][trajectories]") {
  const double f_s = 0.2, f_m = 0.5;
  const double end = f_s + f_m;
  const double before = agent::walk::SwingForwardFrac(end - 1e-12, f_s, f_m);
  const double after = agent::walk::SwingForwardFrac(end + 1e-12, f_s, f_m);
  CHECK(before == Approx(1 + 2 * f_s).epsilon(1e-9));
  CHECK(after == Approx(2 - f_m).epsilon(1e-9));
  CHECK(after - before == Approx((1 - 2 * f_s) - f_m).epsilon(1e-6));
}

TEST_CASE("forward curves: the stance foot moves back one step per phase", "[walk][trajectories]") {
  const double f_s = 0.2, f_m = 0.6;
  CHECK(agent::walk::StanceForwardFrac(0, f_s) - agent::walk::StanceForwardFrac(1, f_s) == Approx(1.0));
  CHECK(agent::walk::SwingForwardFrac(0, f_s, f_m) == Approx(f_s));
  CHECK(agent::walk::SwingForwardFrac(f_s, f_s, f_m) == Approx(0.0).margin(1e-12));
  CHECK(agent::walk::SwingForwardFrac(1, f_s, f_m) == Approx(1 + f_s));
  CHECK(agent::walk::NormalisedSigmoid(0) == Approx(0.0).margin(1e-12));
  CHECK(agent::walk::NormalisedSigmoid(1) == Approx(1.0));
  CHECK(agent::walk::NormalisedSigmoid(0.5) == Approx(0.5));
}

TEST_CASE("the lateral pendulum puts the torso over the stance foot at mid-phase", "[walk][trajectories]") {
  const WalkParams p = walk_test::Initial();
  PhaseState mid{0.0, -0.47, 0.47, true};  // right foot stance
  const FeetTargets f = agent::walk::NominalFeet(p, mid, {});
  CHECK(f.right.position_mm.y() == Approx(-0.5 * p.foot_separation_mm + p.shift_y_mm));
  CHECK(f.left.position_mm.y() - f.right.position_mm.y() == Approx(p.foot_separation_mm));
  CHECK(f.right.position_mm.z() == Approx(-p.torso_height_mm));
  CHECK(f.left.position_mm.z() > -p.torso_height_mm + 0.9 * p.step_height_mm);
  // Shift fraction: -1 at phi = 0, 0 at +-3.525/k.
  const double k = agent::walk::PendulumK(p);
  CHECK(agent::walk::ShiftFrac(0, k) == Approx(-1.0));
  CHECK(agent::walk::ShiftFrac(2 * std::acosh(3.0) / k, k) == Approx(0.0).margin(1e-12));
}

TEST_CASE("sideways steps move the torso half a step per phase", "[walk][trajectories]") {
  WalkParams p = walk_test::Initial();
  p.shift_y_mm = 0;
  const StepSize step{0, 40, 0};
  // Over a left swing and the following right swing, each stance foot moves -step/2 relative
  // to the torso, and the feet come back to where they started.
  PhaseState a{-0.5, -0.5, 0.5, true};
  auto at = [&](PhaseState s, double t) {
    s.phase = s.phase_start + t * (s.phase_end - s.phase_start);
    return agent::walk::NominalFeet(p, s, step);
  };
  const FeetTargets a0 = at(a, 0), a1 = at(a, 1);
  CHECK(a1.right.position_mm.y() - a0.right.position_mm.y() == Approx(-20.0));
  CHECK(a1.left.position_mm.y() - a0.left.position_mm.y() == Approx(20.0));
  PhaseState b{-0.5, -0.5, 0.5, false};
  const FeetTargets b0 = at(b, 0), b1 = at(b, 1);
  CHECK(b1.left.position_mm.y() - b0.left.position_mm.y() == Approx(-20.0));
  CHECK(b0.left.position_mm.y() == Approx(a1.left.position_mm.y()));
  CHECK(b0.right.position_mm.y() == Approx(a1.right.position_mm.y()));
  CHECK(b1.right.position_mm.y() == Approx(a0.right.position_mm.y()));
  // Nominal velocity model (DESIGN 6.2).
  const StepSize v = agent::walk::NominalVelocity(p, {50, 40, 0});
  CHECK(v.x_mm == Approx(50 / 0.38));
  CHECK(v.y_mm == Approx(40 / 0.76));
}

TEST_CASE("the groin opens while the turn-side foot swings and closes after", "[walk][trajectories]") {
  const double f_s = 0.2, f_m = 0.6;
  CHECK(agent::walk::GroinAngle(0.0, f_s, f_m, 0.5, true) == 0.0);
  CHECK(agent::walk::GroinAngle(1.0, f_s, f_m, 0.5, true) == Approx(-0.5));
  CHECK(agent::walk::GroinAngle(0.0, f_s, f_m, 0.5, false) == Approx(-0.5));
  CHECK(agent::walk::GroinAngle(1.0, f_s, f_m, 0.5, false) == Approx(0.0).margin(1e-12));
  // A right turn opens during the right swing; the angle is never positive.
  CHECK(agent::walk::GroinAngle(1.0, f_s, f_m, -0.5, false) == Approx(-0.5));
  for (double t = 0; t <= 1; t += 0.1) CHECK(agent::walk::GroinAngle(t, f_s, f_m, 0.3, true) <= 0.0);
}

TEST_CASE("directional steps put the nominal velocity along the direction", "[walk][trajectories]") {
  const WalkParams p = walk_test::Initial();
  for (double d : {0.0, 30.0, 90.0, 135.0, 180.0, -90.0, -45.0}) {
    const StepSize s = agent::walk::DirectionalStep(p, d);
    const StepSize v = agent::walk::NominalVelocity(p, s);
    const double rad = d * M_PI / 180.0;
    CHECK(std::atan2(v.y_mm, v.x_mm) == Approx(std::atan2(std::sin(rad), std::cos(rad))).margin(1e-9));
    CHECK(std::max(std::abs(s.x_mm) / p.max_step_x_mm, std::abs(s.y_mm) / p.max_step_y_mm) == Approx(1.0));
  }
}
