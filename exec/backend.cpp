#include "exec/backend.h"

#include <algorithm>
#include <utility>

#include "core/error.h"

namespace exec {

namespace {

constexpr std::pair<Backend, std::string_view> kBackendNames[] = {
    {Backend::kLocal, "local"},
    {Backend::kSlurm, "slurm"},
};

}  // namespace

std::string_view BackendName(Backend backend) {
  for (const auto& [b, name] : kBackendNames)
    if (b == backend) return name;
  return "?";
}

Backend ParseBackend(std::string_view name) {
  for (const auto& [backend, n] : kBackendNames)
    if (n == name) return backend;
  throw core::UsageError("--backend {} is not accepted; accepted: local, slurm", name);
}

void CheckBackendOptions(const BackendOptions& options) {
  if (options.slurm.max_running < 0)
    throw core::UsageError("--max-running {} is not accepted; >= 1, or 0 for no limit",
                           options.slurm.max_running);
  const auto positive = [](std::string_view flag, double value) {
    if (!(value > 0))
      throw core::UsageError("{} {} is not accepted; a positive number of seconds", flag, value);
  };
  positive("--slurm-poll-interval", options.poll_interval_s);
  positive("--slurm-status-interval", options.status_interval_s);
  if (!(options.lost_grace_s >= 0))
    throw core::UsageError("--slurm-lost-grace {} is not accepted; 0 or more seconds",
                           options.lost_grace_s);
  if (options.backend == Backend::kSlurm && options.task_runner.empty())
    throw core::UsageError("the Slurm back-end needs the holowalk executable for its tasks");
}

std::string DefaultResultsDir(const std::string& db_path) { return db_path + ".results"; }

std::string ResultsDir(const BackendOptions& options, const std::string& db_path) {
  return options.results_dir.empty() ? DefaultResultsDir(db_path) : options.results_dir;
}

WorkerPoolConfig LocalPoolConfig(const RunnerConfig& config) {
  WorkerPoolConfig c;
  c.jobs = config.jobs;
  c.default_deadline_s = config.default_deadline_s;
  c.max_attempts = std::max(1, config.max_attempts);
  c.record_problem = config.record_problem;
  c.stop = config.stop;
  c.skip = config.skip;
  return c;
}

SlurmPoolConfig SlurmPoolConfigFor(const BackendOptions& options, const RunnerConfig& config) {
  SlurmPoolConfig c;
  c.slurm = options.slurm;
  c.task_runner = options.task_runner;
  c.poll_interval_s = options.poll_interval_s;
  c.lost_grace_s = options.lost_grace_s;
  c.status_interval_s = options.status_interval_s;
  c.results_dir = config.results_dir;
  c.job_name = config.job_name;
  c.key_prefix = config.key_prefix;
  c.default_deadline_s = config.default_deadline_s;
  c.max_attempts = std::max(1, config.max_attempts);
  c.record_problem = config.record_problem;
  c.stop = config.stop;
  c.status = config.status;
  c.ledger = config.ledger;
  c.known = config.known;
  c.on_submitted = config.on_submitted;
  return c;
}

std::unique_ptr<JobRunner> MakeRunner(const BackendOptions& options, const RunnerConfig& config) {
  if (options.backend == Backend::kSlurm)
    return std::make_unique<SlurmPool>(SlurmPoolConfigFor(options, config));
  return std::make_unique<WorkerPool>(LocalPoolConfig(config));
}

}  // namespace exec
