#include "params/course_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "core/hash.h"
#include "core/range.h"
#include "core/text.h"
#include "params/lookup.h"
#include "protocols/limits.h"

namespace params {

using protocols::Course;
using protocols::CourseSegment;
using protocols::WalkDirection;
using protocols::WalkDirectionName;

namespace {

const std::vector<std::string>& SegmentKeys() {
  static const std::vector<std::string> keys = {"name", "trajectory", "type",     "x_m",
                                                "y_m",  "duration_s", "direction", "relative"};
  return keys;
}

}  // namespace

Course ParseCourse(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw core::UsageError("{}:{}: {}", source, e.source().begin.line, e.description());
  }
  std::vector<std::string> problems;
  Course course;
  course.origin = source;
  course.text_hash = core::ContentHash(text);
  for (const auto& [key, node] : root) {
    if (key.str() != "course" && key.str() != "segment")
      problems.push_back(fmt::format("unknown table `{}`{}; a course has [course] and [[segment]]",
                                     key.str(),
                                     core::DidYouMean(key.str(), {"course", "segment"})));
  }
  const auto* head = root["course"].as_table();
  if (!head) {
    problems.push_back("missing [course] table (name, label, description)");
  } else {
    for (const auto& [key, node] : *head) {
      const std::string k(key.str());
      const auto* s = node.as_string();
      if (k != "name" && k != "label" && k != "description") {
        problems.push_back(fmt::format("[course] has unknown key `{}`{}", k,
                                       core::DidYouMean(k, {"name", "label", "description"})));
      } else if (!s) {
        problems.push_back(fmt::format("[course] `{}` must be a string", k));
      } else if (k == "name") {
        course.name = s->get();
      } else if (k == "label") {
        course.label = s->get();
      } else {
        course.description = s->get();
      }
    }
    if (course.name.empty()) problems.push_back("[course] `name` is missing or empty");
    if (course.label.empty()) problems.push_back("[course] `label` is missing or empty");
  }
  const auto* segments = root["segment"].as_array();
  if (!segments || segments->empty()) {
    problems.push_back("no [[segment]] entries; a course needs at least one");
  } else {
    std::set<std::string> names;
    int index = 0;
    for (const auto& node : *segments) {
      ++index;
      const auto* table = node.as_table();
      const int line = static_cast<int>(node.source().begin.line);
      const std::string where = fmt::format("{}:{}: segment {}", source, line, index);
      if (!table) {
        problems.push_back(fmt::format("{} is not a table", where));
        continue;
      }
      for (const auto& [key, value] : *table) {
        const std::string k(key.str());
        if (std::find(SegmentKeys().begin(), SegmentKeys().end(), k) == SegmentKeys().end())
          problems.push_back(
              fmt::format("{}: unknown key `{}`{}", where, k, core::DidYouMean(k, SegmentKeys())));
      }
      CourseSegment segment;
      segment.name = (*table)["name"].value_or(std::string());
      segment.trajectory = (*table)["trajectory"].value_or(std::string());
      const std::string type = (*table)["type"].value_or(std::string());
      if (segment.name.empty()) problems.push_back(fmt::format("{}: `name` is missing", where));
      if (!names.insert(segment.name).second)
        problems.push_back(fmt::format("{}: name `{}` is used twice", where, segment.name));
      if (segment.trajectory.empty())
        problems.push_back(fmt::format("{}: `trajectory` (Figure 2's kind) is missing", where));
      if (type == "stop") {
        segment.stop = true;
      } else if (type != "active") {
        problems.push_back(fmt::format("{}: `type` = \"{}\"; accepted: active, stop", where, type));
      }
      const auto duration = (*table)["duration_s"].value<double>();
      if (!duration) {
        problems.push_back(fmt::format("{}: `duration_s` (seconds) is missing", where));
      } else if (auto p = core::RangeProblem("`duration_s`", *duration,
                                             protocols::kSegmentSecondsRange)) {
        problems.push_back(fmt::format("{}: {}", where, *p));
      } else {
        segment.duration_s = *duration;
      }
      const auto x = (*table)["x_m"].value<double>();
      const auto y = (*table)["y_m"].value<double>();
      if (!segment.stop) {
        if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) {
          problems.push_back(
              fmt::format("{}: an active target needs numbers `x_m` and `y_m`", where));
        } else {
          segment.target_m = Eigen::Vector2d(*x, *y);
        }
      } else if (x || y) {
        problems.push_back(
            fmt::format("{}: a stop target has no position (remove x_m, y_m)", where));
      }
      if (const auto* relative = table->get("relative")) {
        if (!relative->is_boolean()) {
          problems.push_back(fmt::format("{}: `relative` must be true or false", where));
        } else {
          segment.relative = relative->as_boolean()->get();
          if (segment.relative && segment.stop)
            problems.push_back(fmt::format("{}: a stop target cannot be relative (it has no position)", where));
        }
      }
      const std::string direction = (*table)["direction"].value_or(std::string());
      if (direction == "forward") {
        segment.direction = WalkDirection::kForward;
      } else if (direction == "backward") {
        segment.direction = WalkDirection::kBackward;
      } else if (direction == "sideways") {
        segment.direction = WalkDirection::kSideways;
      } else if (!direction.empty()) {
        problems.push_back(fmt::format(
            "{}: `direction` = \"{}\"; accepted: forward, backward, sideways", where, direction));
      }
      if (segment.stop && segment.direction != WalkDirection::kNone)
        problems.push_back(fmt::format("{}: a stop target cannot be a weighted walk", where));
      course.segments.push_back(std::move(segment));
    }
  }
  for (const auto d :
       {WalkDirection::kForward, WalkDirection::kBackward, WalkDirection::kSideways}) {
    const auto n = std::count_if(course.segments.begin(), course.segments.end(),
                                 [&](const CourseSegment& s) { return s.direction == d; });
    if (n > 1)
      problems.push_back(fmt::format("{} segments are marked direction = \"{}\"; at most one is", n,
                                     WalkDirectionName(d)));
  }
  if (!problems.empty())
    throw core::UsageError("course {}:\n  {}", source, core::Join(problems, "\n  "));
  course.content_hash = CourseHash(course);
  return course;
}

std::string CourseHash(const Course& course) {
  core::Hasher hasher;
  hasher.Add(course.name).Add("\n").Add(course.label).Add("\n");
  for (const auto& s : course.segments) {
    hasher.Add(s.name).Add("\n").Add(s.trajectory).Add("\n");
    hasher.Add(static_cast<uint64_t>(s.stop)).Add(static_cast<uint64_t>(s.relative));
    hasher.Add(s.target_m.x()).Add(s.target_m.y()).Add(s.duration_s);
    hasher.Add(WalkDirectionName(s.direction)).Add("\n");
  }
  return hasher.hex();
}

Course LoadCourseFile(const std::filesystem::path& path) {
  return ParseCourse(ReadTextFile(path, "course file"), path.string());
}

Course LoadCourse(const std::string& name_or_path) {
  return LoadCourseFile(FindParamsFile(ParamsKind::kCourse, name_or_path));
}

}  // namespace params
