#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "agent/servo.h"
#include "core/random.h"

using agent::ServoKind;
using agent::ServoParams;

namespace {

constexpr double kDt = 0.02;
constexpr double kDeg = std::numbers::pi / 180.0;

double Lo(int i) { return agent::kJointRangeDeg[static_cast<size_t>(i)].lo_deg * kDeg; }
double Hi(int i) { return agent::kJointRangeDeg[static_cast<size_t>(i)].hi_deg * kDeg; }

// A simulated joint: the command answered in cycle n drives the step of cycle n+1 (DESIGN 3),
// the joint's speed follows the command as a first-order lag (time constant tau) clamped to the
// speed limit, and the hinge stops at its range.
struct SimJoint {
  double angle = 0, speed = 0, applied = 0, pending = 0;
  void Step(int joint, double tau_s) {
    applied = pending;
    const int sub = 20;
    for (int i = 0; i < sub; ++i) {
      const double h = kDt / sub;
      speed += (applied - speed) * (1.0 - std::exp(-h / tau_s));
      angle = std::clamp(angle + speed * h, Lo(joint), Hi(joint));
    }
  }
};

// Error (rad) after `cycles` cycles tracking a step from `start` to `target` on one joint.
double TrackingError(const ServoParams& params, int joint, double start, double target, int cycles,
                     double tau_s) {
  SimJoint j;
  j.angle = start;
  agent::ServoState state;
  agent::JointArray<double> targets{}, sensed{};
  for (int n = 0; n < cycles; ++n) {
    sensed[static_cast<size_t>(joint)] = j.angle;  // the percept: before this cycle's step
    targets[static_cast<size_t>(joint)] = target;
    const auto out = agent::ServoStep(params, state, targets, sensed, kDt);
    state = out.next;
    j.Step(joint, tau_s);  // runs with the previous command
    j.pending = out.velocity_rad_s[static_cast<size_t>(joint)];
  }
  return std::abs(j.angle - target);
}

}  // namespace

TEST_CASE("servo commands never exceed the speed limit or drive a joint past its range", "[servo]") {
  core::Rng rng(core::DeriveSeed(3, "servo-limits"));
  for (ServoKind kind : {ServoKind::kPredictive, ServoKind::kReleasedPd}) {
    ServoParams params;
    params.kind = kind;
    agent::ServoState state;
    for (int n = 0; n < 2000; ++n) {
      agent::JointArray<double> target{}, sensed{};
      for (int i = 0; i < agent::kNumJoints; ++i) {
        target[static_cast<size_t>(i)] = rng.Uniform(-4.0, 4.0);  // far outside some ranges
        sensed[static_cast<size_t>(i)] = rng.Uniform(Lo(i), Hi(i));
      }
      const auto out = agent::ServoStep(params, state, target, sensed, kDt);
      for (int i = 0; i < agent::kNumJoints; ++i) {
        const double v = out.velocity_rad_s[static_cast<size_t>(i)];
        REQUIRE(std::abs(v) <= agent::kMaxJointSpeedRadS);
        // Where the joint will be when this command starts, and after it has acted.
        const double predicted = sensed[static_cast<size_t>(i)] + state.last_command_rad_s[static_cast<size_t>(i)] * kDt;
        const double after = predicted + v * kDt;
        REQUIRE(after <= std::max(Hi(i), predicted) + 1e-12);
        REQUIRE(after >= std::min(Lo(i), predicted) - 1e-12);
      }
      state = out.next;
    }
  }
}

TEST_CASE("both servos converge on a simulated first-order joint, the predictive one faster", "[servo]") {
  const int knee = agent::Index(agent::Joint::kLKneePitch);
  ServoParams predictive;
  ServoParams released;
  released.kind = ServoKind::kReleasedPd;
  for (double tau : {0.002, 0.01}) {
    for (auto [start, target] : {std::pair{0.0, -1.0}, std::pair{-1.2, -0.3}, std::pair{-0.5, -0.45}}) {
      const double e_pred = TrackingError(predictive, knee, start, target, 100, tau);
      const double e_rel = TrackingError(released, knee, start, target, 100, tau);
      CHECK(e_pred < 1e-4);
      CHECK(e_rel < 1e-3);
    }
    // Small steps (no speed limit in play): after 5 cycles (0.1 s) the predictive servo is
    // much closer than the released PD (which closes ~17 % of the error a cycle).
    for (auto [from, to] : {std::pair{-0.5, -0.45}, std::pair{-0.3, -0.4}, std::pair{-1.0, -0.9}}) {
      const double p5 = TrackingError(predictive, knee, from, to, 5, tau);
      const double r5 = TrackingError(released, knee, from, to, 5, tau);
      CHECK(p5 < 0.5 * r5);
    }
  }
  // A target outside the range is tracked to the range's edge, not beyond.
  const int hip_roll = agent::Index(agent::Joint::kLHipRoll);
  CHECK(TrackingError(predictive, hip_roll, 0.0, Hi(hip_roll), 100, 0.005) < 1e-4);
  CHECK(agent::ClampToRange(agent::Joint::kLHipRoll, 2.0) == Approx(Hi(hip_roll)));
}
