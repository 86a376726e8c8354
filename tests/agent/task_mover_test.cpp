// The task mover's set switching (agent/behavior/task_mover.h): Final's rule with hysteresis.

#include "agent/behavior/task_mover.h"

#include <catch2/catch.hpp>
#include <optional>

#include "tests/agent/walk_test_params.h"

TEST_CASE("final's switching rule has hysteresis") {
  agent::behavior::TaskWalkSets sets;
  sets.go_to_target = walk_test::Initial();
  CHECK(agent::behavior::SwitchSet(sets, agent::behavior::TaskSetRole::kGoToTarget, 0.0, 0.1) ==
        agent::behavior::TaskSetRole::kGoToTarget);  // no other sets
  sets.sprint = walk_test::Initial();
  sets.positioning = walk_test::Initial();
  using R = agent::behavior::TaskSetRole;
  CHECK(agent::behavior::SwitchSet(sets, R::kGoToTarget, 10.0, std::nullopt) == R::kSprint);
  CHECK(agent::behavior::SwitchSet(sets, R::kGoToTarget, 17.0, std::nullopt) == R::kGoToTarget);
  CHECK(agent::behavior::SwitchSet(sets, R::kSprint, 17.0, std::nullopt) == R::kSprint);
  CHECK(agent::behavior::SwitchSet(sets, R::kSprint, 25.0, std::nullopt) == R::kGoToTarget);
  CHECK(agent::behavior::SwitchSet(sets, R::kSprint, 0.0, 0.7) == R::kPositioning);
  CHECK(agent::behavior::SwitchSet(sets, R::kPositioning, 0.0, 0.85) == R::kPositioning);
  CHECK(agent::behavior::SwitchSet(sets, R::kSprint, 0.0, 0.85) == R::kSprint);
}
