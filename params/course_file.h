#pragma once
// Course files (params/courses/NAME.toml) and their loader: the file format of the goToTarget
// courses the single-robot course scenario walks (protocols/course.h, DESIGN 6.3). A course file
// is a [course] table and an array of segments, each an active target (a position in the start
// frame and a duration) or a stop target (a duration; the robot is told to stand still where it
// is):
//
//   [course]
//   name = "course-v1"
//   label = "course v1"            # how results are labelled (holowalk's course, not UT's)
//   description = "..."
//   [[segment]]
//   name = "long-forward"
//   trajectory = "long walks"      # which of Figure 2's trajectory kinds it belongs to
//   type = "active"                # active | stop
//   x_m = 3.0                      # active only: target in the start frame (x forward, y left)
//   y_m = 0.0
//   duration_s = 7.0
//   direction = "forward"          # optional: forward | backward | sideways, the modified
//                                  # goToTarget task's three weighted walks (paper Section 6)
//   relative = true                # optional (default false): x_m, y_m are an offset from the
//                                  # torso's position when the segment starts (start-frame
//                                  # axes), so the walk is a pure direction however the
//                                  # previous segment ended

#include <filesystem>
#include <string>
#include <string_view>

#include "protocols/course.h"

namespace params {

protocols::Course ParseCourse(std::string_view text, const std::string& source);
/// The canonical hash of a course's values (its content_hash): name, label and every segment's
/// values, not comments, layout or the description (params/content_hash.h).
std::string CourseHash(const protocols::Course& course);
protocols::Course LoadCourseFile(const std::filesystem::path& path);
/// By name (NAME.toml in the shipped params/courses) or by path (anything with a '/' or ending
/// in .toml): params/lookup.h.
protocols::Course LoadCourse(const std::string& name_or_path);

}  // namespace params
