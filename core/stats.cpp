#include "core/stats.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void CheckSameLength(std::span<const double> first, std::span<const double> second) {
  HOLOWALK_CHECK(first.size() == second.size(), "paired samples of different lengths: {} and {}",
                 first.size(), second.size());
}

// Continued fraction of the regularized incomplete beta function (modified Lentz method).
double IncompleteBetaFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEpsilon = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    // Even step.
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    // Odd step.
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) break;
  }
  return h;
}

// Regularized incomplete beta function I_x(a, b) for a, b > 0 and 0 <= x <= 1.
double RegularizedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * IncompleteBetaFraction(a, b, x) / a;
  return 1.0 - front * IncompleteBetaFraction(b, a, 1.0 - x) / b;
}

// Solves cdf(x) = p for increasing cdf by bracketing outward from 0 and bisecting.
template <typename Cdf>
double InvertSymmetricCdf(double p, Cdf cdf) {
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -InvertSymmetricCdf(1.0 - p, cdf);
  double lo = 0.0;
  double hi = 1.0;
  while (cdf(hi) < p && hi < 1e300) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (cdf(mid) < p) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

void CheckProbability(double p) {
  HOLOWALK_CHECK(p > 0.0 && p < 1.0, "probability {} is outside (0, 1)", p);
}

}  // namespace

double Mean(std::span<const double> values) {
  if (values.empty()) return kNaN;
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double SampleStdDev(std::span<const double> values) {
  if (values.size() < 2) return kNaN;
  const double mean = Mean(values);
  double sum_sq = 0.0;
  for (const double v : values) sum_sq += (v - mean) * (v - mean);
  return std::sqrt(sum_sq / static_cast<double>(values.size() - 1));
}

double StandardError(std::span<const double> values) {
  if (values.size() < 2) return kNaN;
  return SampleStdDev(values) / std::sqrt(static_cast<double>(values.size()));
}

Summary Summarize(std::span<const double> values) {
  return Summary{.n = values.size(),
                 .mean = Mean(values),
                 .sd = SampleStdDev(values),
                 .se = StandardError(values)};
}

std::vector<double> PairSums(std::span<const double> first, std::span<const double> second) {
  CheckSameLength(first, second);
  std::vector<double> out(first.size());
  for (std::size_t j = 0; j < first.size(); ++j) out[j] = first[j] + second[j];
  return out;
}

std::vector<double> PairDifferences(std::span<const double> first, std::span<const double> second) {
  CheckSameLength(first, second);
  std::vector<double> out(first.size());
  for (std::size_t j = 0; j < first.size(); ++j) out[j] = first[j] - second[j];
  return out;
}

std::vector<double> PairMeans(std::span<const double> first, std::span<const double> second) {
  CheckSameLength(first, second);
  std::vector<double> out(first.size());
  for (std::size_t j = 0; j < first.size(); ++j) out[j] = 0.5 * (first[j] + second[j]);
  return out;
}

Summary SummarizePairs(std::span<const double> first, std::span<const double> second) {
  const std::vector<double> means = PairMeans(first, second);
  return Summarize(means);
}

double WinLossTie::ScoreFraction() const {
  if (games() == 0) return kNaN;
  return (wins + 0.5 * ties) / games();
}

WinLossTie CountWinLossTie(std::span<const double> goal_differences) {
  WinLossTie record;
  for (const double d : goal_differences) {
    if (d > 0.0) {
      ++record.wins;
    } else if (d < 0.0) {
      ++record.losses;
    } else {
      ++record.ties;
    }
  }
  return record;
}

Interval ConfidenceInterval95(const Summary& summary) {
  if (summary.n < 2) return Interval{kNaN, kNaN};
  const double t = StudentTQuantile(0.975, static_cast<double>(summary.n - 1));
  return Interval{summary.mean - t * summary.se, summary.mean + t * summary.se};
}

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double NormalQuantile(double p) {
  CheckProbability(p);
  return InvertSymmetricCdf(p, NormalCdf);
}

double StudentTCdf(double t, double dof) {
  HOLOWALK_CHECK(dof > 0.0, "degrees of freedom {} must be positive", dof);
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  // P(|T| > |t|) = I_{dof / (dof + t^2)}(dof / 2, 1 / 2).
  const double tail = 0.5 * RegularizedIncompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

double StudentTQuantile(double p, double dof) {
  CheckProbability(p);
  HOLOWALK_CHECK(dof > 0.0, "degrees of freedom {} must be positive", dof);
  return InvertSymmetricCdf(p, [dof](double t) { return StudentTCdf(t, dof); });
}

double TwoSidedPValue(double t, double dof) {
  HOLOWALK_CHECK(dof > 0.0, "degrees of freedom {} must be positive", dof);
  // 2 * (1 - CDF(|t|)) computed as the tail directly, which keeps precision for large |t|.
  return RegularizedIncompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
}

void RunningSummary::Add(double value) {
  ++n_;
  const double delta = value - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (value - mean_);
}

Summary RunningSummary::summary() const {
  if (n_ == 0) return Summary{.n = 0, .mean = kNaN, .sd = kNaN, .se = kNaN};
  if (n_ == 1) return Summary{.n = 1, .mean = mean_, .sd = kNaN, .se = kNaN};
  const double sd = std::sqrt(m2_ / static_cast<double>(n_ - 1));
  return Summary{.n = n_, .mean = mean_, .sd = sd, .se = sd / std::sqrt(static_cast<double>(n_))};
}

}  // namespace core
