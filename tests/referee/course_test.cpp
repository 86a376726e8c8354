// Course v1 and the goToTarget course scenario (referee/course.h; DESIGN 6.3).

#include "referee/course.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "referee/speed_run.h"
#include "tests/agent/walk_test_params.h"

namespace {

const std::filesystem::path kTinyCourse =
    std::filesystem::path(HOLOWALK_SOURCE_DIR) / "tests/params/data/tiny-course.toml";

// The [course] table of a test course, and one active segment of it as TOML.
const std::string kCourseHead = "[course]\nname = \"c\"\nlabel = \"c\"\ndescription = \"\"\n";

std::string ActiveSegment(const std::string& name, double x_m, double y_m, double duration_s,
                          bool relative) {
  return fmt::format(
      "[[segment]]\nname = \"{}\"\ntrajectory = \"t\"\ntype = \"active\"\nx_m = {}\ny_m = {}\n"
      "relative = {}\nduration_s = {}\n",
      name, x_m, y_m, relative, duration_s);
}

}  // namespace

TEST_CASE("course v1: active targets sum to 124.1 s and cover Figure 2's eleven kinds") {
  const auto course = referee::LoadCourse("course-v1");
  CHECK(course.label == "course v1");
  // The paper's Section 6 scales negative rewards by 7/124.1: the active time of the course.
  CHECK(std::abs(course.ActiveSeconds() - 124.1) < 1e-9);
  CHECK(course.StopSeconds() > 0);
  CHECK(course.Trajectories().size() == 11);
  // Exactly one 7 s walk in each weighted direction (the modified goToTarget task).
  std::set<referee::WalkDirection> directions;
  for (const auto& s : course.segments) {
    if (s.direction == referee::WalkDirection::kNone) continue;
    CHECK(directions.insert(s.direction).second);
    CHECK(s.duration_s == 7.0);
    CHECK_FALSE(s.stop);
  }
  CHECK(directions.size() == 3);
  // The weighted walks point where their names say (start frame: x forward, y left).
  for (const auto& s : course.segments) {
    if (s.name == "long-forward") CHECK(s.target_m.x() > 2.0);
  }
  // Targets stay well inside the 21 x 14 m field.
  for (const auto& s : course.segments) {
    CHECK(std::abs(s.target_m.x()) < 5.0);
    CHECK(std::abs(s.target_m.y()) < 4.0);
  }
}

TEST_CASE("course files are checked strictly") {
  const std::string head = "[course]\nname = \"c\"\nlabel = \"c\"\ndescription = \"\"\n";
  CHECK_NOTHROW(referee::ParseCourse(head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\ntype = "
                                            "\"active\"\nx_m = 1.0\ny_m = 0.0\nduration_s = 1.0\n",
                                     "ok"));
  // Unknown key, with a suggestion.
  CHECK_THROWS_WITH(referee::ParseCourse(
                        head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\ntype = \"active\"\n"
                               "x_m = 1.0\ny_m = 0.0\nduraton_s = 1.0\n",
                        "bad"),
                    Catch::Contains("duraton_s") && Catch::Contains("duration_s"));
  // A stop target has no position.
  CHECK_THROWS_WITH(referee::ParseCourse(head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\n"
                                                "type = \"stop\"\nx_m = 1.0\nduration_s = 1.0\n",
                                         "bad"),
                    Catch::Contains("stop target"));
  CHECK_THROWS_AS(referee::LoadCourse("course-v9"), core::Error);
  // `relative` is a boolean, and only for active targets.
  const std::string active = head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\ntype = \"active\"\n"
                                    "x_m = 0.0\ny_m = 2.0\nduration_s = 1.0\n";
  CHECK(referee::ParseCourse(active + "relative = true\n", "ok").segments[0].relative);
  CHECK_FALSE(referee::ParseCourse(active, "ok").segments[0].relative);
  CHECK_THROWS_WITH(referee::ParseCourse(active + "relative = \"yes\"\n", "bad.toml"),
                    Catch::Contains("bad.toml") && Catch::Contains("`relative` must be true or false"));
  CHECK_THROWS_WITH(referee::ParseCourse(head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\n"
                                                "type = \"stop\"\nrelative = true\nduration_s = 1.0\n",
                                         "bad"),
                    Catch::Contains("cannot be relative"));
}

