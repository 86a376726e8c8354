#pragma once
// SIGINT/SIGTERM while a long job runs: the handler sets the job's stop flag (the job stops
// cleanly after what is in flight); SA_RESETHAND makes a second signal end the process at once.
// The previous dispositions come back when the scope ends.

#include <atomic>
#include <csignal>

namespace app {

class ScopedStopSignals {
 public:
  ScopedStopSignals(std::atomic<bool>& flag, void (*handler)(int)) {
    flag.store(false);
    struct sigaction action {};
    action.sa_handler = handler;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~ScopedStopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  ScopedStopSignals(const ScopedStopSignals&) = delete;
  ScopedStopSignals& operator=(const ScopedStopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace app
