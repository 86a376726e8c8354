#pragma once
// A Slurm back-end with the worker pool's interface (exec/job.h): the same jobs (a command line
// plus stdin text), the same failure classes and retries, the same results handed to a callback
// on the calling thread, which stays the only database writer (DESIGN 2, 7).
//
// How it runs a list of jobs:
//   1. Writes a manifest (JSON: every task's argv, stdin, deadline, key and job hash) and a
//      batch script under RESULTS/submit/, then submits one array job,
//      `sbatch --parsable --array=0-N%M [--partition P] [--time T] [extra...] SCRIPT`.
//   2. Each array task runs `TASK_RUNNER slurm-task MANIFEST` (RunSlurmTask): the same worker
//      the local pool runs, under the same deadline, its stdout and stderr captured; then it
//      writes one result file RESULTS/KEY.JOBID_INDEX.json (temp file, then rename: a reader
//      sees all of it or nothing), holding the worker's exit status or signal, its stdout
//      (the record) byte for byte, and the tail of its stderr.
//   3. The pool polls every `poll_interval_s` (0.2 s): result files first, then `squeue` for
//      the tasks still pending or running. A task gone from the queue that left no file (killed,
//      past Slurm's time limit, node failure; `scontrol -o show job` names its state) is an
//      infrastructure failure, like a crash. Failed attempts are resubmitted as a new array.
//   4. A set stop flag cancels every task in flight (`scancel`) and returns.
// Resume: jobs whose result file (matching job hash, final outcome) is already in RESULTS are
// delivered without running again; `known` tasks (ids the caller stored from `on_submitted`,
// both in SlurmPoolConfig) still queued or running are waited for, not resubmitted.
//
// Key of a job = key_prefix + tag (e.g. "game-12"); one file per attempt.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exec/job.h"

namespace exec {

/// What the user chooses about the cluster (flags and league files).
struct SlurmSettings {
  std::string partition;                 ///< sbatch --partition; empty: the cluster's default
  std::string time_limit;                ///< sbatch --time (e.g. "90", "2:00:00"); empty: from
                                         ///< the job deadline, rounded up to minutes, plus one
  int max_running = 0;                   ///< array throttle (`%N`); 0: no throttle
  std::vector<std::string> sbatch_args;  ///< extra sbatch options, e.g. {"--qos=long"}
};

/// One submitted attempt of a job.
struct SlurmTask {
  std::uint64_t tag = 0;
  int attempt = 1;
  std::string job_id;  ///< "ARRAYJOB_INDEX", e.g. "4711_3"
};

struct SlurmPoolConfig {
  SlurmSettings slurm;
  std::string results_dir;   ///< on a file system the compute nodes share
  std::string task_runner;   ///< executable serving `slurm-task` (this holowalk)
  std::string job_name = "holowalk";
  std::string key_prefix = "job-";
  double default_deadline_s = 900.0;  ///< per attempt, for jobs that set none
  int max_attempts = 3;
  int physics_exit_code = kWorkerExitPhysics;
  std::vector<int> infrastructure_exit_codes = {1};
  std::function<std::string(const WorkerJob& job, std::string_view record)> record_problem;
  double poll_interval_s = 0.2;
  /// A task gone from squeue without a result file counts as lost only after this long (a
  /// shared file system may show a new file late).
  double lost_grace_s = 3.0;
  const std::atomic<bool>* stop = nullptr;
  /// Called with a queue line ("slurm: 3 running, 12 pending, ...") every status_interval_s.
  std::function<void(const std::string& line)> status;
  double status_interval_s = 10.0;
  /// Also keep the submitted task ids in RESULTS/submitted.jsonl (one JSON line per task) and
  /// treat those of this key prefix as `known` on the next Run: for callers without a store
  /// of their own for them (learning keeps its store's schema as it is).
  bool ledger = false;
  /// Tasks submitted by an earlier session that may still be queued or running.
  std::vector<SlurmTask> known;
  /// Told of every new submission before it can finish (store the ids for a resume).
  std::function<void(const std::vector<SlurmTask>& tasks)> on_submitted;
};

class SlurmPool : public JobRunner {
 public:
  explicit SlurmPool(SlurmPoolConfig config);

  /// Runs every job on the cluster; see the file comment.
  PoolSummary Run(const std::vector<WorkerJob>& jobs, const ResultCallback& on_result) override;

  const SlurmPoolConfig& config() const { return config_; }

 private:
  SlurmPoolConfig config_;
};

/// A result file written by an array task.
struct SlurmResult {
  std::string path;
  std::string key;
  std::uint64_t tag = 0;
  int attempt = 0;
  std::string job_id;
  std::string job_hash;
  int exit_code = -1;    ///< -1 if the worker did not exit normally
  int term_signal = 0;
  bool timed_out = false;
  std::string launch_error;  ///< the worker could not be started
  double wall_s = 0.0;
  std::string record;        ///< the worker's stdout
  std::string stderr_tail;
};

/// Reads one result file (throws core::Error for one that is not a result file).
SlurmResult ReadSlurmResult(const std::string& path);
/// Every result file in `dir` whose key starts with `key_prefix`, sorted by path. Files that do
/// not parse are returned in `bad` (path: why).
std::vector<SlurmResult> ReadSlurmResults(const std::string& dir, const std::string& key_prefix,
                                          std::vector<std::string>* bad = nullptr);

/// The hash tying a result file to the job it answers (argv and stdin).
std::string SlurmJobHash(const WorkerJob& job);

/// The array task's side (`holowalk slurm-task MANIFEST`): runs task `index` of the manifest
/// (-1: SLURM_ARRAY_TASK_ID) and writes its result file. Returns the exit status for the task.
int RunSlurmTask(const std::string& manifest_path, int index);

/// A program's exit status and output (no shell involved).
struct ProgramOutput {
  int status = -1;  ///< exit status; 128 + signal; -1 if it could not start
  std::string out;
  std::string err;
};
ProgramOutput RunProgram(const std::vector<std::string>& argv);

/// `scancel` the given job ids (best effort; returns false if scancel failed).
bool CancelSlurmJobs(const std::vector<std::string>& job_ids);

}  // namespace exec
