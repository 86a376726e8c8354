#pragma once
// What the execution back-ends run and hand back: a job (a worker command line plus its stdin
// text), its result in one of four outcomes (DESIGN 7's failure classes), and the interface both
// back-ends implement (exec/worker_pool.h here, exec/slurm.h on a cluster). A campaign builds its
// jobs once and gets its results through the same callback, on its own thread, whichever runs
// them; exec/backend.h picks the back-end.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace exec {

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

struct PoolSummary {
  int ok = 0;
  int physics = 0;
  int failed = 0;
  int cancelled = 0;
  int not_started = 0;   ///< jobs never launched because of the stop flag
  int skipped = 0;       ///< jobs dropped unstarted by the local pool's `skip` hook
  bool stopped = false;  ///< the stop flag ended the run
};

/// Runs a list of jobs and hands back each result as it ends; both back-ends implement it.
class JobRunner {
 public:
  using ResultCallback = std::function<void(const JobResult&)>;

  virtual ~JobRunner() = default;
  /// Runs every job and calls `on_result` once per finished job, in completion order, on this
  /// thread. Returns when all are done or the stop flag ended the run. If `on_result` throws,
  /// the jobs in flight are ended and the exception propagates.
  virtual PoolSummary Run(const std::vector<WorkerJob>& jobs, const ResultCallback& on_result) = 0;
};

}  // namespace exec
