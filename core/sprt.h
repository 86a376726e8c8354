#pragma once
// Sequential probability ratio test of a mean (Wald 1945), in the generalised form fishtest uses
// for chess engines: the observations are the per-pair means x_i of side-swapped pairs of games
// (goal difference per game, from one agent's view), and the test decides between
//   H0: mu <= d0   and   H1: mu >= d1        (d0 < d1, in goals per game)
// with error rates alpha (accepting H1 when mu <= d0) and beta (accepting H0 when mu >= d1).
//
// Model (documented choice, checked by simulation in tests/core/sprt_test.cpp): goal
// differences are discrete, bounded in practice and skewed when goals are rare, so no exact
// likelihood is assumed. The pair means are treated as normal, and the LLR is the normal one of
// mu = d1 against mu = d0 with the variance estimated from the sample (fishtest's GSPRT
// approximation),
//   LLR = n (d1 - d0) (2 xbar - d0 - d1) / (2 v),   v = sum_i (x_i - xbar)^2 / (n - 5),
// with a larger divisor than the usual n or n - 1: the precision n / sum (x - xbar)^2 is biased
// upwards in small samples (E[1 / chi^2_k] = 1 / (k - 2)), so early LLRs run too far and
// decide too soon. In simulated pairings (Poisson goals of 0.1 to 1.0 a side per game, H0 <= 0,
// H1 >= 0.3, 10 to 80 pairs) the divisor n erred up to 12-16% of the time for a nominal 5%,
// n - 1 about 6-8%, n - 5 at most the nominal rate. Two alternatives were rejected: the
// generalised likelihood ratio with the variance maximised out under each hypothesis,
// (n / 2) ln(S0 / S1) with Sj the mean squared distance from dj, keeps its error rates but has
// almost no power when the truth is far beyond d1 (a +5 goal difference left it undecided after
// 20 pairs), and a pentanomial / empirical-likelihood model needs regularising for pair means
// that take many values. A pair mean moves in steps of a half goal and the first pairs of a
// close pairing are often all ties, which would make v zero and the LLR infinite; v is
// therefore floored at kSprtVarianceFloor (a quarter goal squared), and no decision is taken
// before kSprtMinimumPairs pairs. The test stops at the first pair where
// LLR <= log(beta / (1 - alpha)) (H0 accepted) or LLR >= log((1 - beta) / alpha) (H1
// accepted), Wald's bounds. A cap (the schedule's pairs) ends an undecided test; the LLR reached
// is reported with its bounds.

#include <cstddef>
#include <string>
#include <string_view>

namespace core {

/// Floor of the variance estimate of a pair mean [(goals per game)^2]: (0.25 goal)^2.
inline constexpr double kSprtVarianceFloor = 0.0625;
/// The variance estimate's divisor is n - kSprtVarianceDivisorOffset.
inline constexpr std::size_t kSprtVarianceDivisorOffset = 5;
/// No decision before this many pairs (the variance needs a few observations).
inline constexpr std::size_t kSprtMinimumPairs = 8;

struct SprtHypotheses {
  double d0 = 0.0;     ///< H0: mean goal difference per game <= d0
  double d1 = 0.3;     ///< H1: mean goal difference per game >= d1 (> d0)
  double alpha = 0.05; ///< P(accept H1 | mu = d0)
  double beta = 0.05;  ///< P(accept H0 | mu = d1)
};

/// Problems with hypotheses (empty when valid): d0 < d1, finite; 0 < alpha, beta; alpha + beta < 1.
std::string SprtHypothesesProblem(const SprtHypotheses& h);

struct SprtBounds {
  double lower = 0.0;  ///< log(beta / (1 - alpha)): at or below it H0 is accepted
  double upper = 0.0;  ///< log((1 - beta) / alpha): at or above it H1 is accepted
};
SprtBounds WaldBounds(double alpha, double beta);

enum class SprtDecision { kContinue, kAcceptH0, kAcceptH1 };
/// "continue", "H0", "H1".
std::string_view SprtDecisionName(SprtDecision decision);

/// The test's log-likelihood ratio of n pair means with mean `mean` and (divisor-n) variance
/// `variance`: n (d1 - d0) (2 mean - d0 - d1) / (2 v), v = n variance / (n - 5) floored at
/// kSprtVarianceFloor; 0 for n <= 5.
double SprtLlr(std::size_t n, double mean, double variance, double d0, double d1);

struct SprtState {
  std::size_t n = 0;        ///< pair means seen
  double mean = 0.0;        ///< of the pair means (goals per game)
  double variance = 0.0;    ///< of the pair means, divisor n (0 for n < 2)
  double llr = 0.0;
  SprtBounds bounds;
  SprtDecision decision = SprtDecision::kContinue;
};

/// The test, fed one pair mean at a time. Once decided it ignores further pairs (a decision is
/// final; pairs played after it are not counted).
class SequentialTest {
 public:
  explicit SequentialTest(SprtHypotheses hypotheses);
  /// Adds one pair mean; returns the decision after it.
  SprtDecision Add(double pair_mean);
  const SprtState& state() const { return state_; }
  const SprtHypotheses& hypotheses() const { return hypotheses_; }

 private:
  SprtHypotheses hypotheses_;
  SprtState state_;
  double m2_ = 0.0;  // Welford
};

}  // namespace core
