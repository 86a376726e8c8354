#include "agent/walk/phase.h"

#include <algorithm>
#include <cmath>

namespace agent::walk {

PhaseState RestartPhase(const PhaseState& state, double overshot, double k) {
  PhaseState next = state;
  const double alpha = 6.0 - std::cosh(0.5 * k * overshot);
  next.phase_start = alpha >= 1.0 ? -std::acosh(alpha) / (0.5 * k) : -0.5;
  next.phase_end = 0.5 * (state.phase_end - next.phase_start);
  next.phase = next.phase_start;
  next.left_swing = !state.left_swing;
  return next;
}

PhaseAdvance AdvancePhase(const PhaseState& state, double increment, double k) {
  PhaseAdvance out;
  out.next = state;
  out.next.phase = state.phase + increment;
  if (out.next.phase > state.phase_end) {
    out.next = RestartPhase(state, out.next.phase, k);
    out.switched = true;
  }
  return out;
}

double NormalisedTime(const PhaseState& state) {
  const double span = state.phase_end - state.phase_start;
  if (!(span > 0)) return 0.0;
  return std::clamp((state.phase - state.phase_start) / span, 0.0, 1.0);
}

}  // namespace agent::walk
