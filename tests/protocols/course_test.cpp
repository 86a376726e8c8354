// The goToTarget course scenario (protocols/course.h; DESIGN 6.3), on courses written as text
// (params/course_file.h).

#include "protocols/course.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "params/course_file.h"
#include "protocols/speed_run.h"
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

TEST_CASE("a relative walk is measured from where its segment starts") {
  // A first walk of 1.5 s toward a point 1 m ahead or 1 m ahead and 1 m to the right, then a
  // target 0.1 m to the left: relative, it is within the 0.2 m reach radius the moment its
  // segment starts, wherever the first walk ended; as an absolute point of the start frame it is
  // not (the robot has walked away from it).
  auto course = [&](double first_y_m, bool relative) {
    return params::ParseCourse(kCourseHead + ActiveSegment("first", 1.0, first_y_m, 1.5, false) +
                                    ActiveSegment("left", 0.0, 0.1, 0.5, relative),
                                "relative-test");
  };
  agent::behavior::TaskWalkSets sets;
  sets.go_to_target = walk_test::PosT0();
  protocols::CourseRunConfig config;
  config.seed = 5;
  config.policy = agent::behavior::TaskPolicy::kHolonomic;
  for (const double first_y_m : {0.0, -1.0}) {
    const auto relative = protocols::RunCourse(course(first_y_m, true), config, sets);
    const auto absolute = protocols::RunCourse(course(first_y_m, false), config, sets);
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
    const auto course = params::ParseCourse(
        kCourseHead + ActiveSegment("walk", x_m, y_m, 4.0, true), "holonomic-test");
    agent::behavior::TaskWalkSets sets;
    sets.go_to_target = walk_test::TurningDynamicRewards();
    protocols::CourseRunConfig config;
    config.seed = 9;
    config.policy = agent::behavior::TaskPolicy::kHolonomic;
    const auto r = protocols::RunCourse(course, config, sets);
    REQUIRE_FALSE(r.physics_failure);
    const auto& m = r.segments[0];
    CAPTURE(x_m, y_m, m.heading_change_deg, m.d_target_m, m.d_moved_m);
    CHECK_FALSE(m.fell);
    CHECK(std::abs(m.heading_change_deg) < 8.0);
    CHECK(m.d_target_m > 0.6);
  }
  // The same walk on one fixed sideways command (no heading held) turns far more.
  protocols::SpeedTrialConfig open_loop;
  open_loop.seed = 9;
  open_loop.direction_deg = 90.0;
  open_loop.walk_s = 4.0;
  const auto free = protocols::RunSpeedTrial(open_loop, walk_test::TurningDynamicRewards());
  CAPTURE(free.turned_deg);
  CHECK(std::abs(free.turned_deg) > 10.0);
}

TEST_CASE("the course scenario measures progress toward targets and repeats for its seed") {
  const auto course = params::LoadCourseFile(kTinyCourse);
  agent::behavior::TaskWalkSets sets;
  sets.go_to_target = walk_test::Initial();
  protocols::CourseRunConfig config;
  config.seed = 11;
  config.policy = agent::behavior::TaskPolicy::kHolonomic;
  const auto a = protocols::RunCourse(course, config, sets);
  REQUIRE_FALSE(a.physics_failure);
  REQUIRE(a.segments.size() == course.segments.size());
  // Walking 1 s toward a target 1 m ahead brings the robot closer, and it does not arrive.
  CHECK(a.segments[0].d_target_m > 0.0);
  CHECK_FALSE(a.segments[0].reached);
  CHECK(a.segments[0].t_taken_s == 1.0);
  CHECK(a.segments[0].d_moved_m >= a.segments[0].d_target_m - 0.05);
  CHECK(a.segments.back().stop);
  CHECK(a.simulated_s == Approx(1.0 + course.ActiveSeconds() + course.StopSeconds()));
  const auto b = protocols::RunCourse(course, config, sets);
  for (size_t i = 0; i < a.segments.size(); ++i) {
    CHECK(a.segments[i].d_target_m == b.segments[i].d_target_m);
    CHECK(a.segments[i].d_moved_m == b.segments[i].d_moved_m);
    CHECK(a.segments[i].fell == b.segments[i].fell);
  }
  config.seed = 12;  // another start-pose jitter: another outcome
  const auto c = protocols::RunCourse(course, config, sets);
  CHECK(c.segments[0].d_target_m != a.segments[0].d_target_m);
}

TEST_CASE("a course that never ran scores every segment as a fall") {
  const auto course = params::LoadCourseFile(kTinyCourse);
  const auto segments = protocols::AllFallenSegments(course);
  REQUIRE(segments.size() == course.segments.size());
  for (const auto& s : segments) {
    CHECK(s.fell);
    CHECK(s.d_target_m == 0.0);
    CHECK(s.d_moved_m == 0.0);
    CHECK(s.t_taken_s == s.duration_s);
  }
}
