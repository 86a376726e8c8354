#pragma once
// goToTarget courses (DESIGN 6.3, paper Section 5.1 and Figure 2) and the single-robot course
// scenario that walks one robot through one. Raw measurements only: the rewards (Equations 1
// and 2, F_fall, the modified task's weighting) are computed in params/ (params/task.h).
//
// A course (its file format and loader: params/course_file.h) is a list of segments, each an
// active target (a position in the start frame, or relative to where the segment starts, and a
// duration) or a stop target (a duration; the robot is told to stand still where it is).
//
// The start frame is the nominal start pose (field centre, facing +x); the start-pose jitter
// (DESIGN 6.1) moves the robot, not the targets.
//
// The scenario: beam one robot to the field centre facing +x with the jitter, no ball, stand
// `stand_s`, then run the segments in order. The agent (a Walker driven by the task
// mover, agent/behavior/task_mover.h) is given its true pose in Percept::truth (single-robot protocol,
// DESIGN 3) and walks to the active target under the task's movement policy; within
// `reach_radius_m` (0.2 m) the target counts as reached and the robot is told to stop until the
// next segment. Falls are decided by the world (referee::IsFallen); the walker gets up and goes
// on. A physics failure (NaN, explosion) ends the run: the remaining segments are marked
// `aborted` and `fell` (scored as falls, DESIGN 6.4).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/behavior/task_mover.h"
#include "agent/walk/walk_params.h"
#include "referee/field_model.h"
#include "referee/physics_profile.h"

namespace referee {
class Simulation;
}  // namespace referee

namespace protocols {

/// Which of the modified goToTarget task's three weighted walks a segment is (paper Section 6).
enum class WalkDirection { kNone = 0, kForward, kBackward, kSideways };
std::string_view WalkDirectionName(WalkDirection direction);  ///< "", forward, backward, sideways

struct CourseSegment {
  std::string name;
  std::string trajectory;  ///< Figure 2's trajectory kind
  bool stop = false;       ///< a stop target (Equation 2) rather than an active one (Equation 1)
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  ///< start frame; active targets only
  /// target_m is an offset from the torso's position at the segment's start (start-frame axes).
  bool relative = false;
  double duration_s = 0;
  WalkDirection direction = WalkDirection::kNone;
};

struct Course {
  std::string name;
  std::string label;
  std::string description;
  std::vector<CourseSegment> segments;
  std::string origin;        ///< file it was read from
  std::string content_hash;  ///< the course's identity: name, label and every segment's values
                             ///< (params::CourseHash), not comments, layout or the description
  std::string text_hash;     ///< core::ContentHash of the file's text (stores before 2026-12-17)

  double ActiveSeconds() const;  ///< sum of the active targets' durations
  double StopSeconds() const;    ///< sum of the stop targets' durations
  /// The eleven (or however many) trajectory kinds, in first-appearance order.
  std::vector<std::string> Trajectories() const;
};


// --- the course scenario ---------------------------------------------------------------------

struct CourseRunConfig {
  referee::FieldModel field = referee::Field2011();
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFast;
  uint64_t seed = 0;  ///< this trial's seed (jitter and every other stream)
  agent::behavior::TaskPolicy policy = agent::behavior::TaskPolicy::kHolonomic;
  double stand_s = 1.0;              ///< standing before the first segment
  double reach_radius_m = 0.2;       ///< a target is reached within this (DESIGN 6.3)
  double jitter_position_m = 0.05;   ///< uniform +-, each of x and y (DESIGN 6.1)
  double jitter_heading_deg = 10.0;  ///< uniform +-
  /// Called after every cycle (replays); may not change the run.
  std::function<void(const referee::Simulation&)> observer;
};

/// Raw measurements of one segment.
struct SegmentMeasurement {
  std::string name;
  bool stop = false;
  WalkDirection direction = WalkDirection::kNone;
  double duration_s = 0;  ///< t_total
  double d_target_m = 0;  ///< active: decrease of the distance to the target while active
  double t_taken_s = 0;   ///< active: time to reach it, or t_total if not reached
  bool reached = false;
  bool fell = false;     ///< the robot fell (world's test) during the segment
  double d_moved_m = 0;  ///< the torso's path length on the ground during the segment
  double heading_change_deg = 0;  ///< torso heading at the segment's end minus at its start
  bool aborted = false;  ///< not run (or cut short) because of a physics failure
};

struct CourseRunResult {
  uint64_t seed = 0;
  std::vector<SegmentMeasurement> segments;
  int falls = 0;                 ///< upright -> fallen transitions over the whole run
  bool physics_failure = false;  ///< the run ended early on a physics failure
  std::string error;
  double simulated_s = 0;
  double wall_s = 0;
};

/// Runs one trial of the course.
CourseRunResult RunCourse(const Course& course, const CourseRunConfig& config,
                          const agent::behavior::TaskWalkSets& sets);

/// Measurements for a course that was never run (infrastructure failure, invalid candidate):
/// every segment fell and nothing moved (DESIGN 6.4).
std::vector<SegmentMeasurement> AllFallenSegments(const Course& course);

/// The nominal start pose with the start-pose jitter of DESIGN 6.1 drawn from `seed`'s
/// "task/start-jitter" stream: torso position (x, y) and heading (rad).
Eigen::Vector3d JitteredStart(uint64_t seed, const Eigen::Vector3d& nominal, double position_m,
                              double heading_deg);

}  // namespace protocols
