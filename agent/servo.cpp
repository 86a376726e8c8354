#include "agent/servo.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agent {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

ServoParams ReleasedPdServo() {
  ServoParams p;
  p.kind = ServoKind::kReleasedPd;
  return p;
}

double ClampToRange(Joint joint, double angle_rad) {
  const auto& r = kJointRangeDeg[static_cast<size_t>(Index(joint))];
  return std::clamp(angle_rad, r.lo_deg / kDegPerRad, r.hi_deg / kDegPerRad);
}

ServoOutput ServoStep(const ServoParams& params, const ServoState& state,
                      const JointArray<double>& target_rad, const JointArray<double>& sensed_rad,
                      double dt_s) {
  ServoOutput out;
  out.next = state;
  for (int i = 0; i < kNumJoints; ++i) {
    const auto joint = static_cast<Joint>(i);
    const size_t k = static_cast<size_t>(i);
    const double sensed = std::isfinite(sensed_rad[k]) ? sensed_rad[k] : 0.0;
    const double target = std::isfinite(target_rad[k]) ? ClampToRange(joint, target_rad[k]) : sensed;
    const double last = state.has_last ? state.last_command_rad_s[k] : 0.0;
    const double predicted = sensed + last * dt_s;
    // Both kinds record the error, so the walker may switch kinds between cycles.
    const double e_deg = (target - sensed) * kDegPerRad;
    out.next.last_error_deg[k] = e_deg;
    double v = 0.0;
    if (params.kind == ServoKind::kPredictive) {
      v = params.gain * (target - predicted) / dt_s;
    } else {
      const double de = state.has_last ? e_deg - state.last_error_deg[k] : 0.0;
      v = params.p_rad_s_per_deg * e_deg + params.d_rad_s_per_deg * de;
    }
    // Never past the range: the step the command drives starts near `predicted`.
    const auto& r = kJointRangeDeg[k];
    const double lo = r.lo_deg / kDegPerRad, hi = r.hi_deg / kDegPerRad;
    v = std::clamp(v, (lo - predicted) / dt_s, (hi - predicted) / dt_s);
    v = std::clamp(v, -params.max_speed_rad_s, params.max_speed_rad_s);
    if (!std::isfinite(v)) v = 0.0;
    out.velocity_rad_s[k] = v;
    out.next.last_command_rad_s[k] = v;
  }
  out.next.has_last = true;
  return out;
}

}  // namespace agent
