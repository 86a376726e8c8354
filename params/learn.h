#pragma once
// `holowalk learn`: CMA-ES on a learning task (DESIGN 6.3-6.4, 7). Each generation's candidates
// are evaluated by worker processes (`holowalk evaluate`, params/evaluation.h) through
// exec::WorkerPool with a deadline; a candidate whose worker fails for infrastructure reasons
// after its retries scores as falling on every segment. After each generation one SQLite
// transaction stores the optimiser state (Cmaes::Serialize), every candidate (values, seed,
// status, fitness, directional rewards, record), the generation's summary, the best so far and
// the reward weights (used, next, and `recorded` for Figure 5). Interrupted runs resume from the
// last committed generation with the same command: the state is restored bit-exactly, so the
// run ends exactly as an uninterrupted one would (same build). A finished run says so.
//
// Seeds: candidate i of generation g has seed DeriveSeed(DeriveSeed(DeriveSeed(run seed,
// "learn/candidates"), g), i); its trials derive from it (params::TrialSeed). CMA-ES draws from
// the run seed's own stream (params/cmaes.h).
//
// Schema (user_version 1):
//   learn_run(id = 1, task, task_origin, task_hash, task_text, course, course_hash, scenario,
//             reward, weighting, policy, role, start_set, start_hash, keys, population,
//             generations, trials, seed, profile, build, ground_truth, created_at)
//   learn_generation(generation, cmaes_state, weights_{fw,bw,sw} (used), next_{fw,bw,sw},
//             recorded_{fw,bw,sw}, best_fitness, mean_fitness, best_so_far_fitness,
//             best_so_far_generation, best_so_far_values, sigma, evaluations, failed, invalid,
//             physics, wall_s, committed_at)
//   learn_candidate(generation, idx, seed, status, fitness, record_fitness, forward_m,
//             backward_m, sideways_m, negative, falls, physics_failures, attempts, values,
//             record)

#include <atomic>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "exec/backend.h"
#include "core/sqlite.h"
#include "params/cmaes.h"
#include "params/reward_weights.h"
#include "params/task.h"
#include "referee/physics_profile.h"

namespace params {

struct LearnConfig {
  std::string task;  ///< name or path
  // Overrides of the task file (flags).
  std::optional<RewardWeighting> weighting;
  std::optional<int> population;
  std::optional<int> generations;
  std::optional<int> trials;
  std::optional<uint64_t> seed;
  std::optional<std::string> start;  ///< starting set
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFast;
  std::string db_path = "holowalk-learn.db";
  std::string out_path;   ///< empty: no parameter-set file
  int jobs = 0;           ///< 0: the number of hardware threads
  double deadline_s = 0;  ///< per evaluation attempt; 0: from the simulated time
  int max_attempts = 3;
  /// The worker command line: {holowalk executable, "evaluate"}; the job goes to stdin.
  std::vector<std::string> worker_argv;
  std::string build;  ///< version string for provenance
  const std::atomic<bool>* stop = nullptr;
  /// Testing hook: raise SIGKILL right after committing this generation (1-based count).
  std::optional<int> kill_after_generations;
  double progress_interval_s = 10.0;
  /// Back-end (exec/backend.h): local (the worker pool, `jobs` at once) or Slurm (each
  /// generation's evaluations as one array job; result files in the results directory, by
  /// default DB.results, keyed "gen-G-cand-I"). The records, and so the run, are the same
  /// either way. A resume takes the finished evaluations of the interrupted generation from
  /// their files.
  exec::BackendOptions backend;
};

struct LearnSummary {
  bool already_finished = false;  ///< nothing was left to do
  bool interrupted = false;       ///< the stop flag ended it; the partial generation is dropped
  int resumed_from = 0;           ///< generations already committed when this session started
  int generations_done = 0;
  int generations_total = 0;
  int64_t evaluations = 0;
  double best_fitness = 0;
  int best_generation = -1;
  std::vector<double> best_values;
};

/// Resolves the task with the overrides (flags win over the file).
Task ResolveTask(const LearnConfig& config);

/// The CMA-ES configuration of a task (start set's values, bounds, step sizes, seed).
CmaesConfig CmaesConfigFor(const Task& task, const agent::walk::WalkParams& start);

/// The seed of candidate `index` of generation `generation`.
uint64_t CandidateSeed(uint64_t run_seed, int generation, int index);

/// Creates the learning store's tables in `db`, or upgrades an older store to the newest schema
/// (the one above); a store already at it is left alone. RunLearn calls it; tests call it to
/// write small stores without running CMA-ES.
void CreateLearnSchema(core::Database& db);

/// Runs (or resumes, or reports as finished) a learning run; progress and summaries on `log`.
LearnSummary RunLearn(const LearnConfig& config, std::ostream& log);

/// Writes the best set of a learning store as a parameter-set file with provenance in [meta].
void WriteBestSet(const std::string& db_path, const std::string& out_path);

}  // namespace params
