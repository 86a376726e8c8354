#pragma once
// One candidate's evaluation on a learning task: the job a worker (`holowalk evaluate`) reads on
// stdin and the record it prints on stdout, both JSON, and the in-process evaluation itself.
//
// Job:
//   {"task": "goToTarget",             // task name or path (params/task.h)
//    "task_hash": "0123abcd...",       // optional: the task file's content hash; a mismatch is
//                                      //   a usage error (the file changed under a run)
//    "values": {"max_step_x_mm": 61.2, ...},  // the task's optimised keys, written into the
//                                      //   task's start set (params::ApplyCandidate) ...
//    "set": "<parameter-set TOML>",    // ... or a whole set as text (exactly one of the two)
//    "seed": 1234,                     // the candidate's seed; trial t uses DeriveSeed(seed, t)
//    "trials": 2,
//    "profile": "fast",                // fast | faithful
//    "weights": {"forward": 0.33, "backward": 0.33, "sideways": 0.33},  // modified reward only;
//                                      //   default 1/3 each
//    "generation": 0, "index": 3}      // optional, echoed back
//
// Record: {"generation", "index", "task", "task_hash", "course", "profile", "seed", "seeds",
//   "trials", "status" ("ok" | "invalid" | "failed"), "fitness", "directional" {forward_m,
//   backward_m, sideways_m}, "negative", "weights", "segments" (names), "falls_per_segment"
//   (trials in which each segment fell), "falls", "physics_failures", "ground_truth": true,
//   "per_trial" [{seed, fitness, physics_failure, error, segment_rewards}], "simulated_s",
//   "wall_s", "problem"}.
// A physics failure inside a trial is part of the record (that trial's remaining segments score
// as falls, DESIGN 6.4), never a crash. A candidate whose values fail the walk's sanity checks
// (e.g. err_max <= err_norm) is "invalid" and scores as falling on every segment; so does a
// "failed" one (infrastructure failure after retries, made by the learner: FailedRecord).
//
// Fitness: the mean over trials of each trial's score (params/task.h); for the modified reward
// it is WeightedFitness of the trial-mean directional and negative rewards with the job's
// weights. The same job (same seed, same build) gives the same record, bit for bit in its
// numbers (wall time aside).

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "params/task.h"
#include "referee/physics_profile.h"

namespace referee {
class Simulation;
}

namespace params {

struct EvaluationJob {
  std::string task;       ///< name or path
  std::string task_hash;  ///< optional check
  /// The optimised keys' values (every task key, no other), written into the start set.
  std::optional<std::map<std::string, double>> values;
  std::optional<std::string> set_text;
  uint64_t seed = 0;
  int trials = 1;
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFast;
  RewardWeights weights;
  int generation = -1;
  int index = -1;
};

struct EvaluationRecord {
  int generation = -1;
  int index = -1;
  std::string task;
  std::string task_hash;
  std::string course;  ///< course label, if any
  std::string profile;
  uint64_t seed = 0;
  std::vector<uint64_t> seeds;  ///< per trial
  int trials = 0;
  std::string status = "ok";  ///< ok | invalid | failed
  std::string problem;        ///< why invalid or failed
  double fitness = 0;
  CandidateRewards rewards;  ///< trial means (modified reward's terms; zero otherwise)
  RewardWeights weights;
  std::vector<std::string> segments;
  std::vector<int> falls_per_segment;
  int falls = 0;             ///< fallen segments over all trials
  int physics_failures = 0;  ///< trials cut short by a physics failure
  struct Trial {
    uint64_t seed = 0;
    double fitness = 0;
    bool physics_failure = false;
    std::string error;
    std::vector<double> segment_rewards;
  };
  std::vector<Trial> per_trial;
  double simulated_s = 0;
  double wall_s = 0;
};

/// Values keyed by the task's optimised keys, from a vector in task.Keys() order.
std::map<std::string, double> NamedValues(const Task& task, const std::vector<double>& values);

/// The seed of trial `t` of a candidate.
uint64_t TrialSeed(uint64_t candidate_seed, int trial);

nlohmann::json JobToJson(const EvaluationJob& job, const Task& task);
/// Parses a job; malformed input is a usage error naming the field.
EvaluationJob JobFromJson(const nlohmann::json& json);
nlohmann::json RecordToJson(const EvaluationRecord& record);
/// Parses a record (throws core::Error on malformed input).
EvaluationRecord RecordFromJson(const nlohmann::json& json);

/// The walk sets of the agent under test: the candidate in the task's role, the fixed sets in
/// theirs.
agent::behavior::TaskWalkSets TaskSets(const Task& task, const agent::walk::WalkParams& candidate);
/// The candidate's walk parameters from a job (values over the start set, or the set text).
agent::walk::WalkParams CandidateWalk(const Task& task, const EvaluationJob& job);

/// Watches the runs of an evaluation (replays): called as each run (a course run, a sprint, a
/// drive-ball pose) starts, with a label such as "trial 1 (seed ...)"; returns the observer called
/// after every cycle of that run.
using RunObserverFactory =
    std::function<std::function<void(const referee::Simulation&)>(const std::string& run)>;

/// Runs the evaluation in this process.
EvaluationRecord Evaluate(const Task& task, const EvaluationJob& job,
                          const RunObserverFactory& observe = nullptr);
/// Loads the job's task (checking its hash) and evaluates.
EvaluationRecord Evaluate(const EvaluationJob& job, const RunObserverFactory& observe = nullptr);

/// The record of a candidate that could not be evaluated: every segment of every trial fell,
/// nothing moved, scored by the task's arithmetic (DESIGN 6.4). `status` "failed" or "invalid".
EvaluationRecord AllFallenRecord(const Task& task, const EvaluationJob& job,
                                 const std::string& status, const std::string& problem);

}  // namespace params
