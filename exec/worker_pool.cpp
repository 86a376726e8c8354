#include "exec/worker_pool.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <boost/process/args.hpp>
#include <boost/process/child.hpp>
#include <boost/process/exe.hpp>
#include <boost/process/extend.hpp>
#include <boost/process/search_path.hpp>
#include <chrono>
#include <cmath>
#include <deque>
#include <list>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>

#include "core/error.h"

namespace exec {
namespace {

namespace bp = boost::process;
using Clock = std::chrono::steady_clock;

// How long to keep reading a finished worker's pipes after its group was killed: a process that
// left the group (setsid) could hold them open forever.
constexpr double kDrainLimitS = 1.0;
// A deadline at least this long (about 30 years, or infinity) means no deadline.
constexpr double kNoDeadlineS = 1e9;

double SecondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

std::string SignalName(int signal_number) {
  const char* abbrev = sigabbrev_np(signal_number);
  return abbrev ? fmt::format("SIG{}", abbrev) : fmt::format("signal {}", signal_number);
}

// An owned file descriptor.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept {
    if (this != &other) {
      Reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  ~UniqueFd() { Reset(); }
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  void Reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

struct Pipe {
  UniqueFd read_end;
  UniqueFd write_end;
};

// Both ends close on exec, so no worker inherits another worker's pipes (which would keep them
// from reaching end-of-file).
Pipe MakePipe() {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw core::RuntimeError("worker pool: pipe2 failed: {}", std::strerror(errno));
  }
  // If this process runs with stdin/stdout/stderr closed, a pipe could land on 0, 1 or 2 and be
  // overwritten by the child's own dup2 calls; move such ends above 2.
  for (int& fd : fds) {
    if (fd > STDERR_FILENO) continue;
    const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
    ::close(fd);
    fd = moved;
  }
  if (fds[0] < 0 || fds[1] < 0) {
    if (fds[0] >= 0) ::close(fds[0]);
    if (fds[1] >= 0) ::close(fds[1]);
    throw core::RuntimeError("worker pool: fcntl(F_DUPFD_CLOEXEC) failed: {}", std::strerror(errno));
  }
  return Pipe{UniqueFd(fds[0]), UniqueFd(fds[1])};
}

void SetNonBlocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL);
  ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}

// Runs in the forked child before exec: its own process group, killed if the pool's thread dies,
// the three pipes as stdin/stdout/stderr, default signal handling.
struct ChildSetup : bp::extend::handler {
  int stdin_fd;
  int stdout_fd;
  int stderr_fd;
  pid_t parent_pid;

  template <typename Executor>
  void on_exec_setup(Executor& exec) const {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent_pid) ::_exit(127);  // the parent died before prctl took effect
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGPIPE, SIG_DFL);
    ::signal(SIGINT, SIG_DFL);
    if (::dup2(stdin_fd, STDIN_FILENO) < 0 || ::dup2(stdout_fd, STDOUT_FILENO) < 0 ||
        ::dup2(stderr_fd, STDERR_FILENO) < 0) {
      exec.set_error(std::error_code(errno, std::system_category()), "dup2 failed");
    }
  }
};

// Writes to a pipe whose reader may have gone without raising SIGPIPE in this process.
ssize_t WriteNoSigpipe(int fd, const char* data, std::size_t size) {
  sigset_t pipe_set;
  sigset_t old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  ::pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  const bool was_pending = [&] {
    sigset_t pending;
    sigpending(&pending);
    return sigismember(&pending, SIGPIPE) == 1;
  }();
  const ssize_t n = ::write(fd, data, size);
  const int saved_errno = errno;
  if (n < 0 && saved_errno == EPIPE && !was_pending) {
    const timespec zero{0, 0};
    ::sigtimedwait(&pipe_set, nullptr, &zero);  // consume the SIGPIPE this write raised
  }
  ::pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  errno = saved_errno;
  return n;
}

enum class Ending { kNone, kTimeout, kCancel, kOverflow };

// One attempt in flight.
struct Attempt {
  std::size_t index = 0;
  int attempt = 1;
  pid_t pid = -1;
  UniqueFd in;
  UniqueFd out;
  UniqueFd err;
  std::size_t stdin_written = 0;
  std::string record;
  std::string stderr_text;
  Clock::time_point start;
  Clock::time_point deadline;
  Ending ending = Ending::kNone;  // why the pool killed it, if it did
};

