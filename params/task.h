#pragma once
// Learning task files (params/tasks/*.toml) and the reward arithmetic of the paper's tasks
// (Sections 5-6, Equations 1 and 2; DESIGN 6.3-6.4). The scenarios that produce the raw
// measurements live in referee/ (course.h, tasks.h); this file turns them into fitness.
//
// A task file:
//
//   [task]
//   name = "goToTarget"
//   description = "..."
//   scenario = "course"          # course | sprint | drive-ball
//   course = "course-v1"         # course scenario: a course name or path (params/course_file.h)
//   reward = "course"            # course (Eq. 1 + 2 on every segment) | modified (Section 6)
//                                # | distance (sprint) | ball-progress (driveBallToGoal2)
//   rewards = "static"           # modified only: static | dynamic | dynamic-average
//   policy = "turn-toward"       # holonomic | turn-toward (DESIGN 5)
//   role = "goToTarget"          # the role the learned set plays: goToTarget | sprint |
//   positioning start = "initial"            # the parameter set CMA-ES starts from (and the fixed
//   values
//                                # of every parameter not optimised)
//   trials = 1                   # trials per candidate (each from its own seed)
//   population = 40              # CMA-ES lambda
//   generations = 100
//   seed = 1                     # run seed
//   seconds = 15.0               # sprint and drive-ball: the measured time
//   poses = 4                    # drive-ball: K start poses per trial
//   [fixed]                      # sets the learned one is used with, by role (Final's switching)
//   goToTarget = "goToTarget"
//   [optimise]
//   keys = ["max_step_x_mm", ...]  # optional: default the paper's 14 (kPaperOptimisedKeys)
//   [optimise.max_step_x_mm]       # one table per optimised key: bounds and initial step size
//   lo = 10.0                      # (bounds are CMA-ES's, separate from a set file's loose
//   hi = 200.0                     #  sanity ranges)
//   step = 20.0
//
// The optimised vector (DESIGN 6.4): `step_change_x` stands for delta and is written to all
// three step_change keys; when `fraction_on_ground` (f_g) is optimised, fraction_in_air
// f_a = 1 - 2 f_g; when `fraction_still` (f_s) is, fraction_moving f_m = 1 - 2 f_s.
//
// Rewards (DESIGN 6.3):
// - course: sum over segments of Equation 1 (active: d_target t_total / t_taken - F_fall) and
//   Equation 2 (stop: -d_moved - F_fall), F_fall = 5 once per segment in which the robot fell.
// - modified: positive = Equation 4 on the three weighted 7 s walks' positive terms (the fall
//   penalty of those walks is a negative reward); negative = every -F_fall and every stop
//   target's -d_moved, scaled by 7 / 124.1 (params/reward_weights.h).
// - distance: the sprint's forward distance (paper 5.2: fitness = distance; falls are recorded
//   and not penalised beyond the distance they cost).
// - ball-progress: the ball's progress toward the opponent goal centre minus F_fall per fall,
//   per pose.
// A trial's score is the sum over its segments (poses); a candidate's is the mean over trials.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/walk/walk_params.h"
#include "params/reward_weights.h"
#include "protocols/course.h"

