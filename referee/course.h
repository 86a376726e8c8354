#pragma once
// goToTarget courses (DESIGN 6.3, paper Section 5.1 and Figure 2) and the single-robot course
// scenario that walks one robot through one. Raw measurements only: the rewards (Equations 1
// and 2, F_fall, the modified task's weighting) are computed in params/ (params/task.h).
//
// A course file (params/courses/NAME.toml) is a [course] table and an array of segments, each
// an active target (a position in the start frame and a duration) or a stop target (a
// duration; the robot is told to stand still where it is):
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
//
// The start frame is the nominal start pose (field centre, facing +x); the start-pose jitter
// (DESIGN 6.1) moves the robot, not the targets.
//
// The scenario: beam one robot to the field centre facing +x with the jitter, no ball, stand
// `stand_s`, then run the segments in order. The agent (a Walker driven by a small task
// mover, TaskMover below) is given its true pose in Percept::truth (single-robot protocol,
// DESIGN 3) and walks to the active target under the task's movement policy; within
// `reach_radius_m` (0.2 m) the target counts as reached and the robot is told to stop until the
// next segment. Falls are decided by the world (referee::IsFallen); the walker gets up and goes
// on. A physics failure (NaN, explosion) ends the run: the remaining segments are marked
// `aborted` and `fell` (scored as falls, DESIGN 6.4).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/walk/walk_params.h"
#include "agent/walker.h"
#include "referee/field_model.h"
#include "referee/physics_profile.h"

namespace referee {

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
  std::string content_hash;  ///< core::ContentHash of the file's text

  double ActiveSeconds() const;  ///< sum of the active targets' durations
  double StopSeconds() const;    ///< sum of the stop targets' durations
  /// The eleven (or however many) trajectory kinds, in first-appearance order.
  std::vector<std::string> Trajectories() const;
};

Course ParseCourse(std::string_view text, const std::string& source);
Course LoadCourseFile(const std::filesystem::path& path);
/// The source tree's params/courses directory (compiled in).
std::filesystem::path SourceCoursesDir();
/// By name (NAME.toml in params/courses) or by path (anything with a '/' or ending in .toml).
Course LoadCourse(const std::string& name_or_path);

// --- the task agent (movement policies and set switching for single-robot tasks) ---------------
//
// Note: this is a small, self-contained stand-in for agent/behavior's movement
// policies and Final's switching (DESIGN 5), written for the learning tasks so they do not
// depend on the soccer behaviour while it is being written. Merge it with agent/behavior later.

/// How the task agent moves toward a target (DESIGN 5).
enum class TaskPolicy {
  kHolonomic = 0,  ///< walk straight at the target, orientation unchanged
  kTurnToward,     ///< walk at the target and turn toward its bearing; straight within 1 m
};
std::string_view TaskPolicyName(TaskPolicy policy);  ///< "holonomic", "turn-toward"
TaskPolicy TaskPolicyByName(std::string_view name);

/// The walk parameter sets an agent under test uses, by role (DESIGN 5). With only
/// `go_to_target` the agent uses one set; with `sprint` it switches to sprint when the target's
/// bearing is within 15 deg of its heading; with `positioning` too, it uses positioning within
/// 0.8 m of the ball (Final's rule), each with a small hysteresis.
struct TaskWalkSets {
  agent::walk::WalkParams go_to_target;
  std::optional<agent::walk::WalkParams> sprint;
  std::optional<agent::walk::WalkParams> positioning;
};

enum class TaskSetRole { kGoToTarget = 0, kSprint, kPositioning };

/// Final's switching rule with hysteresis (DESIGN 5): positioning within 0.8 m of the ball
/// (leaves beyond 0.9 m); else sprint when |bearing| <= 15 deg (leaves beyond 20 deg); else
/// goToTarget. Roles the sets lack are skipped.
TaskSetRole SwitchSet(const TaskWalkSets& sets, TaskSetRole current, double target_bearing_deg,
                      std::optional<double> ball_distance_m);

/// What the task agent is asked to do, in the field frame.
struct TaskGoal {
  enum class Kind { kStand, kGoTo } kind = Kind::kStand;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
  /// Wanted final heading (field frame, rad), if any (dribbling: face the goal).
  std::optional<double> heading_rad;
  /// Keep facing this point (turn-toward agents circling the ball).
  std::optional<Eigen::Vector2d> face_point_m;
  /// Full speed through the target (dribbling through the ball): no slowing down near it.
  bool through = false;
};

/// An agent::Agent for single-robot tasks: a Walker steered from the ground truth in each
/// percept toward the goal the scenario sets, under a movement policy, switching sets.
class TaskMover : public agent::Agent {
 public:
  TaskMover(TaskWalkSets sets, TaskPolicy policy);
  void SetGoal(const TaskGoal& goal) { goal_ = goal; }
  agent::Action Think(const agent::Percept& percept) override;
  const agent::Walker& walker() const { return walker_; }
  TaskSetRole role() const { return role_; }
  /// Cycles spent in each role so far (goToTarget, sprint, positioning).
  const std::array<int64_t, 3>& role_cycles() const { return role_cycles_; }

  static constexpr double kStraightRadiusM = 1.0;  ///< turn-toward: no turning within this
 private:
  TaskWalkSets sets_;
  TaskPolicy policy_;
  agent::Walker walker_;
  TaskGoal goal_;
  TaskSetRole role_ = TaskSetRole::kGoToTarget;
  bool standing_ = true;
  std::array<int64_t, 3> role_cycles_{};
};

// --- the course scenario ---------------------------------------------------------------------

struct CourseRunConfig {
  FieldModel field = Field2011();
  PhysicsProfileKind profile = PhysicsProfileKind::kFast;
  uint64_t seed = 0;  ///< this trial's seed (jitter and every other stream)
  TaskPolicy policy = TaskPolicy::kHolonomic;
  double stand_s = 1.0;              ///< standing before the first segment
  double reach_radius_m = 0.2;       ///< a target is reached within this (DESIGN 6.3)
  double jitter_position_m = 0.05;   ///< uniform +-, each of x and y (DESIGN 6.1)
  double jitter_heading_deg = 10.0;  ///< uniform +-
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
                          const TaskWalkSets& sets);

/// Measurements for a course that was never run (infrastructure failure, invalid candidate):
/// every segment fell and nothing moved (DESIGN 6.4).
std::vector<SegmentMeasurement> AllFallenSegments(const Course& course);

/// The nominal start pose with the start-pose jitter of DESIGN 6.1 drawn from `seed`'s
/// "task/start-jitter" stream: torso position (x, y) and heading (rad).
Eigen::Vector3d JitteredStart(uint64_t seed, const Eigen::Vector3d& nominal, double position_m,
                              double heading_deg);

}  // namespace referee
