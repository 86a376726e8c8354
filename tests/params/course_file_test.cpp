// Course files (params/course_file.h): course v1 and v2 as shipped, and the strict checks of the
// file format (DESIGN 6.3).

#include "params/course_file.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>

#include "core/error.h"

namespace {

const std::string kCourseHead = "[course]\nname = \"c\"\nlabel = \"c\"\ndescription = \"\"\n";

}  // namespace

TEST_CASE("course v1: active targets sum to 124.1 s and cover Figure 2's eleven kinds") {
  const auto course = params::LoadCourse("course-v1");
  CHECK(course.label == "course v1");
  // The paper's Section 6 scales negative rewards by 7/124.1: the active time of the course.
  CHECK(std::abs(course.ActiveSeconds() - 124.1) < 1e-9);
  CHECK(course.StopSeconds() > 0);
  CHECK(course.Trajectories().size() == 11);
  // Exactly one 7 s walk in each weighted direction (the modified goToTarget task).
  std::set<protocols::WalkDirection> directions;
  for (const auto& s : course.segments) {
    if (s.direction == protocols::WalkDirection::kNone) continue;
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
  CHECK_NOTHROW(params::ParseCourse(head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\ntype = "
                                            "\"active\"\nx_m = 1.0\ny_m = 0.0\nduration_s = 1.0\n",
                                     "ok"));
  // Unknown key, with a suggestion.
  CHECK_THROWS_WITH(params::ParseCourse(
                        head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\ntype = \"active\"\n"
                               "x_m = 1.0\ny_m = 0.0\nduraton_s = 1.0\n",
                        "bad"),
                    Catch::Contains("duraton_s") && Catch::Contains("duration_s"));
  // A stop target has no position.
  CHECK_THROWS_WITH(params::ParseCourse(head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\n"
                                                "type = \"stop\"\nx_m = 1.0\nduration_s = 1.0\n",
                                         "bad"),
                    Catch::Contains("stop target"));
  CHECK_THROWS_AS(params::LoadCourse("course-v9"), core::Error);
  // `relative` is a boolean, and only for active targets.
  const std::string active = head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\ntype = \"active\"\n"
                                    "x_m = 0.0\ny_m = 2.0\nduration_s = 1.0\n";
  CHECK(params::ParseCourse(active + "relative = true\n", "ok").segments[0].relative);
  CHECK_FALSE(params::ParseCourse(active, "ok").segments[0].relative);
  CHECK_THROWS_WITH(params::ParseCourse(active + "relative = \"yes\"\n", "bad.toml"),
                    Catch::Contains("bad.toml") && Catch::Contains("`relative` must be true or false"));
  CHECK_THROWS_WITH(params::ParseCourse(head + "[[segment]]\nname = \"a\"\ntrajectory = \"t\"\n"
                                                "type = \"stop\"\nrelative = true\nduration_s = 1.0\n",
                                         "bad"),
                    Catch::Contains("cannot be relative"));
}

TEST_CASE("course v2 is course v1 with its three weighted walks made pure directions") {
  const auto v1 = params::LoadCourse("course-v1");
  const auto v2 = params::LoadCourse("course-v2");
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
    if (b.direction == protocols::WalkDirection::kNone) {
      CHECK_FALSE(b.relative);
      CHECK(a.target_m == b.target_m);
      continue;
    }
    // 3 m along the walk's direction from wherever the robot is: further than 7 s of walking.
    CHECK(b.relative);
    const Eigen::Vector2d along = b.direction == protocols::WalkDirection::kForward    ? Eigen::Vector2d(3, 0)
                                  : b.direction == protocols::WalkDirection::kBackward ? Eigen::Vector2d(-3, 0)
                                                                                    : Eigen::Vector2d(0, 3);
    CHECK(b.target_m == along);
  }
}
