#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <vector>

#include "agent/walk/phase.h"
#include "agent/walk/trajectories.h"
#include "agent/walk/walk_params.h"

using agent::walk::PhaseState;

namespace {

struct StepRecord {
  int frames;
  double start;
  double end;
};

// Runs the phase logic at 50 Hz and records every completed step after the first `skip`.
std::vector<StepRecord> Simulate(double phase_length_s, double torso_height_mm, int steps, int skip) {
  const double k = std::sqrt(9806.65 / torso_height_mm);
  PhaseState s;
  std::vector<StepRecord> out;
  int frames = 0, done = 0;
  while (static_cast<int>(out.size()) < steps) {
    const auto adv = agent::walk::AdvancePhase(s, 0.02 / phase_length_s, k);
    ++frames;
    if (adv.switched) {
      if (done++ >= skip) out.push_back({frames, adv.next.phase_start, adv.next.phase_end});
      frames = 0;
    }
    s = adv.next;
  }
  return out;
}

}  // namespace

TEST_CASE("the phase restart keeps the lateral shift continuous across the support exchange", "[walk][phase]") {
  const double k = std::sqrt(9806.65 / 175.0);
  for (double overshot : {0.2, 0.35, 0.45, 0.5, 0.55}) {
    PhaseState s;
    const PhaseState next = agent::walk::RestartPhase(s, overshot, k);
    REQUIRE(6.0 - std::cosh(0.5 * k * overshot) >= 1.0);
    // shift_old(phi_end) = -shift_new(phi_start): the torso does not jump sideways.
    CHECK(agent::walk::ShiftFrac(overshot, k) == Approx(-agent::walk::ShiftFrac(next.phase_start, k)));
    CHECK(next.phase_start < 0);
    CHECK(next.phase_end == Approx(0.5 * (s.phase_end - next.phase_start)));
    CHECK(next.phase == next.phase_start);
    CHECK(next.left_swing != s.left_swing);
  }
  // No solution (alpha < 1): restart at -0.5.
  const PhaseState fallback = agent::walk::RestartPhase(PhaseState{}, 0.8, k);
  CHECK(fallback.phase_start == -0.5);
  CHECK(fallback.phase_end == Approx(0.5));
}

TEST_CASE("slow sets (initial, 0.38 s) settle in a band near +-3.525/k", "[walk][phase]") {
  const double k = std::sqrt(9806.65 / 175.0);
  const double a = 2.0 * std::acosh(3.0) / k;
  CHECK(a == Approx(3.525 / k).epsilon(1e-3));
  const auto steps = Simulate(0.38, 175.0, 60, 10);
  double mean_start = 0;
  for (const auto& s : steps) {
    CHECK(s.start == Approx(-a).margin(0.07));
    CHECK(s.end == Approx(a).margin(0.07));
    CHECK(s.frames >= 16);
    CHECK(s.frames <= 19);
    mean_start += s.start / static_cast<double>(steps.size());
  }
  CHECK(mean_start == Approx(-a).margin(0.03));
}

TEST_CASE("fast sets (phase near 0.06 s) restart at -0.5 every step", "[walk][phase]") {
  for (const auto& [length, height, frames] :
       // The released optimised types 0-4 (utaustinvilla-walk.md 2.3-2.4): 4 or 3 frames a step.
       {std::tuple{0.06252433781071613, 164.73062881817913, 4}, std::tuple{0.06196, 149.0, 4},
        std::tuple{0.04488, 233.0, 3}, std::tuple{0.06242, 147.7, 4}, std::tuple{0.0533, 164.0, 3}}) {
    const auto steps = Simulate(length, height, 30, 0);
    for (const auto& s : steps) {
      CHECK(s.start == -0.5);
      CHECK(s.end == Approx(0.5));
      CHECK(s.frames == frames);
    }
  }
}

TEST_CASE("in between, the step length alternates", "[walk][phase]") {
  for (double length : {0.13, 0.15}) {
    const auto steps = Simulate(length, 175.0, 40, 10);
    std::set<int> lengths;
    int restarted = 0, matched = 0;
    for (const auto& s : steps) {
      lengths.insert(s.frames);
      (s.start == -0.5 ? restarted : matched)++;
    }
    // Neither the settled band of slow sets nor the fixed window of fast ones.
    CHECK(lengths.size() >= 3);
    CHECK(matched > 0);
    int changes = 0;
    for (size_t i = 1; i < steps.size(); ++i) changes += steps[i].frames != steps[i - 1].frames;
    CHECK(changes >= static_cast<int>(steps.size()) / 2);
  }
}

TEST_CASE("the normalised time runs from 0 to 1 over the window", "[walk][phase]") {
  PhaseState s{0.0, -0.4, 0.4, true};
  CHECK(agent::walk::NormalisedTime(s) == Approx(0.5));
  s.phase = -0.4;
  CHECK(agent::walk::NormalisedTime(s) == 0.0);
  s.phase = 0.4;
  CHECK(agent::walk::NormalisedTime(s) == 1.0);
}
