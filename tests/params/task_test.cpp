// Task files, the reward arithmetic of Equations 1 and 2, and candidate evaluation
// (params/task.h, params/evaluation.h; DESIGN 6.3-6.4).

#include "params/task.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "params/evaluation.h"
#include "params/lookup.h"
#include "params/parameter_set.h"

namespace {

const std::string kTinyTask =
    (std::filesystem::path(HOLOWALK_SOURCE_DIR) / "tests/params/data/tiny-task.toml").string();

protocols::SegmentMeasurement Active(
    double d_target, double t_total, double t_taken, bool fell,
    protocols::WalkDirection direction = protocols::WalkDirection::kNone) {
  protocols::SegmentMeasurement m;
  m.d_target_m = d_target;
  m.duration_s = t_total;
  m.t_taken_s = t_taken;
  m.reached = t_taken < t_total;
  m.fell = fell;
  m.direction = direction;
  m.d_moved_m = std::abs(d_target) + 0.1;
  return m;
}

protocols::SegmentMeasurement Stop(double d_moved, bool fell) {
  protocols::SegmentMeasurement m;
  m.stop = true;
  m.duration_s = 1.5;
  m.t_taken_s = 1.5;
  m.d_moved_m = d_moved;
  m.fell = fell;
  return m;
}

}  // namespace

TEST_CASE("Equations 1 and 2 on hand-computed numbers") {
  // Equation 1: reached a 2 m target in 3.5 s of 7: 2 * 7 / 3.5 = 4.
  CHECK(params::TargetReward(2.0, 7.0, 3.5, false) == Approx(4.0));
  // ... and fell on the way: 4 - 5.
  CHECK(params::TargetReward(2.0, 7.0, 3.5, true) == Approx(-1.0));
  // Not reached: t_taken = t_total, the reward is the distance gained.
  CHECK(params::TargetReward(1.2, 7.0, 7.0, false) == Approx(1.2));
  // Walking away from the target is negative.
  CHECK(params::TargetReward(-0.3, 2.0, 2.0, false) == Approx(-0.3));
  // Equation 2: -d_moved - F_fall.
  CHECK(params::StopReward(0.3, false) == Approx(-0.3));
  CHECK(params::StopReward(0.3, true) == Approx(-5.3));
}

TEST_CASE("scoring a course: every segment (goToTarget) and the modified task (Section 6)") {
  using D = protocols::WalkDirection;
  const std::vector<protocols::SegmentMeasurement> segments = {
      Active(2.0, 7.0, 3.5, false, D::kForward),   // +4
      Active(1.0, 7.0, 7.0, true, D::kBackward),   // 1 - 5 = -4
      Active(0.5, 7.0, 7.0, false, D::kSideways),  // 0.5
      Active(0.8, 2.0, 1.0, false),                // 1.6
      Stop(0.2, false),                            // -0.2
      Stop(0.4, true),                             // -5.4
  };
  const auto course =
      params::ScoreCourse(segments, params::RewardRule::kCourse, params::InitialRewardWeights());
  CHECK(course.fitness == Approx(4.0 - 4.0 + 0.5 + 1.6 - 0.2 - 5.4));
  REQUIRE(course.segment_rewards.size() == 6);
  CHECK(course.segment_rewards[1] == Approx(-4.0));

  params::RewardWeights w{0.5, 0.3, 0.2};
  const auto modified = params::ScoreCourse(segments, params::RewardRule::kModified, w);
  // Positive terms of the three walks, without their fall penalties.
  CHECK(modified.modified.directional.forward_m == Approx(4.0));
  CHECK(modified.modified.directional.backward_m == Approx(1.0));
  CHECK(modified.modified.directional.sideways_m == Approx(0.5));
  // Negative rewards: two falls and both stop targets' movement; the other active target counts
  // for nothing.
  CHECK(modified.modified.negative == Approx(-5.0 - 5.0 - 0.2 - 0.4));
  const double expected = 0.5 * 4.0 + 0.3 * 1.0 + 0.2 * 0.5 + (7.0 / 124.1) * (-10.6);
  CHECK(modified.fitness == Approx(expected));
}

