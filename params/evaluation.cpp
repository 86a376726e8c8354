#include "params/evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "core/text.h"
#include "params/parameter_set.h"
#include "protocols/course.h"
#include "protocols/tasks.h"

namespace params {

namespace {

using nlohmann::json;

/// One trial's scored outcome, before averaging.
struct ScoredTrial {
  uint64_t seed = 0;
  TrialRewards rewards;
  bool physics_failure = false;
  std::string error;
  double simulated_s = 0;
};

std::vector<std::string> SegmentNames(const Task& task) {
  std::vector<std::string> names;
  switch (task.scenario) {
    case TaskScenario::kCourse:
      for (const auto& s : task.course->segments) names.push_back(s.name);
      break;
    case TaskScenario::kSprint:
      names.push_back("sprint");
      break;
    case TaskScenario::kDriveBall:
      for (int k = 0; k < task.poses; ++k) names.push_back(fmt::format("pose-{}", k + 1));
      break;
  }
  return names;
}

EvaluationRecord BaseRecord(const Task& task, const EvaluationJob& job) {
  EvaluationRecord r;
  r.generation = job.generation;
  r.index = job.index;
  r.task = task.name;
  r.task_hash = task.content_hash;
  r.course = task.course ? task.course->label : "";
  r.profile = std::string(referee::ProfileName(job.profile));
  r.seed = job.seed;
  r.trials = job.trials;
  for (int t = 0; t < job.trials; ++t) r.seeds.push_back(TrialSeed(job.seed, t));
  r.weights = job.weights;
  r.segments = SegmentNames(task);
  r.falls_per_segment.assign(r.segments.size(), 0);
  return r;
}

void Aggregate(const Task& task, const std::vector<ScoredTrial>& trials, EvaluationRecord& r) {
  const double n = static_cast<double>(trials.size());
  double fitness_sum = 0;
  CandidateRewards sum;
  for (const auto& t : trials) {
    fitness_sum += t.rewards.fitness;
    sum.directional.forward_m += t.rewards.modified.directional.forward_m;
    sum.directional.backward_m += t.rewards.modified.directional.backward_m;
    sum.directional.sideways_m += t.rewards.modified.directional.sideways_m;
    sum.negative += t.rewards.modified.negative;
    for (size_t s = 0; s < t.rewards.segment_fell.size() && s < r.falls_per_segment.size(); ++s) {
      if (t.rewards.segment_fell[s]) {
        ++r.falls_per_segment[s];
        ++r.falls;
      }
    }
    if (t.physics_failure) ++r.physics_failures;
    r.simulated_s += t.simulated_s;
    r.per_trial.push_back(
        {t.seed, t.rewards.fitness, t.physics_failure, t.error, t.rewards.segment_rewards});
  }
  r.rewards.directional.forward_m = sum.directional.forward_m / n;
  r.rewards.directional.backward_m = sum.directional.backward_m / n;
  r.rewards.directional.sideways_m = sum.directional.sideways_m / n;
  r.rewards.negative = sum.negative / n;
  r.fitness = task.reward == RewardRule::kModified ? WeightedFitness(r.rewards, r.weights)
                                                   : fitness_sum / n;
}

/// Scores per-pose or sprint outcomes (one reward per segment).
TrialRewards ScoreSegments(std::vector<double> rewards, std::vector<bool> fell) {
  TrialRewards out;
  for (double v : rewards) out.fitness += v;
  out.segment_rewards = std::move(rewards);
  out.segment_fell = std::move(fell);
  return out;
}

ScoredTrial AllFallenTrial(const Task& task, uint64_t seed, const RewardWeights& weights) {
  ScoredTrial t;
  t.seed = seed;
  switch (task.scenario) {
    case TaskScenario::kCourse:
      t.rewards = ScoreCourse(protocols::AllFallenSegments(*task.course), task.reward, weights);
      break;
    case TaskScenario::kSprint:
      t.rewards = ScoreSegments({0.0}, {true});
      break;
    case TaskScenario::kDriveBall:
      t.rewards = ScoreSegments(std::vector<double>(static_cast<size_t>(task.poses), -kFallPenalty),
                                std::vector<bool>(static_cast<size_t>(task.poses), true));
      break;
  }
  return t;
}

json WeightsJson(const RewardWeights& w) {
  return json{{"forward", w.forward}, {"backward", w.backward}, {"sideways", w.sideways}};
}

RewardWeights WeightsFrom(const json& j) {
  RewardWeights w;
  w.forward = j.at("forward").get<double>();
  w.backward = j.at("backward").get<double>();
  w.sideways = j.at("sideways").get<double>();
  return w;
}

}  // namespace

std::map<std::string, double> NamedValues(const Task& task, const std::vector<double>& values) {
  const auto keys = task.Keys();
  HOLOWALK_CHECK(keys.size() == values.size(), "{} values for {} keys", values.size(), keys.size());
  std::map<std::string, double> out;
  for (size_t i = 0; i < keys.size(); ++i) out[keys[i]] = values[i];
  return out;
}

uint64_t TrialSeed(uint64_t candidate_seed, int trial) {
  return core::DeriveSeed(core::DeriveSeed(candidate_seed, "trial"), static_cast<uint64_t>(trial));
}

json JobToJson(const EvaluationJob& job, const Task& task) {
  json j;
  j["task"] = job.task;
  if (!job.task_hash.empty()) j["task_hash"] = job.task_hash;
  if (job.values) {
    json values = json::object();
    HOLOWALK_CHECK(job.values->size() == task.parameters.size(), "{} values for task {}'s {} keys",
                   job.values->size(), task.name, task.parameters.size());
    for (const auto& [key, value] : *job.values) values[key] = value;
    j["values"] = values;
  }
  if (job.set_text) j["set"] = *job.set_text;
  j["seed"] = job.seed;
  j["trials"] = job.trials;
  j["profile"] = std::string(referee::ProfileName(job.profile));
  j["weights"] = WeightsJson(job.weights);
  j["generation"] = job.generation;
  j["index"] = job.index;
  return j;
}

EvaluationJob JobFromJson(const json& j) {
  EvaluationJob job;
  try {
    if (!j.is_object()) throw core::UsageError("the job must be a JSON object");
    static const std::vector<std::string> kKeys = {"task",       "task_hash", "values",  "set",
                                                   "seed",       "trials",    "profile", "weights",
                                                   "generation", "index"};
    for (const auto& [key, value] : j.items()) {
      if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
        throw core::UsageError("unknown job field `{}`{}; accepted: {}", key,
                               core::DidYouMean(key, kKeys), core::Join(kKeys, ", "));
    }
    job.task = j.at("task").get<std::string>();
    if (j.contains("task_hash")) job.task_hash = j.at("task_hash").get<std::string>();
    if (j.contains("set")) job.set_text = j.at("set").get<std::string>();
    if (j.contains("values")) {
      job.values.emplace();
      for (const auto& [key, value] : j.at("values").items()) {
        if (!value.is_number()) throw core::UsageError("job `values.{}` is not a number", key);
        (*job.values)[key] = value.get<double>();
      }
    }
    job.seed = j.at("seed").get<uint64_t>();
    job.trials = j.value("trials", 1);
    if (job.trials < 1) throw core::UsageError("job `trials` = {} must be at least 1", job.trials);
    job.profile = referee::ProfileByName(j.value("profile", std::string("fast")));
    if (j.contains("weights")) job.weights = WeightsFrom(j.at("weights"));
    job.generation = j.value("generation", -1);
    job.index = j.value("index", -1);
  } catch (const json::exception& e) {
    throw core::UsageError("malformed evaluation job: {}", e.what());
  }
  if (job.values.has_value() == job.set_text.has_value())
    throw core::UsageError("an evaluation job gives exactly one of `values` and `set`");
  return job;
}

namespace {
// The job's values in the task's key order; every key present, no other.
std::vector<double> ValuesFor(const Task& task, const std::map<std::string, double>& values) {
  std::vector<double> out;
  std::vector<std::string> problems;
  const auto keys = task.Keys();
  for (const auto& key : keys) {
    const auto it = values.find(key);
    if (it == values.end()) {
      problems.push_back(fmt::format("`values` lacks `{}`", key));
      continue;
    }
    out.push_back(it->second);
  }
  for (const auto& [key, value] : values)
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      problems.push_back(fmt::format("`values` has `{}`, which task {} does not optimise{}", key,
                                     task.name, core::DidYouMean(key, keys)));
  if (!problems.empty()) throw core::UsageError("evaluation job: {}", core::Join(problems, "; "));
  return out;
}
}  // namespace

json RecordToJson(const EvaluationRecord& r) {
  json trials = json::array();
  for (const auto& t : r.per_trial)
    trials.push_back(json{{"seed", t.seed},
                          {"fitness", t.fitness},
                          {"physics_failure", t.physics_failure},
                          {"error", t.error},
                          {"segment_rewards", t.segment_rewards}});
  return json{{"generation", r.generation},
              {"index", r.index},
              {"task", r.task},
              {"task_hash", r.task_hash},
              {"course", r.course},
              {"profile", r.profile},
              {"seed", r.seed},
              {"seeds", r.seeds},
              {"trials", r.trials},
              {"status", r.status},
              {"problem", r.problem},
              {"fitness", r.fitness},
              {"directional",
               {{"forward_m", r.rewards.directional.forward_m},
                {"backward_m", r.rewards.directional.backward_m},
                {"sideways_m", r.rewards.directional.sideways_m}}},
              {"negative", r.rewards.negative},
              {"weights", WeightsJson(r.weights)},
              {"segments", r.segments},
              {"falls_per_segment", r.falls_per_segment},
              {"falls", r.falls},
              {"physics_failures", r.physics_failures},
              {"ground_truth", true},
              {"per_trial", trials},
              {"simulated_s", r.simulated_s},
              {"wall_s", r.wall_s}};
}

EvaluationRecord RecordFromJson(const json& j) {
  EvaluationRecord r;
  try {
    r.generation = j.at("generation").get<int>();
    r.index = j.at("index").get<int>();
    r.task = j.at("task").get<std::string>();
    r.task_hash = j.at("task_hash").get<std::string>();
    r.course = j.at("course").get<std::string>();
    r.profile = j.at("profile").get<std::string>();
    r.seed = j.at("seed").get<uint64_t>();
    r.seeds = j.at("seeds").get<std::vector<uint64_t>>();
    r.trials = j.at("trials").get<int>();
    r.status = j.at("status").get<std::string>();
    r.problem = j.at("problem").get<std::string>();
    r.fitness = j.at("fitness").get<double>();
    const auto& d = j.at("directional");
    r.rewards.directional.forward_m = d.at("forward_m").get<double>();
    r.rewards.directional.backward_m = d.at("backward_m").get<double>();
    r.rewards.directional.sideways_m = d.at("sideways_m").get<double>();
    r.rewards.negative = j.at("negative").get<double>();
    r.weights = WeightsFrom(j.at("weights"));
    r.segments = j.at("segments").get<std::vector<std::string>>();
    r.falls_per_segment = j.at("falls_per_segment").get<std::vector<int>>();
    r.falls = j.at("falls").get<int>();
    r.physics_failures = j.at("physics_failures").get<int>();
    for (const auto& t : j.at("per_trial"))
      r.per_trial.push_back({t.at("seed").get<uint64_t>(), t.at("fitness").get<double>(),
                             t.at("physics_failure").get<bool>(), t.at("error").get<std::string>(),
                             t.at("segment_rewards").get<std::vector<double>>()});
    r.simulated_s = j.at("simulated_s").get<double>();
    r.wall_s = j.at("wall_s").get<double>();
  } catch (const json::exception& e) {
    throw core::RuntimeError("malformed evaluation record: {}", e.what());
  }
  return r;
}

agent::behavior::TaskWalkSets TaskSets(const Task& task, const agent::walk::WalkParams& candidate) {
  auto fixed = [&](const char* role) -> std::optional<agent::walk::WalkParams> {
    const auto it = task.fixed.find(role);
    if (it == task.fixed.end()) return std::nullopt;
    return LoadParameterSet(it->second).walk;
  };
  agent::behavior::TaskWalkSets sets;
  sets.go_to_target = candidate;
  switch (task.role) {
    case agent::behavior::TaskSetRole::kGoToTarget:
      sets.sprint = fixed("sprint");
      sets.positioning = fixed("positioning");
      break;
    case agent::behavior::TaskSetRole::kSprint:
      if (auto g = fixed("goToTarget")) sets.go_to_target = *g;
      sets.sprint = candidate;
      sets.positioning = fixed("positioning");
      break;
    case agent::behavior::TaskSetRole::kPositioning:
      if (auto g = fixed("goToTarget")) sets.go_to_target = *g;
      sets.sprint = fixed("sprint");
      sets.positioning = candidate;
      break;
  }
  return sets;
}

agent::walk::WalkParams CandidateWalk(const Task& task, const EvaluationJob& job) {
  if (job.set_text) return ParseParameterSet(*job.set_text, "job `set`").walk;
  HOLOWALK_CHECK(job.values.has_value(), "job without values or set");
  return ApplyCandidate(task, LoadParameterSet(task.start_set).walk, ValuesFor(task, *job.values));
}

EvaluationRecord AllFallenRecord(const Task& task, const EvaluationJob& job,
                                 const std::string& status, const std::string& problem) {
  EvaluationRecord r = BaseRecord(task, job);
  r.status = status;
  r.problem = problem;
  std::vector<ScoredTrial> trials;
  for (uint64_t seed : r.seeds) trials.push_back(AllFallenTrial(task, seed, job.weights));
  Aggregate(task, trials, r);
  return r;
}

EvaluationRecord Evaluate(const Task& task, const EvaluationJob& job,
                          const RunObserverFactory& observe) {
  auto watch = [&](const std::string& run) {
    return observe ? observe(run) : std::function<void(const referee::Simulation&)>();
  };
  const auto wall_start = std::chrono::steady_clock::now();
  const agent::walk::WalkParams candidate = CandidateWalk(task, job);
  const auto problems = agent::walk::ValidateWalk(candidate);
  if (!problems.empty()) {
    auto r = AllFallenRecord(task, job, "invalid", core::Join(problems, "; "));
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return r;
  }
  const agent::behavior::TaskWalkSets sets = TaskSets(task, candidate);
  EvaluationRecord r = BaseRecord(task, job);
  std::vector<ScoredTrial> trials;
  for (uint64_t seed : r.seeds) {
    ScoredTrial t;
    t.seed = seed;
    switch (task.scenario) {
      case TaskScenario::kCourse: {
        protocols::CourseRunConfig config;
        config.profile = job.profile;
        config.seed = seed;
        config.policy = task.policy;
        config.observer = watch(fmt::format("course run, seed {}", seed));
        const auto run = protocols::RunCourse(*task.course, config, sets);
        t.rewards = ScoreCourse(run.segments, task.reward, job.weights);
        t.physics_failure = run.physics_failure;
        t.error = run.error;
        t.simulated_s = run.simulated_s;
        break;
      }
      case TaskScenario::kSprint: {
        protocols::SprintConfig config;
        config.profile = job.profile;
        config.seed = seed;
        config.walk_s = task.seconds;
        config.observer = watch(fmt::format("sprint, seed {}", seed));
        const auto run = protocols::RunSprint(config, candidate);
        const double distance = run.physics_failure ? 0.0 : run.distance_m;
        t.rewards = ScoreSegments({distance}, {run.falls > 0 || run.physics_failure});
        t.physics_failure = run.physics_failure;
        t.error = run.error;
        t.simulated_s = run.simulated_s;
        break;
      }
      case TaskScenario::kDriveBall: {
        std::vector<double> rewards;
        std::vector<bool> fell;
        for (int k = 0; k < task.poses; ++k) {
          protocols::DriveBallConfig config;
          config.profile = job.profile;
          config.seed = core::DeriveSeed(seed, static_cast<uint64_t>(k));
          config.policy = task.policy;
          config.seconds = task.seconds;
          config.observer = watch(fmt::format("drive ball pose {}, seed {}", k + 1, config.seed));
          const auto run = protocols::RunDriveBall(config, sets);
          rewards.push_back(run.progress_m - kFallPenalty * run.falls);
          fell.push_back(run.falls > 0);
          if (run.physics_failure) {
            // The evaluation ends: this and every remaining pose score as falls.
            t.physics_failure = true;
            t.error = run.error;
            rewards.back() = -kFallPenalty;
            for (int rest = k + 1; rest < task.poses; ++rest) {
              rewards.push_back(-kFallPenalty);
              fell.push_back(true);
            }
            break;
          }
          t.simulated_s += run.simulated_s;
        }
        t.rewards = ScoreSegments(std::move(rewards), std::move(fell));
        break;
      }
    }
    trials.push_back(std::move(t));
  }
  Aggregate(task, trials, r);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

EvaluationRecord Evaluate(const EvaluationJob& job, const RunObserverFactory& observe) {
  const Task task = LoadTask(job.task);
  if (!job.task_hash.empty() && job.task_hash != task.content_hash)
    throw core::UsageError(
        "task `{}` has content hash {}, the job expects {}: the task file changed since the run "
        "started; restore it or start a new run",
        job.task, task.content_hash, job.task_hash);
  return Evaluate(task, job, observe);
}

}  // namespace params
