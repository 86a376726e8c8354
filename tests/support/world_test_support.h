#pragma once
// Shared set-up for the tests that run the ODE world (referee/world.h) in both physics profiles.

#include <array>
#include <cmath>

#include "referee/physics_profile.h"
#include "referee/world.h"

namespace test_support {

/// Both physics profiles, faithful first.
inline constexpr std::array<referee::PhysicsProfileKind, 2> kBothProfiles = {
    referee::PhysicsProfileKind::kFaithful, referee::PhysicsProfileKind::kFast};

/// World steps in `seconds` of simulated time (rounded to the nearest step).
inline int Steps(double seconds) {
  return static_cast<int>(std::lround(seconds / referee::World::kStepS));
}

}  // namespace test_support
