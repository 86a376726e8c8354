#include "core/stats.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

namespace {

// The textbook sample: mean 5, squared deviations 9+1+1+1+0+0+4+16 = 32.
const std::vector<double> kSample = {2, 4, 4, 4, 5, 5, 7, 9};

}  // namespace

TEST_CASE("summary of a known sample matches the hand-computed figures", "[stats]") {
  const core::Summary s = core::Summarize(kSample);
  CHECK(s.n == 8);
  CHECK(s.mean == Approx(5.0));
  // sd = sqrt(32 / 7) = 2.1380899353.
  CHECK(s.sd == Approx(2.1380899353).epsilon(1e-10));
  // se = sd / sqrt(8) = sqrt(4 / 7) = 0.7559289460.
  CHECK(s.se == Approx(0.7559289460).epsilon(1e-10));
  CHECK(core::Mean(kSample) == s.mean);
  CHECK(core::SampleStdDev(kSample) == s.sd);
  CHECK(core::StandardError(kSample) == s.se);
}

TEST_CASE("undefined figures of tiny samples are NaN, not errors", "[stats]") {
  const std::vector<double> empty;
  const core::Summary none = core::Summarize(empty);
  CHECK(none.n == 0);
  CHECK(std::isnan(none.mean));
  CHECK(std::isnan(none.se));
  const std::vector<double> one = {3.5};
  const core::Summary single = core::Summarize(one);
  CHECK(single.mean == 3.5);
  CHECK(std::isnan(single.sd));
  CHECK(std::isnan(single.se));
  CHECK(std::isnan(core::ConfidenceInterval95(single).lo));
}

TEST_CASE("paired statistics use one value per pair", "[stats]") {
  // Pairs (1, 1), (0, -2), (2, 0), (-1, 1).
  const std::vector<double> first = {1, 0, 2, -1};
  const std::vector<double> second = {1, -2, 0, 1};
  CHECK(core::PairSums(first, second) == std::vector<double>{2, -2, 2, 0});
  CHECK(core::PairDifferences(first, second) == std::vector<double>{0, 2, 2, -2});
  CHECK(core::PairMeans(first, second) == std::vector<double>{1, -1, 1, 0});

  // Pair means {1, -1, 1, 0}: mean 0.25; squared deviations 0.5625 + 1.5625 + 0.5625 + 0.0625
  // = 2.75; sd = sqrt(2.75 / 3) = 0.9574271078; se = sd / sqrt(4) = 0.4787135539.
  const core::Summary paired = core::SummarizePairs(first, second);
  CHECK(paired.n == 4);
  CHECK(paired.mean == Approx(0.25));
  CHECK(paired.sd == Approx(0.9574271078).epsilon(1e-10));
  CHECK(paired.se == Approx(0.4787135539).epsilon(1e-10));

  // The paired mean equals the mean over all 8 games: (1+0+2-1+1-2+0+1) / 8 = 0.25.
  const std::vector<double> games = {1, 0, 2, -1, 1, -2, 0, 1};
  CHECK(core::Mean(games) == Approx(paired.mean));
  CHECK_THROWS(core::PairSums(first, std::vector<double>{1, 2}));
}

TEST_CASE("win, loss and tie counts follow the sign of the goal difference", "[stats]") {
  const std::vector<double> games = {1, 0, 2, -1, 1, -2, 0, 1};
  const core::WinLossTie record = core::CountWinLossTie(games);
  CHECK(record == core::WinLossTie{.wins = 4, .losses = 2, .ties = 2});
  CHECK(record.games() == 8);
  // (4 + 2 / 2) / 8 = 0.625.
  CHECK(record.ScoreFraction() == Approx(0.625));
  CHECK(std::isnan(core::WinLossTie{}.ScoreFraction()));
}

TEST_CASE("95% interval uses Student's t with n - 1 degrees of freedom", "[stats]") {
  const core::Summary s = core::Summarize(kSample);
  // t(0.975, 7) = 2.364624252 (standard tables); half width 2.364624252 * 0.7559289460
  // = 1.787487918.
  const core::Interval ci = core::ConfidenceInterval95(s);
  CHECK(ci.lo == Approx(5.0 - 1.787487918).epsilon(1e-8));
  CHECK(ci.hi == Approx(5.0 + 1.787487918).epsilon(1e-8));
}

TEST_CASE("t and normal quantiles match published tables", "[stats]") {
  // Published two-sided 95% critical values of Student's t and the normal.
  CHECK(core::StudentTQuantile(0.975, 1) == Approx(12.70620474).epsilon(1e-8));
  CHECK(core::StudentTQuantile(0.975, 2) == Approx(4.30265273).epsilon(1e-8));
  CHECK(core::StudentTQuantile(0.975, 10) == Approx(2.228138852).epsilon(1e-8));
  CHECK(core::StudentTQuantile(0.975, 30) == Approx(2.042272456).epsilon(1e-8));
  CHECK(core::StudentTQuantile(0.975, 99) == Approx(1.984216952).epsilon(1e-8));
  CHECK(core::StudentTQuantile(0.025, 10) == Approx(-2.228138852).epsilon(1e-8));
  CHECK(core::StudentTQuantile(0.5, 5) == 0.0);
  CHECK(core::NormalQuantile(0.975) == Approx(1.959963985).epsilon(1e-9));
  CHECK(core::NormalCdf(1.959963985) == Approx(0.975).epsilon(1e-9));
  CHECK_THROWS(core::StudentTQuantile(1.0, 3));
}

TEST_CASE("t distribution function matches closed forms", "[stats]") {
  // One degree of freedom is the Cauchy distribution: CDF(1) = 1/2 + atan(1)/pi = 0.75.
  CHECK(core::StudentTCdf(1.0, 1) == Approx(0.75).epsilon(1e-12));
  // Two degrees of freedom: CDF(t) = 1/2 + t / (2 sqrt(2 + t^2)); t = 1 gives 0.7886751346.
  CHECK(core::StudentTCdf(1.0, 2) == Approx(0.7886751346).epsilon(1e-10));
  CHECK(core::StudentTCdf(-1.0, 2) == Approx(1.0 - 0.7886751346).epsilon(1e-10));
  CHECK(core::TwoSidedPValue(2.228138852, 10) == Approx(0.05).epsilon(1e-7));
  CHECK(core::TwoSidedPValue(0.0, 10) == Approx(1.0));
}

TEST_CASE("running summary agrees with the two-pass summary", "[stats]") {
  core::RunningSummary running;
  for (const double v : kSample) running.Add(v);
  const core::Summary a = running.summary();
  const core::Summary b = core::Summarize(kSample);
  CHECK(a.n == b.n);
  CHECK(a.mean == Approx(b.mean));
  CHECK(a.sd == Approx(b.sd));
  CHECK(a.se == Approx(b.se));
  CHECK(std::isnan(core::RunningSummary{}.summary().mean));
}