TEST_CASE("course v2 is course v1 with its three weighted walks made pure directions") {
  const auto v1 = referee::LoadCourse("course-v1");
  const auto v2 = referee::LoadCourse("course-v2");
  CHECK(v2.label == "course v2");
  REQUIRE(v2.segments.size() == v1.segments.size());
  CHECK(std::abs(v2.ActiveSeconds() - 124.1) < 1e-9);
  CHECK(v2.StopSeconds() == v1.StopSeconds());
  for (size_t i = 0; i < v1.segments.size(); ++i) {
    const auto& a = v1.segments[i];
    const auto& b = v2.segments[i];
    CHECK(a.name == b.name);
    CHECK(a.duration_s == b.duration_s);
    CHECK(a.direction == b.direction);
    CHECK_FALSE(a.relative);
    if (b.direction == referee::WalkDirection::kNone) {
      CHECK_FALSE(b.relative);
      CHECK(a.target_m == b.target_m);
      continue;
    }
    // 3 m along the walk's direction from wherever the robot is: further than 7 s of walking.
    CHECK(b.relative);
    const Eigen::Vector2d along = b.direction == referee::WalkDirection::kForward    ? Eigen::Vector2d(3, 0)
                                  : b.direction == referee::WalkDirection::kBackward ? Eigen::Vector2d(-3, 0)
                                                                                    : Eigen::Vector2d(0, 3);
    CHECK(b.target_m == along);
  }
}

TEST_CASE("a relative walk is measured from where its segment starts") {
  // A first walk of 1.5 s toward a point 1 m ahead or 1 m ahead and 1 m to the right, then a
  // target 0.1 m to the left: relative, it is within the 0.2 m reach radius the moment its
  // segment starts, wherever the first walk ended; as an absolute point of the start frame it is
  // not (the robot has walked away from it).
  auto course = [&](double first_y_m, bool relative) {
    return referee::ParseCourse(kCourseHead + ActiveSegment("first", 1.0, first_y_m, 1.5, false) +
                                    ActiveSegment("left", 0.0, 0.1, 0.5, relative),
                                "relative-test");
  };
  referee::TaskWalkSets sets;
  sets.go_to_target = walk_test::PosT0();
  referee::CourseRunConfig config;
  config.seed = 5;
  config.policy = referee::TaskPolicy::kHolonomic;
  for (const double first_y_m : {0.0, -1.0}) {
    const auto relative = referee::RunCourse(course(first_y_m, true), config, sets);
    const auto absolute = referee::RunCourse(course(first_y_m, false), config, sets);
    REQUIRE_FALSE(relative.physics_failure);
    REQUIRE_FALSE(absolute.physics_failure);
    // The first walks are the same run (same seed, same segment) and went somewhere.
    CHECK(relative.segments[0].d_target_m == absolute.segments[0].d_target_m);
    CHECK(relative.segments[0].d_moved_m > 0.25);
    CHECK(relative.segments[1].reached);
    CHECK(relative.segments[1].t_taken_s == Approx(0.02));
    CHECK(std::abs(relative.segments[1].d_target_m) < 0.02);  // reached before it moved
    CHECK(absolute.segments[1].t_taken_s > 0.1);
  }
}

TEST_CASE("the holonomic task agent holds its heading on a course segment") {
  // DESIGN 5: holonomic = walk straight at the target with orientation unchanged. Walking 4 s
  // toward points 3 m to the left and 3 m behind (course v2's sideways and backward walks), the
  // heading stays where the segment started, and the walk makes progress toward the target.
  for (const auto& [x_m, y_m] : {std::pair{0.0, 3.0}, std::pair{-3.0, 0.0}}) {
    const auto course = referee::ParseCourse(
        kCourseHead + ActiveSegment("walk", x_m, y_m, 4.0, true), "holonomic-test");
    referee::TaskWalkSets sets;
    sets.go_to_target = walk_test::TurningDynamicRewards();
    referee::CourseRunConfig config;
    config.seed = 9;
    config.policy = referee::TaskPolicy::kHolonomic;
    const auto r = referee::RunCourse(course, config, sets);
    REQUIRE_FALSE(r.physics_failure);
    const auto& m = r.segments[0];
    CAPTURE(x_m, y_m, m.heading_change_deg, m.d_target_m, m.d_moved_m);
    CHECK_FALSE(m.fell);
    CHECK(std::abs(m.heading_change_deg) < 8.0);
    CHECK(m.d_target_m > 0.6);
  }
  // The same walk on one fixed sideways command (no heading held) turns far more.
  referee::SpeedTrialConfig open_loop;
  open_loop.seed = 9;
  open_loop.direction_deg = 90.0;
  open_loop.walk_s = 4.0;
  const auto free = referee::RunSpeedTrial(open_loop, walk_test::TurningDynamicRewards());
  CAPTURE(free.turned_deg);
  CHECK(std::abs(free.turned_deg) > 10.0);
}

