// The sprint and driveBallToGoal2 scenarios (protocols/tasks.h; DESIGN 6.3).

#include "protocols/tasks.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/agent/walk_test_params.h"

TEST_CASE("driveBallToGoal2 start poses lie 0.5-2.0 m from the ball, all around it") {
  protocols::DriveBallConfig config;
  int left = 0, right = 0, behind = 0;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    config.seed = seed;
    const auto pose = protocols::DriveBallStartPose(config);
    const double distance = std::hypot(pose.x(), pose.y());
    CHECK(distance >= 0.5);
    CHECK(distance <= 2.0);
    CHECK(std::abs(pose.z()) <= M_PI);
    left += pose.y() > 0;
    right += pose.y() < 0;
    behind += pose.x() < 0;
    CHECK(protocols::DriveBallStartPose(config) == pose);  // same seed, same pose
  }
  CHECK(left > 60);
  CHECK(right > 60);
  CHECK(behind > 60);
}

TEST_CASE("the dribbling behaviour walks through an aligned ball and goes round one it faces") {
  const Eigen::Vector2d ball(0, 0), goal(10.5, 0);
  // Behind the ball on the ball-goal line, facing the goal: walk through it, full speed.
  const auto through = protocols::DribbleGoal({-0.2, 0.0}, 0.0, ball, goal);
  CHECK(through.through);
  CHECK(through.target_m.x() > 0.5);
  // In front of the ball (between it and the goal): go round, not through it.
  const auto round = protocols::DribbleGoal({0.4, 0.1}, M_PI, ball, goal);
  CHECK_FALSE(round.through);
  CHECK(round.target_m.x() < 0.0);
  CHECK(std::abs(round.target_m.y()) > 0.2);
  REQUIRE(round.face_point_m.has_value());  // circling the ball: facing it
}

TEST_CASE("a sprint from a stop moves the robot forward and repeats for its seed") {
  protocols::SprintConfig config;
  config.seed = 5;
  config.walk_s = 2.0;  // shortened for CI
  const auto a = protocols::RunSprint(config, walk_test::Initial());
  REQUIRE_FALSE(a.physics_failure);
  CHECK(a.distance_m > 0.05);
  CHECK(a.falls == 0);
  const auto b = protocols::RunSprint(config, walk_test::Initial());
  CHECK(a.distance_m == b.distance_m);
}

TEST_CASE(
    "a driveBallToGoal2 run repeats for its seed and uses the positioning set near the ball") {
  protocols::DriveBallConfig config;
  config.seed = 3;
  config.seconds = 3.0;  // shortened for CI
  agent::behavior::TaskWalkSets sets;
  sets.go_to_target = walk_test::Initial();
  sets.sprint = walk_test::Initial();
  sets.positioning = walk_test::Initial();
  const auto a = protocols::RunDriveBall(config, sets);
  REQUIRE_FALSE(a.physics_failure);
  const auto b = protocols::RunDriveBall(config, sets);
  CHECK(a.progress_m == b.progress_m);
  CHECK(a.falls == b.falls);
  CHECK(a.role_cycles[0] + a.role_cycles[1] + a.role_cycles[2] == 150);
  const double start_distance = std::hypot(a.start_pose.x(), a.start_pose.y());
  if (start_distance < 0.8) CHECK(a.role_cycles[2] > 0);
}
