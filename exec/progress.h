#pragma once
// Progress and ETA of a campaign: done of total, completion rate per hour over a moving window,
// time left. The core (Progress) reads no clock: every call takes the time in seconds from the
// caller, so tests inject times. ProgressPrinter adds a clock and writes one line per update:
//   "12/40 games  30.1 games/h  ETA 0h56m"

#include <cstddef>
#include <deque>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

namespace exec {

struct ProgressConfig {
  std::string unit = "games";     ///< plural noun printed after the counts and in the rate
  double rate_window_s = 1800.0;  ///< completions older than this do not count in the rate
};

/// What a progress line shows, at one moment.
struct ProgressSnapshot {
  std::size_t done = 0;  ///< finished, including those done before this session
  std::size_t total = 0;
  double elapsed_s = 0.0;       ///< since this session started
  double rate_per_h = 0.0;      ///< completions per hour in the moving window; 0 before any
  std::optional<double> eta_s;  ///< time left at that rate; empty while the rate is unknown
};

class Progress {
 public:
  /// `already_done` counts work finished before this session (a resumed campaign); it shows in
  /// the counts but not in the rate.
  Progress(std::size_t total, std::size_t already_done, double start_s, ProgressConfig config = {});

  /// Records `count` completions at time `now_s` (seconds on the caller's clock).
  void Add(double now_s, std::size_t count = 1);
  ProgressSnapshot Snapshot(double now_s) const;

  std::size_t done() const { return done_; }
  std::size_t total() const { return total_; }
  const ProgressConfig& config() const { return config_; }

 private:
  struct Completion {
    double time_s;
    std::size_t count;
  };

  std::size_t total_;
  std::size_t done_;
  double start_s_;
  ProgressConfig config_;
  std::deque<Completion> recent_;  ///< completions in this session, oldest first
};

/// Rate over a window: completions inside [now - window, now] divided by the window length,
/// where the window is cut short at the session start.
double MovingRatePerHour(std::size_t completions_in_window, double window_s, double elapsed_s);

/// "0h56m", "13h05m": hours and minutes, rounded to the nearest minute; "--" when unknown.
std::string FormatEta(std::optional<double> seconds);
/// "12/40 games  30.1 games/h  ETA 0h56m".
std::string FormatProgress(const ProgressSnapshot& snapshot, const std::string& unit);

/// Prints a progress line to a stream at most every `min_interval_s` (and always when done).
class ProgressPrinter {
 public:
  using Clock = std::function<double()>;  ///< seconds, monotonic

  ProgressPrinter(std::ostream& out, Progress progress, Clock clock = SteadyClock(),
                  double min_interval_s = 10.0);

  /// Records `count` completions now and prints if the interval has passed or all are done.
  void Add(std::size_t count = 1);
  /// Prints the current line regardless of the interval.
  void Print();
  const Progress& progress() const { return progress_; }

  /// Seconds since an arbitrary fixed point, from std::chrono::steady_clock.
  static Clock SteadyClock();

 private:
  std::ostream& out_;
  Progress progress_;
  Clock clock_;
  double min_interval_s_;
  std::optional<double> last_print_s_;
};

}  // namespace exec