TEST_CASE("every shipped task file loads, defaults are the paper's 14 parameters") {
  const auto names = params::ListTomlStems(params::ShippedDir(params::ParamsKind::kTask));
  CHECK(names.size() >= 8);
  for (const auto& name : names) {
    INFO(name);
    const auto task = params::LoadTask(name);
    CHECK(task.parameters.size() == 14);
    for (size_t i = 0; i < task.parameters.size(); ++i)
      CHECK(task.parameters[i].key == agent::walk::kPaperOptimisedKeys[i]);
    // The holonomic Section 6 tasks learn on course v2 (pure-direction weighted walks), the
    // others (FaceForward's turn-toward task included) on course v1.
    const bool holonomic_modified = task.reward == params::RewardRule::kModified &&
                                    task.policy == agent::behavior::TaskPolicy::kHolonomic;
    if (task.course) CHECK(task.course->label == (holonomic_modified ? "course v2" : "course v1"));
  }
  // The three holonomic Section 6 tasks differ only in their reward weighting: the same
  // parameters, bounds (v2) and initial step sizes, start set, course, trials and budget.
  // (FaceForward keeps course v1 and bounds v1: its course v2 run within bounds v2 fell in every
  // backward speed trial; runs/learn/faceforward-v2/README.md.)
  const auto dynamic = params::LoadTask("dynamicRewards");
  for (const char* name : {"dynamicAvgRewards", "staticRewards"}) {
    INFO(name);
    const auto task = params::LoadTask(name);
    CHECK(task.start_set == dynamic.start_set);
    CHECK(task.trials == dynamic.trials);
    CHECK(task.population == dynamic.population);
    CHECK(task.generations == dynamic.generations);
    REQUIRE(task.course);
    CHECK(task.course->label == "course v2");
    REQUIRE(task.parameters.size() == dynamic.parameters.size());
    for (size_t i = 0; i < task.parameters.size(); ++i) {
      INFO(task.parameters[i].key);
      CHECK(task.parameters[i].lo == dynamic.parameters[i].lo);
      CHECK(task.parameters[i].hi == dynamic.parameters[i].hi);
      CHECK(task.parameters[i].step == dynamic.parameters[i].step);
    }
  }
  // Bounds v2 reach where UT Austin Villa's released sets lie (negative shift_y, step heights
  // above 60 mm, f_g below -0.3), which bounds v1 excluded.
  for (const auto& parameter : dynamic.parameters) {
    INFO(parameter.key);
    if (parameter.key == "shift_y_mm") CHECK(parameter.lo <= -45.0);
    if (parameter.key == "step_height_mm") CHECK(parameter.hi >= 100.0);
    if (parameter.key == "fraction_on_ground") CHECK(parameter.lo <= -0.79);
  }
  const auto go = params::LoadTask("goToTarget");  // case-insensitive name
  CHECK(go.reward == params::RewardRule::kCourse);
  CHECK(go.start_set == "initial");
  CHECK(params::LoadTask("sprint").start_set == "goToTarget");
  CHECK(params::LoadTask("positioning").poses >= 1);
  CHECK(params::LoadTask("dynamicAvgRewards").weighting ==
        params::RewardWeighting::kDynamicAverage);
  CHECK(params::LoadTask("faceForward").policy == agent::behavior::TaskPolicy::kTurnToward);
  CHECK(params::LoadTask("staticRewards").policy == agent::behavior::TaskPolicy::kHolonomic);
  CHECK_THROWS_WITH(params::LoadTask("gotoTargt"),
                    Catch::Contains("goToTarget") || Catch::Contains("gototarget"));
}

TEST_CASE("task files are checked strictly") {
  const std::string head =
      "[task]\nname = \"t\"\ndescription = \"\"\nscenario = \"sprint\"\nreward = \"distance\"\n"
      "policy = \"holonomic\"\nrole = \"sprint\"\nstart = \"initial\"\ntrials = 1\n"
      "population = 4\ngenerations = 1\nseed = 1\n[optimise]\nkeys = [\"max_step_x_mm\"]\n"
      "[optimise.max_step_x_mm]\nlo = 10.0\nhi = 100.0\n";
  CHECK_NOTHROW(params::ParseTask(head + "step = 5.0\n", "ok"));
  CHECK_THROWS_WITH(params::ParseTask(head + "stpe = 5.0\n", "bad"), Catch::Contains("step"));
  CHECK_THROWS_WITH(params::ParseTask(head + "step = 5.0\n[task2]\nx = 1\n", "bad"),
                    Catch::Contains("task2"));
  // A derived key cannot be optimised (DESIGN 6.4).
  std::string derived = head + "step = 5.0\n";
  derived.replace(derived.find("keys = [\"max_step_x_mm\"]"), 24, "keys = [\"fraction_in_air\"]");
  CHECK_THROWS_WITH(params::ParseTask(derived, "bad"), Catch::Contains("derived"));
}

TEST_CASE("a candidate vector writes delta to three keys and derives f_a and f_m") {
  const auto task = params::LoadTask("goToTarget");
  const auto initial = params::LoadParameterSet("initial").walk;
  auto values = params::CandidateVector(task, initial);
  REQUIRE(values.size() == 14);
  CHECK(params::ApplyCandidate(task, initial, values) == initial);  // initial obeys the rules
  const auto index = [&](const std::string& key) {
    const auto keys = task.Keys();
    return static_cast<size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin());
  };
  values[index("step_change_x")] = 0.2;
  values[index("fraction_on_ground")] = 0.1;
  values[index("fraction_still")] = 0.3;
  const auto walk = params::ApplyCandidate(task, initial, values);
  CHECK(walk.step_change_x == 0.2);
  CHECK(walk.step_change_y == 0.2);
  CHECK(walk.step_change_turn == 0.2);
  CHECK(walk.fraction_in_air == Approx(0.8));
  CHECK(walk.fraction_moving == Approx(0.4));
  CHECK(walk.foot_separation_mm == initial.foot_separation_mm);  // not optimised: kept
}

