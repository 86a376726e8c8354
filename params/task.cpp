#include "params/task.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "core/canonical_text.h"
#include "core/error.h"
#include "core/fields.h"
#include "core/hash.h"
#include "core/problems.h"
#include "core/text.h"
#include "params/course_file.h"
#include "params/limits.h"
#include "params/lookup.h"

namespace params {

namespace {

template <typename E, size_t N>
E ByName(std::string_view what, std::string_view name, const std::string& origin,
         const std::array<std::pair<std::string_view, E>, N>& table) {
  std::vector<std::string> names;
  for (const auto& [n, e] : table) {
    if (n == name) return e;
    names.emplace_back(n);
  }
  throw core::UsageError("{}: {} `{}` is not accepted{}; accepted: {}", origin, what, name,
                         core::DidYouMean(name, names), core::Join(names, ", "));
}

constexpr std::array<std::pair<std::string_view, TaskScenario>, 3> kScenarios = {{
    {"course", TaskScenario::kCourse},
    {"sprint", TaskScenario::kSprint},
    {"drive-ball", TaskScenario::kDriveBall},
}};
constexpr std::array<std::pair<std::string_view, RewardRule>, 4> kRules = {{
    {"course", RewardRule::kCourse},
    {"modified", RewardRule::kModified},
    {"distance", RewardRule::kDistance},
    {"ball-progress", RewardRule::kBallProgress},
}};
constexpr std::array<std::pair<std::string_view, agent::behavior::TaskSetRole>, 3> kRoles = {{
    {"goToTarget", agent::behavior::TaskSetRole::kGoToTarget},
    {"sprint", agent::behavior::TaskSetRole::kSprint},
    {"positioning", agent::behavior::TaskSetRole::kPositioning},
}};

std::string Origin(const core::Document& doc, const std::string& key) {
  const auto* e = doc.Find(key);
  return e ? e->origin : doc.source();
}

}  // namespace

std::string_view TaskScenarioName(TaskScenario scenario) {
  for (const auto& [n, e] : kScenarios)
    if (e == scenario) return n;
  return "?";
}

std::string_view RewardRuleName(RewardRule rule) {
  for (const auto& [n, e] : kRules)
    if (e == rule) return n;
  return "?";
}

std::string_view RoleName(agent::behavior::TaskSetRole role) {
  for (const auto& [n, e] : kRoles)
    if (e == role) return n;
  return "?";
}

agent::behavior::TaskSetRole RoleByName(std::string_view name) {
  return ByName("role", name, "set role", kRoles);
}

std::vector<std::string> Task::Keys() const {
  std::vector<std::string> keys;
  for (const auto& p : parameters) keys.push_back(p.key);
  return keys;
}

int Task::SegmentsPerTrial() const {
  switch (scenario) {
    case TaskScenario::kCourse:
      return course ? static_cast<int>(course->segments.size()) : 0;
    case TaskScenario::kSprint:
      return 1;
    case TaskScenario::kDriveBall:
      return poses;
  }
  return 0;
}

Task ParseTask(std::string_view text, const std::string& source) {
  const core::Document doc = core::Document::ParseToml(text, source);
  Task task;
  task.origin = source;
  task.content_hash = core::ContentHash(core::CanonicalText(doc, {"task.description"}));
  task.text_hash = core::ContentHash(text);
  std::vector<std::string> problems;
  auto attempt = core::ProblemCollector(problems);
  attempt([&] { task.name = doc.GetString("task.name"); });
  attempt([&] { task.description = doc.GetString("task.description"); });
  attempt([&] {
    task.scenario = ByName("scenario", doc.GetString("task.scenario"), Origin(doc, "task.scenario"),
                           kScenarios);
  });
  attempt([&] {
    task.reward =
        ByName("reward", doc.GetString("task.reward"), Origin(doc, "task.reward"), kRules);
  });
  attempt([&] { task.policy = agent::behavior::TaskPolicyByName(doc.GetString("task.policy")); });
  attempt([&] {
    task.role = ByName("role", doc.GetString("task.role"), Origin(doc, "task.role"), kRoles);
  });
  attempt([&] { task.start_set = doc.GetString("task.start"); });
  auto count = [&](const char* key, int& out, const core::Range& range) {
    attempt([&] {
      const int64_t v = doc.GetInt(key);
      if (auto p = core::RangeProblem(fmt::format("`{}`", key), static_cast<double>(v), range))
        throw core::UsageError("{}: {}", Origin(doc, key), *p);
      out = static_cast<int>(v);
    });
  };
  count("task.trials", task.trials, kTrialsRange);
  count("task.population", task.population, kPopulationRange);
  count("task.generations", task.generations, kGenerationsRange);
  attempt([&] { task.seed = static_cast<uint64_t>(doc.GetInt("task.seed")); });
  if (doc.Has("task.rewards")) {
    attempt([&] { task.weighting = ParseRewardWeighting(doc.GetString("task.rewards")); });
  }
  if (doc.Has("task.course")) attempt([&] { task.course_name = doc.GetString("task.course"); });
  if (doc.Has("task.seconds")) attempt([&] { task.seconds = doc.GetDouble("task.seconds"); });
  if (doc.Has("task.poses")) count("task.poses", task.poses, kPosesRange);
  for (const auto& role : doc.KeysUnder("fixed")) {
    attempt([&] {
      RoleByName(role);
      task.fixed[role] = doc.GetString("fixed." + role);
    });
  }

  // Scenario consistency.
  switch (task.scenario) {
    case TaskScenario::kCourse:
      if (task.course_name.empty()) {
        problems.push_back("a course task needs `task.course` (a course name or path)");
      } else {
        attempt([&] {
          std::string name = task.course_name;
          // A relative path is relative to the task file.
          if (name.find('/') != std::string::npos && !std::filesystem::path(name).is_absolute() &&
              source.find('/') != std::string::npos)
            name = (std::filesystem::path(source).parent_path() / name).string();
          task.course = params::LoadCourse(name);
        });
      }
      if (task.reward != RewardRule::kCourse && task.reward != RewardRule::kModified)
        problems.push_back(fmt::format("a course task's reward is course or modified, not {}",
                                       RewardRuleName(task.reward)));
      break;
    case TaskScenario::kSprint:
      if (task.seconds == 0) task.seconds = 10.0;
      if (task.reward != RewardRule::kDistance)
        problems.push_back("a sprint task's reward is distance");
      break;
    case TaskScenario::kDriveBall:
      if (task.seconds == 0) task.seconds = 15.0;
      if (task.reward != RewardRule::kBallProgress)
        problems.push_back("a drive-ball task's reward is ball-progress");
      break;
  }
  if (task.scenario != TaskScenario::kCourse && !task.course_name.empty())
    problems.push_back("`task.course` is only for course tasks");
  if (task.scenario != TaskScenario::kCourse) {
    if (auto p = core::RangeProblem("`task.seconds`", task.seconds, kTaskSecondsRange))
      problems.push_back(fmt::format("{}: {}", Origin(doc, "task.seconds"), *p));
  }
  if (task.reward != RewardRule::kModified && doc.Has("task.rewards"))
    problems.push_back("`task.rewards` (the reward weighting) is only for reward = \"modified\"");
  if (task.reward == RewardRule::kModified && task.course) {
    for (const auto d : {protocols::WalkDirection::kForward, protocols::WalkDirection::kBackward,
                         protocols::WalkDirection::kSideways}) {
      if (std::none_of(task.course->segments.begin(), task.course->segments.end(),
                       [&](const protocols::CourseSegment& s) { return s.direction == d; }))
        problems.push_back(fmt::format(
            "the modified reward needs a course segment with direction = \"{}\"; {} has none",
            protocols::WalkDirectionName(d), task.course_name));
    }
  }
  // The learned set's role must be one the switching uses; the other roles come from [fixed].
  const std::string learned(RoleName(task.role));
  if (task.fixed.count(learned))
    problems.push_back(fmt::format("[fixed] names `{}`, the role this task learns", learned));
  if (task.scenario == TaskScenario::kSprint && !task.fixed.empty())
    problems.push_back(
        "a sprint task learns one set in isolation (paper 5.2); it takes no [fixed]");
  if (task.scenario != TaskScenario::kSprint && task.role != agent::behavior::TaskSetRole::kGoToTarget &&
      !task.fixed.count("goToTarget"))
    problems.push_back("learning a sprint or positioning set needs [fixed] goToTarget");
  if (task.role == agent::behavior::TaskSetRole::kPositioning && !task.fixed.count("sprint"))
    problems.push_back("learning a positioning set needs [fixed] sprint (Final's switching)");

  // Optimised parameters.
  std::vector<std::string> keys;
  if (doc.Has("optimise.keys")) {
    attempt([&] { keys = doc.GetStringList("optimise.keys"); });
  } else {
    for (const auto k : agent::walk::kPaperOptimisedKeys) keys.emplace_back(k);
  }
  const auto walk_keys = agent::walk::WalkKeys();
  for (const auto& key : keys) {
    if (std::find(walk_keys.begin(), walk_keys.end(), key) == walk_keys.end()) {
      problems.push_back(fmt::format("optimise.keys: `{}` is not a walk parameter{}", key,
                                     core::DidYouMean(key, walk_keys)));
      continue;
    }
    if (std::count(keys.begin(), keys.end(), key) > 1) {
      problems.push_back(fmt::format("optimise.keys: `{}` is listed twice", key));
      continue;
    }
    for (const auto* derived :
         {"fraction_in_air", "fraction_moving", "step_change_y", "step_change_turn"}) {
      if (key == derived)
        problems.push_back(fmt::format(
            "optimise.keys: `{}` is derived (DESIGN 6.4: f_a = 1 - 2 f_g, f_m = 1 - 2 f_s, delta "
            "written to the three step_change keys); optimise its source instead",
            key));
    }
    OptimisedParameter p;
    p.key = key;
    const std::string prefix = "optimise." + key + ".";
    attempt([&] { p.lo = doc.GetDouble(prefix + "lo"); });
    attempt([&] { p.hi = doc.GetDouble(prefix + "hi"); });
    attempt([&] { p.step = doc.GetDouble(prefix + "step"); });
    if (!(p.lo < p.hi) || !std::isfinite(p.lo) || !std::isfinite(p.hi))
      problems.push_back(
          fmt::format("[optimise.{}] needs finite lo < hi (lo = {}, hi = {})", key, p.lo, p.hi));
    if (!(p.step > 0) || !std::isfinite(p.step))
      problems.push_back(fmt::format("[optimise.{}] `step` = {} must be positive", key, p.step));
    task.parameters.push_back(p);
  }
  if (keys.empty()) problems.push_back("optimise.keys is empty; nothing to learn");

  std::vector<std::string> known = {
      "task.name",   "task.description", "task.scenario",   "task.course",
      "task.reward", "task.rewards",     "task.policy",     "task.role",
      "task.start",  "task.trials",      "task.population", "task.generations",
      "task.seed",   "task.seconds",     "task.poses",      "optimise.keys"};
  for (const auto& k : walk_keys)
    for (const auto* f : {".lo", ".hi", ".step"}) known.push_back("optimise." + k + f);
  try {
    doc.RejectUnconsumed(known);
  } catch (const core::Error& e) {
    problems.push_back(e.what());
  }
  if (!problems.empty())
    throw core::UsageError("task {}:\n  {}", source, core::Join(problems, "\n  "));
  return task;
}

Task LoadTaskFile(const std::filesystem::path& path) {
  return ParseTask(ReadTextFile(path, "task file"), path.string());
}

Task LoadTask(const std::string& name_or_path) {
  return LoadTaskFile(FindParamsFile(ParamsKind::kTask, name_or_path));
}

agent::walk::WalkParams ApplyCandidate(const Task& task, const agent::walk::WalkParams& base,
                                       const std::vector<double>& values) {
  const auto keys = task.Keys();
  auto walk = core::FromVector(base, agent::walk::WalkFields(), keys, values);
  for (const auto& key : keys) {
    if (key == "step_change_x") walk.step_change_y = walk.step_change_turn = walk.step_change_x;
    if (key == "fraction_on_ground") walk.fraction_in_air = 1.0 - 2.0 * walk.fraction_on_ground;
    if (key == "fraction_still") walk.fraction_moving = 1.0 - 2.0 * walk.fraction_still;
  }
  return walk;
}

std::vector<double> CandidateVector(const Task& task, const agent::walk::WalkParams& walk) {
  return core::ToVector(walk, agent::walk::WalkFields(), task.Keys());
}

std::vector<BoundContact> ParametersAtBounds(const Task& task, const std::vector<double>& values,
                                             double margin) {
  HOLOWALK_CHECK(values.size() == task.parameters.size(), "{} values for {} task parameters",
                 values.size(), task.parameters.size());
  std::vector<BoundContact> out;
  for (size_t i = 0; i < values.size(); ++i) {
    const auto& p = task.parameters[i];
    const double band = margin * (p.hi - p.lo);
    const bool at_lo = values[i] <= p.lo + band;
    const bool at_hi = values[i] >= p.hi - band;
    if (at_lo || at_hi) out.push_back({p.key, values[i], p.lo, p.hi, at_lo});
  }
  return out;
}

std::string DescribeBoundContacts(const std::vector<BoundContact>& contacts) {
  std::string out;
  for (const auto& c : contacts) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{} {:.4g} at its {} bound {:g} ({:g} .. {:g})", c.key, c.value,
                       c.at_lo ? "lower" : "upper", c.at_lo ? c.lo : c.hi, c.lo, c.hi);
  }
  return out;
}

