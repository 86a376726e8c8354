#pragma once
// Step-size smoothing and the COM-error slow-down (paper Section 3; utaustinvilla-walk.md 2.7;
// DESIGN 8).

#include <array>

#include <Eigen/Core>

#include "agent/walk/trajectories.h"
#include "agent/walk/walk_params.h"

namespace agent::walk {

/// The released 20-frame COM-error window.
inline constexpr int kComErrorWindow = 20;

/// The last kComErrorWindow COM errors (sensed - expected, x and y, mm), as a ring.
struct ComErrorWindow {
  std::array<Eigen::Vector2d, kComErrorWindow> errors{};
  int count = 0;  ///< entries filled (up to the window)
  int next = 0;   ///< slot the next entry goes to
};

ComErrorWindow PushComError(const ComErrorWindow& window, const Eigen::Vector2d& error_mm);

/// Mean of the filled entries (zero when empty).
Eigen::Vector2d MeanComError(const ComErrorWindow& window);

/// e = clamp(max over x, y of (|mean error| - err_norm) / (err_max - err_norm), 0, 1).
double ComErrorExcess(const WalkParams& params, const Eigen::Vector2d& mean_error_mm);

/// The step factor 1 - 2e / (1 + e): 1 at e = 0, 0 at e = 1 (DESIGN 8; the paper's printed
/// stepFactor, e itself, inverts it).
double SlowDownFactor(double excess);

/// Crops each component of a step to +-max_step.
StepSize CropStep(const WalkParams& params, const StepSize& step);

/// One cycle of step control: the target (cropped to the maxima) is multiplied by the slow-down
/// factor when that is below 0.999, then step += delta (target - step) per component, then
/// the result is cropped to +-max_step.
StepSize UpdateStep(const WalkParams& params, const StepSize& current, const StepSize& target,
                    double slow_down_factor);

}  // namespace agent::walk
