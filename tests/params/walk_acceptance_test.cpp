// The acceptance checks for the `initial` set in holowalk's world, both physics
// profiles: it walks 20 s in every direction and turns in place without falling (19 of 20
// seeds), a robot pushed over while walking stands again within 10 s (9 of 10 each way), and
// the fidelity suite's walk-speed part (fast against faithful within 10% in every direction). The CI variants run
// a few seeds; the full-size ones are tagged [.slow]:
//   build/tests/params_walk_acceptance_test "[.slow]"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "params/parameter_set.h"
#include "protocols/push_recovery.h"
#include "protocols/speed_run.h"

using referee::PhysicsProfileKind;

namespace {

constexpr std::array<PhysicsProfileKind, 2> kProfiles = {PhysicsProfileKind::kFast,
                                                         PhysicsProfileKind::kFaithful};

struct Motion {
  std::string name;
  double direction_deg;
  bool turn;
};
const std::vector<Motion>& Motions() {
  static const std::vector<Motion> m = {{"forward", 0, false},
                                        {"backward", 180, false},
                                        {"left", 90, false},
                                        {"right", -90, false},
                                        {"turn", 0, true}};
  return m;
}

const agent::walk::WalkParams& Initial() {
  static const params::ParameterSet set = params::LoadParameterSet("initial");
  return set.walk;
}

protocols::SpeedTrialResult Walk(PhysicsProfileKind profile, const Motion& motion, uint64_t seed,
                               double seconds) {
  protocols::SpeedTrialConfig c;
  c.profile = profile;
  c.seed = seed;
  c.direction_deg = motion.direction_deg;
  c.turn = motion.turn;
  c.walk_s = seconds;
  return protocols::RunSpeedTrial(c, Initial());
}

// Walks `seeds` trials of 20 s per motion and profile; at most `allowed_falls` trials may fall.
void CheckNoFalls(int seeds, int allowed_falls) {
  for (const auto profile : kProfiles) {
    for (const auto& motion : Motions()) {
      int fell = 0;
      for (int s = 0; s < seeds; ++s) {
        const auto r = Walk(profile, motion, 1000 + static_cast<uint64_t>(s), 20.0);
        CAPTURE(referee::ProfileName(profile), motion.name, s, r.error);
        REQUIRE_FALSE(r.physics_failure);
        if (r.fell()) ++fell;
      }
      CAPTURE(referee::ProfileName(profile), motion.name, seeds);
      CHECK(fell <= allowed_falls);
    }
  }
}

struct PushCounts {
  int toppled = 0;
  int stood = 0;
  int walked_on = 0;
};

PushCounts Push(PhysicsProfileKind profile, double push_direction_deg, int trials) {
  PushCounts n;
  for (int s = 0; s < trials; ++s) {
    protocols::PushTrialConfig c;
    c.profile = profile;
    c.seed = 2000 + static_cast<uint64_t>(s);
    c.push_direction_deg = push_direction_deg;
    const auto r = protocols::RunPushTrial(c, Initial());
    CAPTURE(referee::ProfileName(profile), push_direction_deg, s, r.error, r.time_to_stand_s, r.getups);
    REQUIRE_FALSE(r.physics_failure);
    n.toppled += r.toppled;
    n.stood += r.toppled && r.stood_again;
    // Walking on: it stays up and travels (the walk moves ~0.1 m/s or more).
    n.walked_on += r.stood_again && !r.fell_after && r.walked_after_m > 0.05;
  }
  return n;
}

void CheckPushRecovery(int trials, int required) {
  for (const auto profile : kProfiles) {
    for (const double direction : {0.0, 180.0}) {
      const PushCounts n = Push(profile, direction, trials);
      CAPTURE(referee::ProfileName(profile), direction, trials, n.toppled, n.stood, n.walked_on);
      CHECK(n.toppled == trials);  // the push is strong enough to topple it every time
      CHECK(n.stood >= required);
      CHECK(n.walked_on >= required);
    }
  }
}

// Mean speed (m/s) or turn rate (deg/s) over `seeds` trials.
double MeanRate(PhysicsProfileKind profile, const Motion& motion, int seeds, double seconds) {
  double sum = 0;
  for (int s = 0; s < seeds; ++s) {
    const auto r = Walk(profile, motion, 3000 + static_cast<uint64_t>(s), seconds);
    REQUIRE_FALSE(r.physics_failure);
    sum += motion.turn ? r.turn_rate_deg_s : r.speed_m_s;
  }
  return sum / seeds;
}

// The fidelity check (DESIGN 4) is on the four walking directions. The turn rate is not part of
// it: it differs more between the profiles (fast ~114 deg/s, faithful ~101 deg/s over 10 seeds).
void CheckSpeedFidelity(int seeds, double seconds) {
  for (const auto& motion : Motions()) {
    if (motion.turn) continue;
    const double fast = MeanRate(PhysicsProfileKind::kFast, motion, seeds, seconds);
    const double faithful = MeanRate(PhysicsProfileKind::kFaithful, motion, seeds, seconds);
    CAPTURE(motion.name, fast, faithful);
    CHECK(faithful > 0.0);  // it moves the commanded way
    CHECK(std::abs(fast - faithful) <= 0.1 * std::abs(faithful));
  }
}

}  // namespace

TEST_CASE("initial walks 20 s in every direction and turns without falling (CI: 2 seeds)",
          "[walk][acceptance]") {
  CheckNoFalls(2, 0);
}

TEST_CASE("initial walks 20 s in every direction and turns without falling in 19 of 20 seeds",
          "[walk][acceptance][.slow]") {
  CheckNoFalls(20, 1);
}

TEST_CASE("pushed over while walking initial stands again within 10 s (CI: 2 each way)",
          "[walk][getup][acceptance]") {
  CheckPushRecovery(2, 2);
}

TEST_CASE("pushed over while walking initial stands again within 10 s in 9 of 10 each way",
          "[walk][getup][acceptance][.slow]") {
  CheckPushRecovery(10, 9);
}

TEST_CASE("fidelity: initial walks as fast in both profiles in every direction (CI: 2 x 10 s)",
          "[walk][fidelity][acceptance]") {
  CheckSpeedFidelity(2, 10.0);
}

TEST_CASE("fidelity: initial walks as fast in both profiles in every direction (10 x 10 s)",
          "[walk][fidelity][acceptance][.slow]") {
  CheckSpeedFidelity(10, 10.0);
}