double TargetReward(double d_target_m, double t_total_s, double t_taken_s, bool fell) {
  HOLOWALK_CHECK(t_taken_s > 0 && t_total_s > 0, "t_taken {} t_total {}", t_taken_s, t_total_s);
  return d_target_m * t_total_s / t_taken_s - (fell ? kFallPenalty : 0.0);
}

double StopReward(double d_moved_m, bool fell) { return -d_moved_m - (fell ? kFallPenalty : 0.0); }

TrialRewards ScoreCourse(const std::vector<protocols::SegmentMeasurement>& segments, RewardRule rule,
                         const RewardWeights& weights) {
  HOLOWALK_CHECK(rule == RewardRule::kCourse || rule == RewardRule::kModified,
                 "ScoreCourse with reward {}", RewardRuleName(rule));
  TrialRewards out;
  double total = 0;
  for (const auto& s : segments) {
    const double reward = s.stop ? StopReward(s.d_moved_m, s.fell)
                                 : TargetReward(s.d_target_m, s.duration_s, s.t_taken_s, s.fell);
    out.segment_rewards.push_back(reward);
    out.segment_fell.push_back(s.fell);
    total += reward;
    // The modified task: positive terms of the three weighted walks; every fall penalty and
    // every stop target's -d_moved are negative rewards (params/reward_weights.h).
    const double positive =
        s.stop ? 0.0 : TargetReward(s.d_target_m, s.duration_s, s.t_taken_s, false);
    switch (s.direction) {
      case protocols::WalkDirection::kForward:
        out.modified.directional.forward_m = positive;
        break;
      case protocols::WalkDirection::kBackward:
        out.modified.directional.backward_m = positive;
        break;
      case protocols::WalkDirection::kSideways:
        out.modified.directional.sideways_m = positive;
        break;
      case protocols::WalkDirection::kNone:
        break;
    }
    if (s.fell) out.modified.negative -= kFallPenalty;
    if (s.stop) out.modified.negative -= s.d_moved_m;
  }
  out.fitness = rule == RewardRule::kCourse ? total : WeightedFitness(out.modified, weights);
  return out;
}

}  // namespace params
