// holowalk learn: CMA-ES on a learning task through worker processes, with SQLite checkpoints
// and resume (DESIGN 6.3-6.4, 7, 9; params/learn.h).

#include <fmt/format.h>

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/backend_flags.h"
#include "app/commands.h"
#include "app/flag_ranges.h"
#include "params/limits.h"
#include "league/limits.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "params/learn.h"
#include "referee/physics_profile.h"

namespace app {
namespace {

struct LearnOptions {
  std::string task;
  std::string rewards;
  std::optional<int> population;
  std::optional<int> generations;
  std::optional<int> trials;
  std::optional<uint64_t> seed;
  std::string start;
  std::string profile = "fast";
  std::string db = "holowalk-learn.db";
  std::string out;
  int jobs = 0;
  double deadline_s = 0;
  int attempts = 3;
  BackendFlags backend;
};

void RunLearnCommand(const LearnOptions& o) {
  params::LearnConfig config;
  config.task = o.task;
  if (!o.rewards.empty())
    config.weighting =
        params::ParseRewardWeighting(o.rewards == "dynamic-avg" ? "dynamic-average" : o.rewards);
  config.population = o.population;
  config.generations = o.generations;
  config.trials = o.trials;
  config.seed = o.seed;
  if (!o.start.empty()) config.start = o.start;
  config.profile = referee::ProfileByName(o.profile);
  config.db_path = o.db;
  config.out_path = o.out;
  if (o.jobs < 0) throw core::UsageError("--jobs {} must be 0 (all cores) or positive", o.jobs);
  config.jobs = o.jobs;
  if (o.deadline_s < 0) throw core::UsageError("--deadline {} must not be negative", o.deadline_s);
  config.deadline_s = o.deadline_s;
  if (o.attempts < 1) throw core::UsageError("--attempts {} must be at least 1", o.attempts);
  config.max_attempts = o.attempts;
  // The worker is this very executable (resolved now, so a rebuilt binary mid-run is noticed
  // by the task hash checks rather than silently mixed).
  config.worker_argv = {SelfExecutable(), "evaluate"};
  config.build = VersionString();
  config.backend = BackendFrom(o.backend);
  config.stop = &ScopedStopSignals::flag();
  // The first SIGINT/SIGTERM stops the run: the evaluations in flight are cancelled, the partial
  // generation is dropped and the same command resumes from the last committed one. A second
  // signal ends the process at once (ScopedStopSignals); committed generations stay either way.
  params::LearnSummary summary;
  {
    ScopedStopSignals signals;
    summary = params::RunLearn(config, std::cerr);
  }
  if (summary.interrupted)
    throw core::RuntimeError("learn interrupted; run the same command to resume");
  // A best candidate on a bound suggests the optimum lies beyond it: say so (and which).
  std::vector<params::BoundContact> at_bounds;
  if (!summary.best_values.empty())
    at_bounds = params::ParametersAtBounds(params::ResolveTask(config), summary.best_values);
  if (!at_bounds.empty())
    fmt::print(stderr,
               "learn: the best candidate lies at a bound of its task: {}; the optimum may lie "
               "beyond (widen the bounds in the task file to let CMA-ES look)\n",
               params::DescribeBoundContacts(at_bounds));
  std::string keys;
  for (const auto& c : at_bounds) keys += fmt::format("{}\"{}\"", keys.empty() ? "" : ", ", c.key);
  fmt::print(
      "{{\"generations\": {}, \"evaluations\": {}, \"best_fitness\": {}, "
      "\"best_generation\": {}, \"finished_before\": {}, \"at_bounds\": [{}]}}\n",
      summary.generations_done, summary.evaluations, summary.best_fitness,
      summary.best_generation + 1, summary.already_finished ? "true" : "false", keys);
}

void AddLearn(CLI::App& root) {
  static LearnOptions o;
  auto* cmd = root.add_subcommand(
      "learn", "Learn a walk parameter set with CMA-ES on a task (checkpointed; resumable)");
  cmd->add_option("--task", o.task, "Task name (params/tasks) or file")->required();
  cmd->add_option("--rewards", o.rewards,
                  "Reward weighting of the modified goToTarget task: static, dynamic, dynamic-avg");
  cmd->add_option("--population", o.population, "CMA-ES population (overrides the task)")
      ->check(RangeCheck(params::kPopulationRange, "CMA-ES population"));
  cmd->add_option("--generations", o.generations, "Generations (overrides the task)")
      ->check(RangeCheck(params::kGenerationsRange));
  cmd->add_option("--trials", o.trials, "Trials per candidate (overrides the task)")
      ->check(RangeCheck(params::kTrialsRange, "trials per candidate"));
  cmd->add_option("--seed", o.seed, "Run seed (overrides the task)");
  cmd->add_option("--start", o.start, "Starting parameter set (overrides the task)");
  cmd->add_option("--profile", o.profile, "Physics profile: fast or faithful")
      ->capture_default_str();
  cmd->add_option("--db", o.db, "Checkpoint store (SQLite); the same --db resumes")
      ->capture_default_str();
  cmd->add_option("--out", o.out, "Write the best set as a parameter-set file");
  cmd->add_option("--jobs", o.jobs, "Concurrent evaluations (0: the number of cores)")
      ->capture_default_str()
      ->check(RangeCheck(params::kJobsRange, "0: one per core"));
  cmd->add_option("--deadline", o.deadline_s,
                  "Seconds per evaluation attempt (0: from the simulated time)")
      ->check(RangeCheck(params::kDeadlineSecondsRange, "0: from the simulated time"));
  cmd->add_option("--attempts", o.attempts, "Attempts per evaluation for infrastructure failures")
      ->capture_default_str()
      ->check(RangeCheck(params::kAttemptsRange));
  AddBackendFlags(cmd, o.backend,
                  {"evaluations", "evaluation", "one array job per generation",
                   "the evaluation deadline"});
  cmd->callback([] { RunLearnCommand(o); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/30, AddLearn);

}  // namespace app
