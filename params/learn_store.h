#pragma once
// The learning store: one SQLite file per learning run, and its one owner. `holowalk learn`
// writes it (the run, each committed generation with its candidates, in one transaction per
// generation) and resumes from it; the learning report and `--out` read it. Nothing else knows
// its schema.
//
// Schema (user_version 2):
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
//   learn_fixed_set(role, set_name, set_hash)     (version 2: the sets a task keeps fixed)

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/sqlite.h"
#include "params/reward_weights.h"

namespace params {

struct Task;
struct ParameterSet;

/// The run a store holds (learn_run): what is learned, from what, and how.
struct LearnRunRecord {
  std::string task, task_origin, task_hash, task_text;
  std::optional<std::string> course, course_hash;  ///< label and hash; none without a course
  std::string scenario, reward, weighting, policy, role;
  std::string start_set, start_hash, keys;  ///< keys: the optimised keys, comma-separated
  int population = 0, generations = 0, trials = 0;
  std::uint64_t seed = 0;
  std::string profile, build, created_at;
};

/// A set the task keeps fixed, by role (Final's other roles).
struct FixedSet {
  std::string name, hash;
  bool operator==(const FixedSet&) const = default;
};
using FixedSets = std::map<std::string, FixedSet>;

/// One committed generation (learn_generation).
struct GenerationRecord {
  int generation = 0;  ///< from 0
  std::string cmaes_state;
  RewardWeights used, next;
  std::optional<RewardWeights> recorded;  ///< what the dynamic rule chose (Figure 5)
  double best_fitness = 0, mean_fitness = 0, best_so_far_fitness = 0;
  int best_so_far_generation = 0;
  std::string best_so_far_values;  ///< JSON object key -> value
  double sigma = 0;
  std::int64_t evaluations = 0;
  int failed = 0, invalid = 0, physics = 0;
  double wall_s = 0;
  std::string committed_at;
};

/// One candidate of a generation (learn_candidate).
struct CandidateRecord {
  int index = 0;
  std::uint64_t seed = 0;
  std::string status;
  double fitness = 0, record_fitness = 0;  ///< the learner's (weighted) and the worker's
  double forward_m = 0, backward_m = 0, sideways_m = 0, negative = 0;
  int falls = 0, physics_failures = 0, attempts = 0;
  std::string values_json, record;
};

/// Where a resume starts: the last committed generation's optimiser state and next weights.
struct LearnCheckpoint {
  int generations_done = 0;
  std::string cmaes_state;
  RewardWeights next;
};

class LearnStore {
 public:
  /// Opens (creating it if needed) a store to learn into, at the newest schema.
  static LearnStore OpenForWriting(const std::string& path);
  /// Opens a store read-only. Usage errors name the file and say what `what_reads` expected: a
  /// missing file, a file without a learning run (saying what it holds instead).
  static LearnStore OpenForReading(const std::string& path, const std::string& what_reads);

  /// The run, if one was started.
  std::optional<LearnRunRecord> Run();
  FixedSets ReadFixedSets();
  /// Why `wanted` cannot resume the stored run ("task hash: stored X, now Y"), one line per
  /// difference; empty when it can. A store from before version 2 with no fixed sets recorded
  /// accepts any (the caller records them: RecordFixedSets).
  std::vector<std::string> ResumeConflicts(const LearnRunRecord& wanted,
                                           const FixedSets& fixed_now);
  /// True when the store recorded no fixed sets although the run has some (a legacy store).
  bool LacksFixedSets(const FixedSets& fixed_now);

  /// Starts the run (with its fixed sets), in one transaction.
  void CreateRun(const LearnRunRecord& run, const FixedSets& fixed);
  void RecordFixedSets(const FixedSets& fixed);
  /// The number of generations the run is to have (a resume may change it; CMA-ES may stop it).
  void SetPlannedGenerations(int generations);

  std::optional<LearnCheckpoint> LastCheckpoint();
  std::vector<GenerationRecord> Generations();
  /// Commits one generation and its candidates in one transaction.
  void AppendGeneration(const GenerationRecord& generation,
                        const std::vector<CandidateRecord>& candidates);

  /// A [meta] provenance sentence for the best set: task, seed, budget, fitness, build.
  std::string Provenance();

  /// Rewrites the run's recorded hashes that denote `task` and `start` (and the fixed sets as the
  /// shipped files are now) with their canonical ones (params/learn_hashes.h); one line each.
  std::vector<std::string> MigrateHashes(const Task& task, const ParameterSet& start);

  const std::string& path() const { return db_.path(); }

 private:
  explicit LearnStore(core::Database db) : db_(std::move(db)) {}
  core::Database db_;
};

/// Creates the learning store's tables in `db`, or upgrades an older store to the newest schema
/// (the one above); a store already at it is left alone. Tests call it to write small stores
/// without running CMA-ES.
void CreateLearnSchema(core::Database& db);

}  // namespace params