TEST_CASE("final's switching rule has hysteresis") {
  referee::TaskWalkSets sets;
  sets.go_to_target = walk_test::Initial();
  CHECK(referee::SwitchSet(sets, referee::TaskSetRole::kGoToTarget, 0.0, 0.1) ==
        referee::TaskSetRole::kGoToTarget);  // no other sets
  sets.sprint = walk_test::Initial();
  sets.positioning = walk_test::Initial();
  using R = referee::TaskSetRole;
  CHECK(referee::SwitchSet(sets, R::kGoToTarget, 10.0, std::nullopt) == R::kSprint);
  CHECK(referee::SwitchSet(sets, R::kGoToTarget, 17.0, std::nullopt) == R::kGoToTarget);
  CHECK(referee::SwitchSet(sets, R::kSprint, 17.0, std::nullopt) == R::kSprint);
  CHECK(referee::SwitchSet(sets, R::kSprint, 25.0, std::nullopt) == R::kGoToTarget);
  CHECK(referee::SwitchSet(sets, R::kSprint, 0.0, 0.7) == R::kPositioning);
  CHECK(referee::SwitchSet(sets, R::kPositioning, 0.0, 0.85) == R::kPositioning);
  CHECK(referee::SwitchSet(sets, R::kSprint, 0.0, 0.85) == R::kSprint);
}

TEST_CASE("the course scenario measures progress toward targets and repeats for its seed") {
  const auto course = referee::LoadCourseFile(kTinyCourse);
  referee::TaskWalkSets sets;
  sets.go_to_target = walk_test::Initial();
  referee::CourseRunConfig config;
  config.seed = 11;
  config.policy = referee::TaskPolicy::kHolonomic;
  const auto a = referee::RunCourse(course, config, sets);
  REQUIRE_FALSE(a.physics_failure);
  REQUIRE(a.segments.size() == course.segments.size());
  // Walking 1 s toward a target 1 m ahead brings the robot closer, and it does not arrive.
  CHECK(a.segments[0].d_target_m > 0.0);
  CHECK_FALSE(a.segments[0].reached);
  CHECK(a.segments[0].t_taken_s == 1.0);
  CHECK(a.segments[0].d_moved_m >= a.segments[0].d_target_m - 0.05);
  CHECK(a.segments.back().stop);
  CHECK(a.simulated_s == Approx(1.0 + course.ActiveSeconds() + course.StopSeconds()));
  const auto b = referee::RunCourse(course, config, sets);
  for (size_t i = 0; i < a.segments.size(); ++i) {
    CHECK(a.segments[i].d_target_m == b.segments[i].d_target_m);
    CHECK(a.segments[i].d_moved_m == b.segments[i].d_moved_m);
    CHECK(a.segments[i].fell == b.segments[i].fell);
  }
  config.seed = 12;  // another start-pose jitter: another outcome
  const auto c = referee::RunCourse(course, config, sets);
  CHECK(c.segments[0].d_target_m != a.segments[0].d_target_m);
}

TEST_CASE("a course that never ran scores every segment as a fall") {
  const auto course = referee::LoadCourseFile(kTinyCourse);
  const auto segments = referee::AllFallenSegments(course);
  REQUIRE(segments.size() == course.segments.size());
  for (const auto& s : segments) {
    CHECK(s.fell);
    CHECK(s.d_target_m == 0.0);
    CHECK(s.d_moved_m == 0.0);
    CHECK(s.t_taken_s == s.duration_s);
  }
}
