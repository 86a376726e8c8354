#pragma once
// Descriptive statistics for results tables: mean, sample standard deviation, standard error,
// paired statistics over game pairs, win/loss/tie records, 95% intervals from Student's t.
// Pure functions over spans; an empty sample gives NaN where a figure is undefined (n = 0: mean;
// n < 2: standard deviation and standard error), never an exception, so an empty cell of a cross
// table prints as "n/a" rather than aborting a report.

#include <cstddef>
#include <span>
#include <vector>

namespace core {

/// Mean, sample standard deviation (n - 1 divisor) and standard error of the mean (sd / sqrt(n)).
struct Summary {
  std::size_t n = 0;
  double mean = 0.0;  ///< NaN when n == 0
  double sd = 0.0;    ///< sample standard deviation; NaN when n < 2
  double se = 0.0;    ///< standard error of the mean; NaN when n < 2
};

double Mean(std::span<const double> values);
/// Sample standard deviation sqrt(sum (x - mean)^2 / (n - 1)), two-pass.
double SampleStdDev(std::span<const double> values);
/// Standard error of the mean: SampleStdDev / sqrt(n).
double StandardError(std::span<const double> values);
Summary Summarize(std::span<const double> values);

/// Per-pair values for a paired schedule: pair j is (first[j], second[j]), e.g. the goal
/// differences (row minus column) of the two games of pair j that swap sides. The spans must
/// have equal length.
std::vector<double> PairSums(std::span<const double> first, std::span<const double> second);
/// first[j] - second[j].
std::vector<double> PairDifferences(std::span<const double> first, std::span<const double> second);
/// (first[j] + second[j]) / 2: the per-pair mean, whose mean equals the per-game mean.
std::vector<double> PairMeans(std::span<const double> first, std::span<const double> second);

/// Summary of the per-pair means: mean goal difference with the paired standard error
/// s_p / sqrt(m) over m pairs (harness-anchors 5.5.2).
Summary SummarizePairs(std::span<const double> first, std::span<const double> second);

/// Win/loss/tie counts of a list of scores seen from one side (> 0 win, < 0 loss, 0 tie).
struct WinLossTie {
  int wins = 0;
  int losses = 0;
  int ties = 0;
  int games() const { return wins + losses + ties; }
  /// (wins + ties / 2) / games; NaN with no games.
  double ScoreFraction() const;
  bool operator==(const WinLossTie&) const = default;
};
WinLossTie CountWinLossTie(std::span<const double> goal_differences);

/// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// mean +- t(0.975, n - 1) * se: the two-sided 95% interval of the mean (NaN bounds if n < 2).
Interval ConfidenceInterval95(const Summary& summary);

/// Standard normal distribution function Phi(x).
double NormalCdf(double x);
/// Inverse of Phi for 0 < p < 1 (NormalQuantile(0.975) = 1.959963984540054).
double NormalQuantile(double p);
/// Student's t distribution function with `dof` > 0 degrees of freedom (non-integer allowed).
double StudentTCdf(double t, double dof);
/// Inverse of StudentTCdf for 0 < p < 1 (StudentTQuantile(0.975, 10) = 2.228138851986).
double StudentTQuantile(double p, double dof);
/// Two-sided p-value of a t statistic: 2 * (1 - StudentTCdf(|t|, dof)).
double TwoSidedPValue(double t, double dof);

/// Incremental mean and variance (Welford), for running figures such as `league status`.
class RunningSummary {
 public:
  void Add(double value);
  Summary summary() const;

 private:
  std::size_t n_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
};

}  // namespace core
