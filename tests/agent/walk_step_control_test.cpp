#include <catch2/catch.hpp>

#include "agent/walk/step_control.h"
#include "tests/agent/walk_test_params.h"

using agent::walk::StepSize;

TEST_CASE("the slow-down factor is 1 - 2e/(1+e): 1 at no excess, 0 at err_max", "[walk][step]") {
  CHECK(agent::walk::SlowDownFactor(0.0) == 1.0);
  CHECK(agent::walk::SlowDownFactor(1.0) == 0.0);
  CHECK(agent::walk::SlowDownFactor(0.5) == Approx(1.0 / 3.0));
  double last = 2.0;
  for (double e = 0; e <= 1.0; e += 0.05) {
    const double f = agent::walk::SlowDownFactor(e);
    CHECK(f < last);  // strictly decreasing
    last = f;
  }
  const auto p = walk_test::Initial();  // err_norm 7.5, err_max 12.5
  CHECK(agent::walk::ComErrorExcess(p, {5.0, -7.0}) == 0.0);
  CHECK(agent::walk::ComErrorExcess(p, {10.0, 0.0}) == Approx(0.5));
  CHECK(agent::walk::ComErrorExcess(p, {0.0, -10.0}) == Approx(0.5));  // |error|, either axis
  CHECK(agent::walk::ComErrorExcess(p, {9.0, 11.5}) == Approx(0.8));    // the larger axis
  CHECK(agent::walk::ComErrorExcess(p, {100.0, 0.0}) == 1.0);
}

TEST_CASE("the COM error window averages the last 20 cycles", "[walk][step]") {
  agent::walk::ComErrorWindow w;
  CHECK(agent::walk::MeanComError(w).norm() == 0.0);
  for (int i = 0; i < 5; ++i) w = agent::walk::PushComError(w, {2.0, -1.0});
  CHECK(agent::walk::MeanComError(w).x() == Approx(2.0));
  for (int i = 0; i < 20; ++i) w = agent::walk::PushComError(w, {10.0, 0.0});
  CHECK(agent::walk::MeanComError(w).x() == Approx(10.0));
  CHECK(agent::walk::MeanComError(w).y() == Approx(0.0).margin(1e-12));
  CHECK(w.count == agent::walk::kComErrorWindow);
}

TEST_CASE("steps are smoothed by delta, slowed, and cropped to the maxima", "[walk][step]") {
  const auto p = walk_test::Initial();
  StepSize s;
  const StepSize target{200, -200, 5};  // beyond every maximum
  s = agent::walk::UpdateStep(p, s, target, 1.0);
  CHECK(s.x_mm == Approx(0.03 * 50));   // the target is cropped before smoothing
  CHECK(s.y_mm == Approx(-0.03 * 40));
  CHECK(s.turn_rad == Approx(0.03 * 1.22));
  for (int i = 0; i < 1000; ++i) s = agent::walk::UpdateStep(p, s, target, 1.0);
  CHECK(s.x_mm == Approx(50));
  CHECK(s.y_mm == Approx(-40));
  CHECK(s.turn_rad == Approx(1.22));
  // Half speed under a slow-down factor of 0.5.
  for (int i = 0; i < 1000; ++i) s = agent::walk::UpdateStep(p, s, target, 0.5);
  CHECK(s.x_mm == Approx(25));
  // Factors at or above 0.999 leave the target alone (as released).
  StepSize t;
  for (int i = 0; i < 2000; ++i) t = agent::walk::UpdateStep(p, t, {40, 0, 0}, 0.9995);
  CHECK(t.x_mm == Approx(40));
  // A delta above 1 is outside the sanity range; with delta 1 the step follows at once.
  auto q = p;
  q.step_change_x = 1.0;
  CHECK(agent::walk::UpdateStep(q, {}, {30, 0, 0}, 1.0).x_mm == Approx(30));
}
