#include "core/sprt.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace core {

std::string SprtHypothesesProblem(const SprtHypotheses& h) {
  if (!std::isfinite(h.d0) || !std::isfinite(h.d1) || !(h.d0 < h.d1)) {
    return fmt::format("d0 = {} and d1 = {} are not accepted; finite goal differences per game "
                       "with d0 < d1 (H0: difference <= d0, H1: difference >= d1)",
                       h.d0, h.d1);
  }
  if (!(h.alpha > 0.0 && h.alpha < 0.5) || !(h.beta > 0.0 && h.beta < 0.5)) {
    return fmt::format("alpha = {} and beta = {} are not accepted; error rates in (0, 0.5), "
                       "e.g. 0.05",
                       h.alpha, h.beta);
  }
  return {};
}

SprtBounds WaldBounds(double alpha, double beta) {
  return SprtBounds{std::log(beta / (1.0 - alpha)), std::log((1.0 - beta) / alpha)};
}

std::string_view SprtDecisionName(SprtDecision decision) {
  switch (decision) {
    case SprtDecision::kAcceptH0: return "H0";
    case SprtDecision::kAcceptH1: return "H1";
    case SprtDecision::kContinue: break;
  }
  return "continue";
}

double SprtLlr(std::size_t n, double mean, double variance, double d0, double d1) {
  if (n <= kSprtVarianceDivisorOffset) return 0.0;
  const double m2 = variance * static_cast<double>(n);
  const double v =
      std::max(m2 / static_cast<double>(n - kSprtVarianceDivisorOffset), kSprtVarianceFloor);
  return static_cast<double>(n) * (d1 - d0) * (2.0 * mean - d0 - d1) / (2.0 * v);
}

SequentialTest::SequentialTest(SprtHypotheses hypotheses) : hypotheses_(hypotheses) {
  state_.bounds = WaldBounds(hypotheses_.alpha, hypotheses_.beta);
}

SprtDecision SequentialTest::Add(double pair_mean) {
  if (state_.decision != SprtDecision::kContinue) return state_.decision;
  ++state_.n;
  const double delta = pair_mean - state_.mean;
  state_.mean += delta / static_cast<double>(state_.n);
  m2_ += delta * (pair_mean - state_.mean);
  state_.variance = state_.n >= 2 ? m2_ / static_cast<double>(state_.n) : 0.0;
  state_.llr = SprtLlr(state_.n, state_.mean, state_.variance, hypotheses_.d0, hypotheses_.d1);
  if (state_.n < kSprtMinimumPairs) return state_.decision;
  if (state_.llr >= state_.bounds.upper) {
    state_.decision = SprtDecision::kAcceptH1;
  } else if (state_.llr <= state_.bounds.lower) {
    state_.decision = SprtDecision::kAcceptH0;
  }
  return state_.decision;
}

}  // namespace core
