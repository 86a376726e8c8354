#pragma once
// Where a campaign's jobs run: the back-end a user chose (`--backend local|slurm` and the Slurm
// settings beside it, exec::BackendOptions) and what the campaign asks of whichever runs them
// (exec::RunnerConfig: deadlines, retries, the record check, the stop flag). MakeRunner turns
// the two into one exec::JobRunner, the worker pool here or an array job on a Slurm cluster;
// callers see the same jobs, results and failure classes either way (DESIGN 2, 7).
//
//   exec::RunnerConfig config;
//   config.default_deadline_s = 600;
//   config.results_dir = exec::ResultsDir(options, db_path);
//   const auto runner = exec::MakeRunner(options, config);
//   runner->Run(jobs, [&](const exec::JobResult& r) { store.Write(r); });

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "exec/job.h"
#include "exec/slurm.h"
#include "exec/worker_pool.h"

namespace exec {

enum class Backend {
  kLocal,  ///< worker processes on this machine (exec::WorkerPool)
  kSlurm,  ///< an array job on a Slurm cluster (exec::SlurmPool)
};

std::string_view BackendName(Backend backend);  ///< "local", "slurm"
/// "local" or "slurm"; anything else is a usage error naming --backend and what is accepted.
Backend ParseBackend(std::string_view name);

/// What the user chose about where jobs run (flags; the same for leagues and learning).
struct BackendOptions {
  Backend backend = Backend::kLocal;
  SlurmSettings slurm;      ///< partition, time limit, throttle, extra sbatch options
  std::string results_dir;  ///< Slurm result files; empty: beside the store (ResultsDir)
  std::string task_runner;  ///< Slurm: the holowalk executable serving `slurm-task`
  double poll_interval_s = 0.2;
  double lost_grace_s = 3.0;
  double status_interval_s = 10.0;
};

/// Usage errors for options no back-end can run with (a negative throttle, a Slurm back-end
/// without its task runner, intervals that are not positive).
void CheckBackendOptions(const BackendOptions& options);

/// The Slurm results directory: the one given, else "DB.results" beside the store DB.
std::string ResultsDir(const BackendOptions& options, const std::string& db_path);
/// "DB.results": the default results directory of the store at `db_path`.
std::string DefaultResultsDir(const std::string& db_path);

/// What a campaign asks of the back-end that runs its jobs, whichever it is.
struct RunnerConfig {
  int jobs = 0;                       ///< local: concurrent workers; 0: one per hardware thread
  double default_deadline_s = 900.0;  ///< per attempt, for jobs that set none
  int max_attempts = 3;               ///< attempts in all for infrastructure failures (>= 1)
  /// A non-empty message if an exit-0 worker's record is unusable (retried like a crash).
  std::function<std::string(const WorkerJob& job, std::string_view record)> record_problem;
  const std::atomic<bool>* stop = nullptr;
  /// Local only: true drops a job unstarted (WorkerPoolConfig::skip).
  std::function<bool(const WorkerJob& job)> skip;
  // Slurm only.
  std::string job_name = "holowalk";
  std::string key_prefix = "job-";  ///< result-file keys: prefix + job tag
  std::string results_dir;          ///< where the array tasks leave their result files
  bool ledger = false;              ///< keep submitted task ids in the results directory
  std::vector<SlurmTask> known;     ///< tasks an earlier session submitted (see exec/slurm.h)
  std::function<void(const std::vector<SlurmTask>& tasks)> on_submitted;
  std::function<void(const std::string& line)> status;  ///< queue lines, now and then
};

/// The local pool's configuration for a campaign.
WorkerPoolConfig LocalPoolConfig(const RunnerConfig& config);
/// The Slurm pool's configuration: the user's settings and the campaign's needs, in one place.
SlurmPoolConfig SlurmPoolConfigFor(const BackendOptions& options, const RunnerConfig& config);

/// The back-end the options name, configured for the campaign.
std::unique_ptr<JobRunner> MakeRunner(const BackendOptions& options, const RunnerConfig& config);

}  // namespace exec
