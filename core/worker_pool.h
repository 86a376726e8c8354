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
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace core {

/// Exit status a worker uses for a physics failure (NaN, explosion) when it ends that way.
constexpr int kWorkerExitPhysics = 3;

struct WorkerJob {
  std::vector<std::string> argv;  ///< argv[0]: the program (a path, or a name looked up in PATH)
  std::string stdin_text;         ///< written to the worker's stdin, which is then closed
  double deadline_s = 0.0;        ///< wall-clock limit of one attempt; <= 0: the pool's default
  std::uint64_t tag = 0;          ///< the caller's id for the job (e.g. the game id); echoed back
};

enum class JobStatus {
  kOk,              ///< exit 0 with a record
  kPhysicsFailure,  ///< final physics failure; `record` holds whatever the worker printed
  kFailed,          ///< infrastructure failures on every attempt, or a non-retryable exit
  kCancelled,       ///< killed because the stop flag was set
};

std::string_view JobStatusName(JobStatus status);  ///< "ok", "physics", "failed", "cancelled"

struct JobResult {
  std::size_t index = 0;  ///< position of the job in the list given to Run
  std::uint64_t tag = 0;  ///< WorkerJob::tag
  JobStatus status = JobStatus::kFailed;
  int exit_code = -1;       ///< of the last attempt; -1 if it did not exit normally
  int term_signal = 0;      ///< signal that ended the last attempt (SIGKILL after a timeout)
  bool timed_out = false;   ///< the last attempt passed its deadline
  std::string record;       ///< the last attempt's stdout, byte for byte
  std::string stderr_tail;  ///< the last `stderr_tail_bytes` of the last attempt's stderr
  double wall_s = 0.0;      ///< wall time of the last attempt
  int attempts = 0;         ///< attempts made (launches, including failed launches)
  std::vector<std::string> failures;  ///< one line per failed attempt, e.g. "killed by SIGSEGV"
};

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

struct PoolSummary {
  int ok = 0;
  int physics = 0;
  int failed = 0;
  int cancelled = 0;
  int not_started = 0;   ///< jobs never launched because of the stop flag
  int skipped = 0;       ///< jobs dropped unstarted by the `skip` hook
  bool stopped = false;  ///< the stop flag ended the run
};

class WorkerPool {
 public:
  using ResultCallback = std::function<void(const JobResult&)>;

  explicit WorkerPool(WorkerPoolConfig config);

  /// Runs every job and calls `on_result` once per finished job, in completion order, on this
  /// thread. Returns when all are done or the stop flag ended the run. If `on_result` throws,
  /// running workers are killed and reaped and the exception propagates.
  PoolSummary Run(const std::vector<WorkerJob>& jobs, const ResultCallback& on_result);

  const WorkerPoolConfig& config() const { return config_; }
  int jobs() const { return jobs_; }

 private:
  WorkerPoolConfig config_;
  int jobs_;
};

}  // namespace core