namespace params {

/// F_fall of Equations 1 and 2 (paper 5.1): 5 per segment in which the robot fell.
inline constexpr double kFallPenalty = 5.0;

enum class TaskScenario { kCourse = 0, kSprint, kDriveBall };
std::string_view TaskScenarioName(TaskScenario scenario);  ///< course, sprint, drive-ball

enum class RewardRule { kCourse = 0, kModified, kDistance, kBallProgress };
std::string_view RewardRuleName(RewardRule rule);  ///< course, modified, distance, ball-progress

/// One optimised coordinate: a WalkFields() key, CMA-ES bounds and initial step size.
struct OptimisedParameter {
  std::string key;
  double lo = 0;
  double hi = 0;
  double step = 0;  ///< initial standard deviation in the parameter's units
};

struct Task {
  std::string name;
  std::string description;
  TaskScenario scenario = TaskScenario::kCourse;
  std::string course_name;  ///< course scenario
  std::optional<protocols::Course> course;
  RewardRule reward = RewardRule::kCourse;
  RewardWeighting weighting = RewardWeighting::kStatic;
  agent::behavior::TaskPolicy policy = agent::behavior::TaskPolicy::kTurnToward;
  agent::behavior::TaskSetRole role = agent::behavior::TaskSetRole::kGoToTarget;
  std::string start_set;                     ///< name or path
  std::map<std::string, std::string> fixed;  ///< role name -> set name or path
  int trials = 1;
  int population = 40;
  int generations = 100;
  uint64_t seed = 1;
  double seconds = 0;  ///< sprint 10, drive-ball 15 unless stated
  int poses = 4;       ///< drive-ball
  std::vector<OptimisedParameter> parameters;
  std::string origin;        ///< file it was read from
  std::string content_hash;  ///< the task's identity: its values (params/content_hash.h)
  std::string text_hash;     ///< core::ContentHash of the file's text (stores before 2026-12-17)

  std::vector<std::string> Keys() const;
  /// Segments per trial (course segments, 1 sprint, `poses` drive-ball poses).
  int SegmentsPerTrial() const;
};

Task ParseTask(std::string_view text, const std::string& source);
Task LoadTaskFile(const std::filesystem::path& path);
/// By name (case-insensitive NAME.toml in the shipped params/tasks) or by path ('/' or .toml):
/// params/lookup.h.
Task LoadTask(const std::string& name_or_path);

/// "goToTarget", "sprint", "positioning".
std::string_view RoleName(agent::behavior::TaskSetRole role);
agent::behavior::TaskSetRole RoleByName(std::string_view name);

/// The candidate's full walk parameters: `values` (one per task key) written into `base`, with
/// delta copied to the three step_change keys and f_a = 1 - 2 f_g, f_m = 1 - 2 f_s (DESIGN 6.4).
agent::walk::WalkParams ApplyCandidate(const Task& task, const agent::walk::WalkParams& base,
                                       const std::vector<double>& values);
/// The task keys' values in a set (the CMA-ES starting mean).
std::vector<double> CandidateVector(const Task& task, const agent::walk::WalkParams& walk);

/// A parameter of a candidate that lies at (within `margin` of the range from) one of its
/// task bounds: a sign that the optimum may lie beyond it (every set learned within bounds v1
/// sat on one).
struct BoundContact {
  std::string key;
  double value = 0;
  double lo = 0;
  double hi = 0;
  bool at_lo = false;  ///< else at hi
};
inline constexpr double kBoundContactMargin = 0.02;
std::vector<BoundContact> ParametersAtBounds(const Task& task, const std::vector<double>& values,
                                             double margin = kBoundContactMargin);
/// "shift_y_mm 0.502 at its lower bound 0 (0 .. 60), ..."; empty for none.
std::string DescribeBoundContacts(const std::vector<BoundContact>& contacts);

// --- reward arithmetic ---------------------------------------------------------------------

/// Equation 1: d_target * t_total / t_taken - F_fall (F_fall if the robot fell).
double TargetReward(double d_target_m, double t_total_s, double t_taken_s, bool fell);
/// Equation 2: -d_moved - F_fall.
double StopReward(double d_moved_m, bool fell);

/// A trial's (or a candidate's, averaged) rewards.
struct TrialRewards {
  double fitness = 0;         ///< what CMA-ES is told (for modified: with the given weights)
  CandidateRewards modified;  ///< directional positive terms and unscaled negative sum
  std::vector<double> segment_rewards;  ///< per segment, unweighted (Eq. 1 / 2, or per pose)
  std::vector<bool> segment_fell;
};

/// Scores course measurements under a reward rule (course or modified).
TrialRewards ScoreCourse(const std::vector<protocols::SegmentMeasurement>& segments, RewardRule rule,
                         const RewardWeights& weights);

}  // namespace params