TEST_CASE("re-running a candidate with its recorded seed reproduces its fitness exactly") {
  const auto task = params::LoadTask(kTinyTask);
  params::EvaluationJob job;
  job.task = kTinyTask;
  job.values = params::NamedValues(
      task, params::CandidateVector(task, params::LoadParameterSet("initial").walk));
  job.seed = 424242;
  job.trials = 2;
  job.weights = params::RewardWeights{0.2, 0.5, 0.3};
  const auto first = params::Evaluate(task, job);
  REQUIRE(first.status == "ok");
  REQUIRE(first.seeds.size() == 2);
  CHECK(first.seeds[0] != first.seeds[1]);
  // Through the JSON formats, as a worker would see it.
  const auto job_again = params::JobFromJson(params::JobToJson(job, task));
  const auto again = params::RecordFromJson(params::RecordToJson(params::Evaluate(job_again)));
  CHECK(again.fitness == first.fitness);
  CHECK(again.rewards == first.rewards);
  CHECK(again.seeds == first.seeds);
  // The record's fitness is the weighted trial mean.
  CHECK(first.fitness == params::WeightedFitness(first.rewards, job.weights));
  // Another seed, another start-pose jitter, another fitness.
  job.seed = 424243;
  CHECK(params::Evaluate(task, job).fitness != first.fitness);
}

TEST_CASE("candidates that cannot be evaluated score as falling on every segment") {
  const auto task = params::LoadTask("goToTarget");
  params::EvaluationJob job;
  job.task = "goToTarget";
  job.seed = 1;
  job.trials = 3;
  const auto failed = params::AllFallenRecord(task, job, "failed", "killed by SIGKILL");
  const auto n = static_cast<double>(task.course->segments.size());
  CHECK(failed.fitness == Approx(-5.0 * n));
  CHECK(failed.falls == 3 * static_cast<int>(n));
  const auto modified = params::LoadTask("staticRewards");
  const auto failed_modified = params::AllFallenRecord(modified, job, "failed", "timeout");
  CHECK(failed_modified.fitness == Approx((7.0 / 124.1) * (-5.0 * n)));
  CHECK(failed_modified.rewards.directional == params::DirectionalRewards{});
  // An invalid candidate (err_max <= err_norm) is scored the same way, not a crash.
  const auto tiny = params::LoadTask(kTinyTask);
  auto walk = params::LoadParameterSet("initial").walk;
  walk.com_error_max_mm = walk.com_error_normal_mm - 1;
  job.task = kTinyTask;
  job.trials = 1;
  job.values = params::NamedValues(tiny, params::CandidateVector(tiny, walk));
  const auto invalid = params::Evaluate(tiny, job);
  CHECK(invalid.status == "invalid");
  CHECK(invalid.fitness == params::AllFallenRecord(tiny, job, "failed", "").fitness);
  CHECK(invalid.fitness < 0);
}

TEST_CASE("a candidate on a bound of its task is reported with the bound") {
  const auto task = params::ParseTask(
      "[task]\nname = \"t\"\ndescription = \"\"\nscenario = \"sprint\"\nreward = \"distance\"\n"
      "policy = \"holonomic\"\nrole = \"sprint\"\nstart = \"initial\"\ntrials = 1\n"
      "population = 4\ngenerations = 1\nseed = 1\n[optimise]\n"
      "keys = [\"max_step_x_mm\", \"shift_y_mm\", \"step_height_mm\"]\n"
      "[optimise.max_step_x_mm]\nlo = 10.0\nhi = 200.0\nstep = 20.0\n"
      "[optimise.shift_y_mm]\nlo = 0.0\nhi = 60.0\nstep = 8.0\n"
      "[optimise.step_height_mm]\nlo = 5.0\nhi = 60.0\nstep = 8.0\n",
      "bounds");
  // 2% of each range: 3.8 mm, 1.2 mm, 1.1 mm.
  CHECK(params::ParametersAtBounds(task, {100.0, 30.0, 30.0}).empty());
  CHECK(params::ParametersAtBounds(task, {13.9, 1.3, 58.8}).empty());
  const auto contacts = params::ParametersAtBounds(task, {100.0, 0.5, 59.0});
  REQUIRE(contacts.size() == 2);
  CHECK(contacts[0].key == "shift_y_mm");
  CHECK(contacts[0].at_lo);
  CHECK(contacts[1].key == "step_height_mm");
  CHECK_FALSE(contacts[1].at_lo);
  CHECK(params::DescribeBoundContacts(contacts) ==
        "shift_y_mm 0.5 at its lower bound 0 (0 .. 60), step_height_mm 59 at its upper bound 60 "
        "(5 .. 60)");
  CHECK(params::ParametersAtBounds(task, {200.0, 30.0, 30.0}, 0.0).size() == 1);
  CHECK_THROWS(params::ParametersAtBounds(task, {1.0}));
}
