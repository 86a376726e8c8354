#pragma once
// A pool of worker processes: runs jobs (a command line plus stdin text) N at a time, each in
// its own process group, and hands each result back through a callback in completion order, on
// the thread that called Run (so the caller, the only database writer, stores each as it ends).
//
// Deadlines are enforced by the pool's own loop (poll(2) on the pipes with a short timeout and
// non-blocking waitid), never by Boost's wait_for, which is unreliable in Boost 1.74 (DESIGN 7).
// A job past its deadline, a cancelled job, and anything a worker leaves behind in its process
// group are killed with SIGKILL to the whole group and reaped. No child outlives Run, even if
// the callback throws.
//
// Failure classes (DESIGN 7):
//   physics         exit status `physics_exit_code`, or a record the `is_physics_record` hook
//                   flags: final, never retried (deterministic for its seed)
//   infrastructure  killed by a signal, past the deadline, exit 0 without a record (or with one
//                   the `record_problem` hook rejects), an exit status listed in
//                   `infrastructure_exit_codes`, stdout over the size cap, or a failed launch:
//                   retried up to `max_attempts` in all, then reported as failed
//   other exits     (e.g. 2, a usage error in the command line): failed at once, not retried
//
// Linux only (prctl PR_SET_PDEATHSIG, waitid). Run one pool at a time in a process: Boost's
// launcher briefly holds a pipe without close-on-exec, which a fork in another thread could
// inherit. Workers inherit the environment and working directory.

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "exec/job.h"

namespace exec {

struct WorkerPoolConfig {
  int jobs = 0;                       ///< concurrent workers; 0: the number of hardware threads
  double default_deadline_s = 900.0;  ///< per attempt, for jobs that set none (may be infinity)
  int max_attempts = 3;               ///< total attempts for infrastructure failures (>= 1)
  int physics_exit_code = kWorkerExitPhysics;
  std::vector<int> infrastructure_exit_codes = {1};  ///< nonzero exits worth retrying
  /// Optional: true if a record (from an exit-0 worker) reports a physics failure.
  std::function<bool(std::string_view record)> is_physics_record;
  /// Optional: a non-empty message if the record of an exit-0 worker is unusable (does not
  /// parse, answers another job); such an attempt is an infrastructure failure and is retried.
  /// Checked before is_physics_record.
  std::function<std::string(const WorkerJob& job, std::string_view record)> record_problem;
  std::size_t stderr_tail_bytes = 4096;
  std::size_t max_record_bytes = std::size_t{64} << 20;  ///< stdout beyond this: infrastructure
  double poll_interval_s = 0.01;  ///< longest sleep of the loop between checks
  /// Optional stop flag (set from the caller's SIGINT handler): when it turns true, no new job
  /// starts, running ones are killed and reported as kCancelled, and Run returns.
  const std::atomic<bool>* stop = nullptr;
  /// Optional: asked just before a job's first attempt starts; true drops the job unstarted
  /// (no callback; counted in PoolSummary::skipped), e.g. the rest of a pairing a sequential
  /// test has decided. Jobs already running, and their retries, are not affected.
  std::function<bool(const WorkerJob& job)> skip;
};

class WorkerPool : public JobRunner {
 public:
  explicit WorkerPool(WorkerPoolConfig config);

  /// Runs every job and calls `on_result` once per finished job, in completion order, on this
  /// thread. Returns when all are done or the stop flag ended the run. If `on_result` throws,
  /// running workers are killed and reaped and the exception propagates.
  PoolSummary Run(const std::vector<WorkerJob>& jobs, const ResultCallback& on_result) override;

  const WorkerPoolConfig& config() const { return config_; }
  int jobs() const { return jobs_; }

 private:
  WorkerPoolConfig config_;
  int jobs_;
};

}  // namespace exec
