#pragma once
// SIGINT/SIGTERM while a long job runs (league, learn, speed --db, connect, serve): the handler
// sets the process's one stop flag (the job stops cleanly after what is in flight) and, if
// given, writes a line to stderr and calls a hook; SA_RESETHAND makes a second signal end the
// process at once. The previous dispositions come back when the scope ends.
//
//   options.stop = &ScopedStopSignals::flag();
//   ScopedStopSignals signals("speed: stopping after the trial in flight\n");
//   RunCampaign(options);

#include <atomic>
#include <csignal>
#include <string_view>

namespace app {

class ScopedStopSignals {
 public:
  /// Clears the stop flag and installs the handler; `message` (kept by the caller, e.g. a
  /// literal) is written to stderr on the first signal, and `on_signal` (async-signal-safe) is
  /// called then too, e.g. to wake a server's loop.
  explicit ScopedStopSignals(std::string_view message = {}, void (*on_signal)() = nullptr);
  ~ScopedStopSignals();
  ScopedStopSignals(const ScopedStopSignals&) = delete;
  ScopedStopSignals& operator=(const ScopedStopSignals&) = delete;

  /// The stop flag; set once a signal arrived.
  static const std::atomic<bool>& flag();

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace app
