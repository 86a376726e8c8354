#include "exec/progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"

namespace exec {

Progress::Progress(std::size_t total, std::size_t already_done, double start_s,
                   ProgressConfig config)
    : total_(total), done_(already_done), start_s_(start_s), config_(std::move(config)) {
  HOLOWALK_CHECK(already_done <= total, "{} already done of only {}", already_done, total);
  HOLOWALK_CHECK(config_.rate_window_s > 0.0, "rate window {} s must be positive",
                 config_.rate_window_s);
}

void Progress::Add(double now_s, std::size_t count) {
  done_ = std::min(total_, done_ + count);
  recent_.push_back(Completion{now_s, count});
  // Keep only what can still fall in a window ending at a later time.
  while (!recent_.empty() && recent_.front().time_s < now_s - config_.rate_window_s) {
    recent_.pop_front();
  }
}

ProgressSnapshot Progress::Snapshot(double now_s) const {
  ProgressSnapshot snapshot;
  snapshot.done = done_;
  snapshot.total = total_;
  snapshot.elapsed_s = std::max(0.0, now_s - start_s_);
  std::size_t in_window = 0;
  for (const Completion& c : recent_) {
    if (c.time_s >= now_s - config_.rate_window_s) in_window += c.count;
  }
  snapshot.rate_per_h = MovingRatePerHour(in_window, config_.rate_window_s, snapshot.elapsed_s);
  if (done_ >= total_) {
    snapshot.eta_s = 0.0;
  } else if (snapshot.rate_per_h > 0.0) {
    snapshot.eta_s = static_cast<double>(total_ - done_) / snapshot.rate_per_h * 3600.0;
  }
  return snapshot;
}

double MovingRatePerHour(std::size_t completions_in_window, double window_s, double elapsed_s) {
  const double span_s = std::min(window_s, elapsed_s);
  if (span_s <= 0.0) return 0.0;
  return static_cast<double>(completions_in_window) / span_s * 3600.0;
}

std::string FormatEta(std::optional<double> seconds) {
  if (!seconds || !std::isfinite(*seconds)) return "--";
  const auto minutes = static_cast<long long>(std::llround(std::max(0.0, *seconds) / 60.0));
  return fmt::format("{}h{:02d}m", minutes / 60, minutes % 60);
}

std::string FormatProgress(const ProgressSnapshot& snapshot, const std::string& unit) {
  return fmt::format("{}/{} {}  {:.1f} {}/h  ETA {}", snapshot.done, snapshot.total, unit,
                     snapshot.rate_per_h, unit, FormatEta(snapshot.eta_s));
}

ProgressPrinter::ProgressPrinter(std::ostream& out, Progress progress, Clock clock,
                                 double min_interval_s)
    : out_(out),
      progress_(std::move(progress)),
      clock_(std::move(clock)),
      min_interval_s_(min_interval_s) {}

void ProgressPrinter::Add(std::size_t count) {
  const double now_s = clock_();
  progress_.Add(now_s, count);
  const bool finished = progress_.done() >= progress_.total();
  if (finished || !last_print_s_ || now_s - *last_print_s_ >= min_interval_s_) Print();
}

void ProgressPrinter::Print() {
  const double now_s = clock_();
  out_ << FormatProgress(progress_.Snapshot(now_s), progress_.config().unit) << '\n';
  out_.flush();
  last_print_s_ = now_s;
}

ProgressPrinter::Clock ProgressPrinter::SteadyClock() {
  return [] {
    const auto now = std::chrono::steady_clock::now().time_since_epoch();
    return std::chrono::duration<double>(now).count();
  };
}

}  // namespace exec
