// The push-recovery protocol (protocols/push_recovery.h) on the `initial` walk (values copied in
// tests/agent/walk_test_params.h). The acceptance rates for both profiles live in
// tests/params/walk_acceptance_test.cpp; here: the protocol's own facts.

#include <catch2/catch.hpp>

#include "protocols/push_recovery.h"
#include "tests/agent/walk_test_params.h"

TEST_CASE("push trial: the same seed gives the same trial", "[getup][push]") {
  protocols::PushTrialConfig c;
  c.seed = 17;
  const auto a = protocols::RunPushTrial(c, walk_test::Initial());
  const auto b = protocols::RunPushTrial(c, walk_test::Initial());
  CHECK(a.toppled == b.toppled);
  CHECK(a.stood_again == b.stood_again);
  CHECK(a.time_to_stand_s == b.time_to_stand_s);
  CHECK(a.walked_after_m == b.walked_after_m);
  CHECK(a.simulated_s == b.simulated_s);
}

TEST_CASE("push trial: a robot pushed onto its front or back gets up and walks on",
          "[getup][push]") {
  for (const double direction : {0.0, 180.0}) {
    protocols::PushTrialConfig c;
    c.seed = 3;
    c.push_direction_deg = direction;
    const auto r = protocols::RunPushTrial(c, walk_test::Initial());
    CAPTURE(direction, r.time_to_stand_s, r.getups, r.walked_after_m, r.error);
    REQUIRE_FALSE(r.physics_failure);
    CHECK(r.toppled);
    CHECK(r.getups >= 1);
    REQUIRE(r.stood_again);
    // Falling and lying still take time: the robot cannot stand again at once.
    CHECK(r.time_to_stand_s > 1.0);
    CHECK(r.time_to_stand_s + protocols::kStandingHoldS <= c.recover_s);
    CHECK_FALSE(r.fell_after);
    CHECK(r.walked_after_m > 0.05);
  }
}

TEST_CASE("push trial: without a push nothing topples and nothing is timed", "[getup][push]") {
  protocols::PushTrialConfig c;
  c.seed = 5;
  c.push_force_n = 0;
  c.push_force_jitter_n = 0;
  c.recover_s = 3.0;
  const auto r = protocols::RunPushTrial(c, walk_test::Initial());
  CHECK_FALSE(r.toppled);
  CHECK_FALSE(r.stood_again);
  CHECK(r.time_to_stand_s < 0);
  CHECK(r.getups == 0);
}
