#include "agent/walk/step_control.h"

#include <algorithm>
#include <cmath>

namespace agent::walk {

ComErrorWindow PushComError(const ComErrorWindow& window, const Eigen::Vector2d& error_mm) {
  ComErrorWindow out = window;
  out.errors[static_cast<size_t>(out.next)] = error_mm;
  out.next = (out.next + 1) % kComErrorWindow;
  out.count = std::min(out.count + 1, kComErrorWindow);
  return out;
}

Eigen::Vector2d MeanComError(const ComErrorWindow& window) {
  if (window.count == 0) return Eigen::Vector2d::Zero();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < window.count; ++i) sum += window.errors[static_cast<size_t>(i)];
  return sum / window.count;
}

double ComErrorExcess(const WalkParams& p, const Eigen::Vector2d& mean_error_mm) {
  const double span = p.com_error_max_mm - p.com_error_normal_mm;
  const double ex = (std::abs(mean_error_mm.x()) - p.com_error_normal_mm) / span;
  const double ey = (std::abs(mean_error_mm.y()) - p.com_error_normal_mm) / span;
  const double e = std::max(ex, ey);
  return std::isfinite(e) ? std::clamp(e, 0.0, 1.0) : 1.0;
}

double SlowDownFactor(double excess) { return 1.0 - 2.0 * excess / (1.0 + excess); }

StepSize CropStep(const WalkParams& p, const StepSize& s) {
  return {std::clamp(s.x_mm, -p.max_step_x_mm, p.max_step_x_mm),
          std::clamp(s.y_mm, -p.max_step_y_mm, p.max_step_y_mm),
          std::clamp(s.turn_rad, -p.max_step_turn_rad, p.max_step_turn_rad)};
}

StepSize UpdateStep(const WalkParams& p, const StepSize& current, const StepSize& target,
                    double slow_down_factor) {
  StepSize want = CropStep(p, target);
  if (slow_down_factor < 0.999) {
    want.x_mm *= slow_down_factor;
    want.y_mm *= slow_down_factor;
    want.turn_rad *= slow_down_factor;
  }
  const StepSize next{current.x_mm + p.step_change_x * (want.x_mm - current.x_mm),
                      current.y_mm + p.step_change_y * (want.y_mm - current.y_mm),
                      current.turn_rad + p.step_change_turn * (want.turn_rad - current.turn_rad)};
  return CropStep(p, next);
}

}  // namespace agent::walk
