#include "app/stop_signals.h"

#include <unistd.h>

namespace app {
namespace {

std::atomic<bool> g_stop{false};
std::string_view g_message;
void (*g_on_signal)() = nullptr;

extern "C" void OnStopSignal(int) {
  g_stop.store(true);
  if (!g_message.empty()) {
    [[maybe_unused]] const auto written = ::write(STDERR_FILENO, g_message.data(),
                                                  g_message.size());
  }
  if (g_on_signal) g_on_signal();
}

}  // namespace

ScopedStopSignals::ScopedStopSignals(std::string_view message, void (*on_signal)()) {
  g_stop.store(false);
  g_message = message;
  g_on_signal = on_signal;
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
}

ScopedStopSignals::~ScopedStopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  g_message = {};
  g_on_signal = nullptr;
}

const std::atomic<bool>& ScopedStopSignals::flag() { return g_stop; }

}  // namespace app