// Waiting to run: a job and how many attempts it has used, with their failures.
struct Pending {
  std::size_t index = 0;
  int attempt = 1;
  std::vector<std::string> failures;
};

void KillGroup(pid_t pid) {
  // Only called while `pid` is unreaped, so its process-group id cannot have been reused.
  ::kill(-pid, SIGKILL);
}

// Reads what is available; returns false at end of file or on a hard error.
bool ReadAvailable(int fd, std::string& into) {
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) {
      into.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) return false;
    if (errno == EINTR) continue;
    return errno == EAGAIN || errno == EWOULDBLOCK;
  }
}

void TrimTail(std::string& text, std::size_t keep) {
  if (text.size() > 2 * keep + 4096) text.erase(0, text.size() - keep);
}

bool IsBlank(std::string_view text) {
  return text.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

// The pool's run loop over one list of jobs.
class Runner {
 public:
  Runner(const WorkerPoolConfig& config, int jobs, const std::vector<WorkerJob>& job_list,
         const WorkerPool::ResultCallback& on_result)
      : config_(config), max_running_(jobs), jobs_(job_list), on_result_(on_result) {
    for (std::size_t i = 0; i < jobs_.size(); ++i) queue_.push_back(Pending{i, 1, {}});
  }

  // Kills and reaps whatever still runs (the callback threw, or a system call failed).
  ~Runner() {
    for (Attempt& a : running_) KillGroup(a.pid);
    for (Attempt& a : running_) {
      int status = 0;
      while (::waitpid(a.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }

  PoolSummary Run() {
    while (!running_.empty() || (!queue_.empty() && !stopping_)) {
      CheckStop();
      while (!stopping_ && !queue_.empty() && static_cast<int>(running_.size()) < max_running_) {
        Pending next = std::move(queue_.front());
        queue_.pop_front();
        if (next.attempt == 1 && config_.skip && config_.skip(jobs_[next.index])) {
          ++summary_.skipped;
          continue;
        }
        Launch(std::move(next));
      }
      if (running_.empty()) continue;
      PollOnce();
      CheckDeadlines();
      ReapFinished();
    }
    summary_.not_started = static_cast<int>(queue_.size());
    summary_.stopped = stopping_;
    return summary_;
  }

 private:
  void CheckStop() {
    if (stopping_ || config_.stop == nullptr || !config_.stop->load()) return;
    stopping_ = true;
    for (Attempt& a : running_) {
      if (a.ending == Ending::kNone) a.ending = Ending::kCancel;
      KillGroup(a.pid);
    }
  }

  double DeadlineOf(const WorkerJob& job) const {
    return job.deadline_s > 0.0 ? job.deadline_s : config_.default_deadline_s;
  }

  void Launch(Pending pending) {
    const WorkerJob& job = jobs_[pending.index];
    const Clock::time_point start = Clock::now();
    std::string launch_error;
    std::optional<Attempt> attempt;
    if (job.argv.empty() || job.argv[0].empty()) {
      launch_error = "empty command line";
    } else {
      attempt = TryLaunch(job, launch_error);
    }
    if (!attempt) {
      // A launch failure counts as an attempt and an infrastructure failure.
      JobResult result = BaseResult(pending);
      result.wall_s = SecondsBetween(start, Clock::now());
      Retry(std::move(pending), std::move(result),
            fmt::format("could not start `{}`: {}", job.argv.empty() ? "" : job.argv[0],
                        launch_error));
      return;
    }
    attempt->index = pending.index;
    attempt->attempt = pending.attempt;
    attempt->start = start;
    const double deadline_s = DeadlineOf(job);
    // Deadlines beyond a few years are "none" (and would overflow the clock's duration).
    attempt->deadline = deadline_s < kNoDeadlineS
                            ? start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(deadline_s))
                            : Clock::time_point::max();
    failures_[pending.index] = std::move(pending.failures);
    running_.push_back(std::move(*attempt));
  }

  std::optional<Attempt> TryLaunch(const WorkerJob& job, std::string& error) {
    boost::filesystem::path program = job.argv[0];
    if (job.argv[0].find('/') == std::string::npos) {
      program = bp::search_path(job.argv[0]);
      if (program.empty()) {
        error = "not found in PATH";
        return std::nullopt;
      }
    }
    Pipe in = MakePipe();
    Pipe out = MakePipe();
    Pipe err = MakePipe();
    const std::vector<std::string> args(job.argv.begin() + 1, job.argv.end());
    std::error_code ec;
    ChildSetup setup;
    setup.stdin_fd = in.read_end.get();
    setup.stdout_fd = out.write_end.get();
    setup.stderr_fd = err.write_end.get();
    setup.parent_pid = ::getpid();
    bp::child child(bp::exe(program.string()), bp::args(args), setup, ec);
    if (ec || !child.valid()) {
      error = ec ? ec.message() : "unknown error";
      return std::nullopt;
    }
    // The pool reaps the child itself (waitid below), so Boost must not track it.
    const pid_t pid = child.id();
    child.detach();
    // Also set the group from this side: the child has exec'd, so this fails harmlessly with
    // EACCES; it matters only on systems where exec could precede the child's own setpgid.
    ::setpgid(pid, pid);
    Attempt a;
    a.pid = pid;
    a.in = std::move(in.write_end);
    a.out = std::move(out.read_end);
    a.err = std::move(err.read_end);
    SetNonBlocking(a.in.get());
    SetNonBlocking(a.out.get());
    SetNonBlocking(a.err.get());
    if (job.stdin_text.empty()) a.in.Reset();
    return a;
  }

  // Waits for I/O on every pipe for at most the poll interval or until the nearest deadline.
  void PollOnce() {
    std::vector<pollfd> fds;
    std::vector<std::pair<Attempt*, int>> owners;  // attempt and which stream: 0 in, 1 out, 2 err
    Clock::time_point nearest = Clock::time_point::max();
    for (Attempt& a : running_) {
      nearest = std::min(nearest, a.deadline);
      if (a.in.valid()) {
        fds.push_back(pollfd{a.in.get(), POLLOUT, 0});
        owners.emplace_back(&a, 0);
      }
      if (a.out.valid()) {
        fds.push_back(pollfd{a.out.get(), POLLIN, 0});
        owners.emplace_back(&a, 1);
      }
      if (a.err.valid()) {
        fds.push_back(pollfd{a.err.get(), POLLIN, 0});
        owners.emplace_back(&a, 2);
      }
    }
    double wait_s = config_.poll_interval_s;
    if (nearest != Clock::time_point::max()) {
      wait_s = std::min(wait_s, std::max(0.0, SecondsBetween(Clock::now(), nearest)));
    }
    const int timeout_ms = static_cast<int>(std::ceil(wait_s * 1000.0));
    if (fds.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return;
    }
    const int ready = ::poll(fds.data(), fds.size(), timeout_ms);
    if (ready <= 0) return;  // timeout, or EINTR (a signal: the loop checks the stop flag)
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      Attempt& a = *owners[i].first;
      switch (owners[i].second) {
        case 0:
          WriteStdin(a);
          break;
        case 1:
          ReadStdout(a);
          break;
        default:
          ReadStderr(a);
          break;
      }
    }
  }

  void WriteStdin(Attempt& a) {
    const std::string& text = jobs_[a.index].stdin_text;
    while (a.stdin_written < text.size()) {
      const ssize_t n =
          WriteNoSigpipe(a.in.get(), text.data() + a.stdin_written, text.size() - a.stdin_written);
      if (n > 0) {
        a.stdin_written += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
      break;  // EPIPE: the worker closed its stdin; what it does next decides the outcome
    }
    a.in.Reset();  // all written (or the reader left): the worker sees end of file
  }

  void ReadStdout(Attempt& a) {
    if (!ReadAvailable(a.out.get(), a.record)) a.out.Reset();
    if (a.record.size() > config_.max_record_bytes && a.ending == Ending::kNone) {
      a.ending = Ending::kOverflow;
      KillGroup(a.pid);
    }
  }

  void ReadStderr(Attempt& a) {
    if (!ReadAvailable(a.err.get(), a.stderr_text)) a.err.Reset();
    TrimTail(a.stderr_text, config_.stderr_tail_bytes);
  }

  void CheckDeadlines() {
    const Clock::time_point now = Clock::now();
    for (Attempt& a : running_) {
      if (a.ending == Ending::kNone && now >= a.deadline) {
        a.ending = Ending::kTimeout;
        KillGroup(a.pid);
      }
    }
  }

  // Finds attempts whose leader has exited (without reaping it yet), kills what is left of
  // their group, drains their pipes, reaps them and hands them on.
  void ReapFinished() {
    for (auto it = running_.begin(); it != running_.end();) {
      siginfo_t info{};
      const int rc =
          ::waitid(P_PID, static_cast<id_t>(it->pid), &info, WEXITED | WNOHANG | WNOWAIT);
      // ECHILD: someone else reaped it (SIGCHLD set to SIG_IGN, or a stray waitpid(-1)).
      const bool lost = rc != 0 && errno == ECHILD;
      if (!lost && (rc != 0 || info.si_pid == 0)) {
        ++it;
        continue;
      }
      std::optional<int> status;
      if (!lost) {
        KillGroup(it->pid);  // stragglers (grandchildren) die with the leader
        Drain(*it);
        int wait_status = 0;
        while (::waitpid(it->pid, &wait_status, 0) < 0 && errno == EINTR) {
        }
        status = wait_status;
      } else {
        Drain(*it);
      }
      Attempt finished = std::move(*it);
      it = running_.erase(it);
      Finish(std::move(finished), status);
    }
  }

  void Drain(Attempt& a) {
    a.in.Reset();
    const Clock::time_point limit = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                       std::chrono::duration<double>(kDrainLimitS));
    while ((a.out.valid() || a.err.valid()) && Clock::now() < limit) {
      pollfd fds[2];
      nfds_t count = 0;
      if (a.out.valid()) fds[count++] = pollfd{a.out.get(), POLLIN, 0};
      if (a.err.valid()) fds[count++] = pollfd{a.err.get(), POLLIN, 0};
      if (::poll(fds, count, 10) <= 0) continue;
      if (a.out.valid()) ReadStdout(a);
      if (a.err.valid()) ReadStderr(a);
    }
    a.out.Reset();
    a.err.Reset();
  }

  JobResult BaseResult(const Pending& pending) const {
    JobResult result;
    result.index = pending.index;
    result.tag = jobs_[pending.index].tag;
    result.attempts = pending.attempt;
    result.failures = pending.failures;
    return result;
  }

  // `status` is the wait status, or empty if the worker was reaped behind the pool's back.
  void Finish(Attempt a, std::optional<int> status) {
    Pending pending{a.index, a.attempt, std::move(failures_[a.index])};
    JobResult result = BaseResult(pending);
    result.wall_s = SecondsBetween(a.start, Clock::now());
    result.record = std::move(a.record);
    if (a.stderr_text.size() > config_.stderr_tail_bytes) {
      a.stderr_text.erase(0, a.stderr_text.size() - config_.stderr_tail_bytes);
    }
    result.stderr_tail = std::move(a.stderr_text);
    result.timed_out = a.ending == Ending::kTimeout;
    if (status && WIFEXITED(*status)) result.exit_code = WEXITSTATUS(*status);
    if (status && WIFSIGNALED(*status)) result.term_signal = WTERMSIG(*status);

    const double deadline_s = DeadlineOf(jobs_[a.index]);
    switch (a.ending) {
      case Ending::kCancel:
        result.status = JobStatus::kCancelled;
        Deliver(std::move(result));
        return;
      case Ending::kTimeout:
        Retry(
            std::move(pending), std::move(result),
            fmt::format("timed out after {:.3g} s (deadline {:.3g} s)", result.wall_s, deadline_s));
        return;
      case Ending::kOverflow:
        Retry(std::move(pending), std::move(result),
              fmt::format("printed more than {} bytes on stdout", config_.max_record_bytes));
        return;
      case Ending::kNone:
        break;
    }
    if (!status) {
      Retry(std::move(pending), std::move(result),
            "exit status lost: the worker was reaped elsewhere (is SIGCHLD ignored?)");
      return;
    }
    if (WIFSIGNALED(*status)) {
      Retry(std::move(pending), std::move(result),
            fmt::format("killed by {}", SignalName(result.term_signal)));
      return;
    }
    const int code = result.exit_code;
    if (code == config_.physics_exit_code) {
      result.status = JobStatus::kPhysicsFailure;
      Deliver(std::move(result));
      return;
    }
    if (code == 0) {
      if (IsBlank(result.record)) {
        Retry(std::move(pending), std::move(result), "exited 0 without a record");
        return;
      }
      if (config_.record_problem) {
        std::string problem = config_.record_problem(jobs_[a.index], result.record);
        if (!problem.empty()) {
          Retry(std::move(pending), std::move(result), "unusable record: " + problem);
          return;
        }
      }
      const bool physics = config_.is_physics_record && config_.is_physics_record(result.record);
      result.status = physics ? JobStatus::kPhysicsFailure : JobStatus::kOk;
      Deliver(std::move(result));
      return;
    }
    const auto& infra = config_.infrastructure_exit_codes;
    if (std::find(infra.begin(), infra.end(), code) != infra.end()) {
      Retry(std::move(pending), std::move(result), fmt::format("exit status {}", code));
      return;
    }
    result.status = JobStatus::kFailed;
    result.failures.push_back(
        fmt::format("exit status {} (not an infrastructure status: not retried)", code));
    Deliver(std::move(result));
  }

  // Records an infrastructure failure; queues another attempt or reports the job as failed.
  void Retry(Pending pending, JobResult result, std::string failure) {
    pending.failures.push_back(fmt::format("attempt {}: {}", pending.attempt, failure));
    if (pending.attempt < config_.max_attempts && !stopping_) {
      ++pending.attempt;
      queue_.push_front(std::move(pending));  // retry soon, so the job does not finish last
      return;
    }
    result.failures = std::move(pending.failures);
    result.status = stopping_ && pending.attempt < config_.max_attempts ? JobStatus::kCancelled
                                                                        : JobStatus::kFailed;
    Deliver(std::move(result));
  }

  void Deliver(JobResult result) {
    switch (result.status) {
      case JobStatus::kOk:
        ++summary_.ok;
        break;
      case JobStatus::kPhysicsFailure:
        ++summary_.physics;
        break;
      case JobStatus::kFailed:
        ++summary_.failed;
        break;
      case JobStatus::kCancelled:
        ++summary_.cancelled;
        break;
    }
    on_result_(result);
  }

  const WorkerPoolConfig& config_;
  int max_running_;
  const std::vector<WorkerJob>& jobs_;
  const WorkerPool::ResultCallback& on_result_;
  std::deque<Pending> queue_;
  std::list<Attempt> running_;
  // Failures of earlier attempts of each running job, by job index.
  std::vector<std::vector<std::string>> failures_ =
      std::vector<std::vector<std::string>>(jobs_.size());
  bool stopping_ = false;
  PoolSummary summary_;
};

}  // namespace

std::string_view JobStatusName(JobStatus status) {
  switch (status) {
    case JobStatus::kOk:
      return "ok";
    case JobStatus::kPhysicsFailure:
      return "physics";
    case JobStatus::kFailed:
      return "failed";
    case JobStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

WorkerPool::WorkerPool(WorkerPoolConfig config) : config_(std::move(config)) {
  HOLOWALK_CHECK(config_.jobs >= 0, "worker count {} is negative", config_.jobs);
  HOLOWALK_CHECK(config_.max_attempts >= 1, "max_attempts {} must be at least 1",
                 config_.max_attempts);
  HOLOWALK_CHECK(config_.default_deadline_s > 0.0, "default deadline {} s must be positive",
                 config_.default_deadline_s);
  HOLOWALK_CHECK(config_.poll_interval_s > 0.0, "poll interval {} s must be positive",
                 config_.poll_interval_s);
  jobs_ = config_.jobs > 0 ? config_.jobs
                           : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

PoolSummary WorkerPool::Run(const std::vector<WorkerJob>& jobs, const ResultCallback& on_result) {
  Runner runner(config_, jobs_, jobs, on_result);
  return runner.Run();
}

}  // namespace exec
