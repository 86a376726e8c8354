#include "core/sprt.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <vector>

#include "core/random.h"

namespace {

int Poisson(core::Rng& rng, double mean) {
  const double limit = std::exp(-mean);
  double product = rng.Uniform01();
  int k = 0;
  while (product > limit) {
    ++k;
    product *= rng.Uniform01();
  }
  return k;
}

// A pair mean from two games whose goals are Poisson: the tested agent scores `base + mu`, the
// other `base`, so the mean goal difference per game is mu.
std::function<double(core::Rng&)> PoissonPairs(double base, double mu) {
  return [=](core::Rng& rng) {
    const double g1 = Poisson(rng, base + mu) - Poisson(rng, base);
    const double g2 = Poisson(rng, base + mu) - Poisson(rng, base);
    return 0.5 * (g1 + g2);
  };
}

// A pair mean drawn from a fixed distribution over {-1, -0.5, 0, 0.5, 1} (a pentanomial of
// goal differences), shifted by `shift` goals per game.
std::function<double(core::Rng&)> Pentanomial(std::vector<double> p, double shift) {
  return [=](core::Rng& rng) {
    const double u = rng.Uniform01();
    double c = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      c += p[k];
      if (u < c) return -1.0 + 0.5 * static_cast<double>(k) + shift;
    }
    return 1.0 + shift;
  };
}

struct Rates {
  int runs = 0;
  int accepted_h1 = 0;
  int accepted_h0 = 0;
  double mean_pairs = 0.0;
};

Rates Simulate(const core::SprtHypotheses& h, const std::function<double(core::Rng&)>& draw,
               int runs, std::uint64_t seed, int cap) {
  core::Rng rng(seed);
  Rates r;
  r.runs = runs;
  for (int k = 0; k < runs; ++k) {
    core::SequentialTest test(h);
    int n = 0;
    while (n < cap && test.Add(draw(rng)) == core::SprtDecision::kContinue) ++n;
    r.accepted_h1 += test.state().decision == core::SprtDecision::kAcceptH1;
    r.accepted_h0 += test.state().decision == core::SprtDecision::kAcceptH0;
    r.mean_pairs += static_cast<double>(test.state().n) / runs;
  }
  return r;
}

// The rate may exceed its nominal value by at most 3 binomial standard errors.
double Limit(double nominal, int runs) { return nominal + 3.0 * std::sqrt(nominal * (1 - nominal) / runs); }

}  // namespace

TEST_CASE("Wald's bounds and the LLR match hand-computed values", "[sprt]") {
  const core::SprtBounds b = core::WaldBounds(0.05, 0.05);
  CHECK(b.lower == Approx(-2.9444389791664403).epsilon(1e-12));  // ln(0.05 / 0.95)
  CHECK(b.upper == Approx(2.9444389791664403).epsilon(1e-12));
  const core::SprtBounds c = core::WaldBounds(0.05, 0.10);
  CHECK(c.lower == Approx(std::log(0.10 / 0.95)));
  CHECK(c.upper == Approx(std::log(0.90 / 0.05)));
  // n = 10, mean 0.2, variance (divisor n) 0.5: sum of squares 5, v = 5 / (10 - 5) = 1,
  // LLR = 10 * 0.3 * (0.4 - 0.3) / 2 = 0.15.
  CHECK(core::SprtLlr(10, 0.2, 0.5, 0.0, 0.3) == Approx(0.15).epsilon(1e-12));
  // Symmetric: a mean halfway between the hypotheses is no evidence either way.
  CHECK(core::SprtLlr(50, 0.15, 0.4, 0.0, 0.3) == Approx(0.0).margin(1e-12));
  CHECK(core::SprtLlr(0, 1.0, 0.0, 0.0, 0.3) == 0.0);
  CHECK(core::SprtLlr(5, 1.0, 0.3, 0.0, 0.3) == 0.0);  // divisor n - 5: undefined below 6 pairs
  // Zero variance is floored at 0.0625: 20 * 0.2 * (0.2 - 0.2) / ... = 0 at the midpoint, and
  // 20 * 0.3 * (1.0 - 0.3) / (2 * 0.0625) = 33.6 at mean 0.5.
  CHECK(core::SprtLlr(20, 0.1, 0.0, 0.0, 0.2) == Approx(0.0).margin(1e-12));
  CHECK(core::SprtLlr(20, 0.5, 0.0, 0.0, 0.3) == Approx(33.6));
}

TEST_CASE("a sequence of pair means decides where the hand computation says", "[sprt]") {
  const std::vector<double> pairs = {1, 0, 0.5, -0.5, 1, 1.5, 0, 1, 1, 0.5, 1.5, 1, 1, 1};
  // LLR after each pair (mean and sum of squares by hand, v = SS / (n - 5),
  // LLR = n * 0.3 * (2 mean - 0.3) / (2 v)); past ln 19 = 2.944 first at pair 12.
  const std::vector<double> llr = {0, 0, 0, 0, 0, 0.288, 0.49, 0.9227184466019416,
                                   1.4695081967213113, 1.9852941176470584, 2.545714285714285,
                                   3.326896551724137};
  core::SequentialTest test(core::SprtHypotheses{0.0, 0.3, 0.05, 0.05});
  for (std::size_t k = 0; k < llr.size(); ++k) {
    const core::SprtDecision d = test.Add(pairs[k]);
    INFO("pair " << k + 1);
    CHECK(test.state().llr == Approx(llr[k]).epsilon(1e-12));
    CHECK(d == (k + 1 < 12 ? core::SprtDecision::kContinue : core::SprtDecision::kAcceptH1));
  }
  CHECK(test.state().n == 12);
  CHECK(test.state().mean == Approx(0.7083333333333334));
  CHECK(test.state().variance == Approx(0.3524305555555556));
  // A decision is final: later pairs are not counted.
  CHECK(test.Add(-5.0) == core::SprtDecision::kAcceptH1);
  CHECK(test.state().n == 12);
}

TEST_CASE("all-tie pairs are floored, not infinite, and wait for the minimum", "[sprt]") {
  // Every pair mean 0: v = the floor 0.0625; LLR = n * 0.3 * (0 - 0.3) / (2 * 0.0625) = -0.72 n,
  // past ln(0.05 / 0.95) = -2.944 from pair 6 on; no decision before pair 8.
  core::SequentialTest test(core::SprtHypotheses{0.0, 0.3, 0.05, 0.05});
  int n = 0;
  while (test.Add(0.0) == core::SprtDecision::kContinue) {
    ++n;
    if (n >= 6) CHECK(test.state().llr < test.state().bounds.lower);  // it would have decided
  }
  CHECK(n + 1 == static_cast<int>(core::kSprtMinimumPairs));
  CHECK(test.state().llr == Approx(-0.72 * 8));
  CHECK(core::SprtDecisionName(test.state().decision) == "H0");
}

TEST_CASE("a difference far beyond d1 decides at the minimum", "[sprt]") {
  // +5 goals per game against H1 >= 0.3 (GoToTarget against Initial in the committed games):
  // pairs 5, 5.5, 4.5, ...: the variance is small, the LLR large.
  core::SequentialTest test(core::SprtHypotheses{0.0, 0.3, 0.05, 0.05});
  const std::vector<double> pairs = {5, 5.5, 4.5, 5, 6, 4, 5, 5.5};
  for (const double x : pairs) test.Add(x);
  CHECK(test.state().decision == core::SprtDecision::kAcceptH1);
  CHECK(test.state().n == 8);
}

TEST_CASE("bad hypotheses are named", "[sprt]") {
  CHECK(core::SprtHypothesesProblem({0.0, 0.3, 0.05, 0.05}).empty());
  CHECK_THAT(core::SprtHypothesesProblem({0.3, 0.3, 0.05, 0.05}), Catch::Contains("d0 < d1"));
  CHECK_THAT(core::SprtHypothesesProblem({0.0, NAN, 0.05, 0.05}), Catch::Contains("finite"));
  CHECK_THAT(core::SprtHypothesesProblem({0.0, 0.3, 0.0, 0.05}), Catch::Contains("(0, 0.5)"));
  CHECK_THAT(core::SprtHypothesesProblem({0.0, 0.3, 0.05, 0.7}), Catch::Contains("beta = 0.7"));
}

// Error rates by simulation (fixed seeds): pairings drawn from known distributions at the
// boundary of each hypothesis, the hardest case inside it. False positives: H1 accepted when
// the true difference is d0; false negatives: H1 not accepted when it is d1. The cap is far
// beyond the expected length, so undecided runs are rare (and count as errors for beta).
TEST_CASE("SPRT error rates stay within alpha and beta (simulated pairings)", "[sprt][simulation]") {
  constexpr int kRuns = 4000;
  constexpr int kCap = 20000;
  struct Case {
    const char* name;
    core::SprtHypotheses h;
    std::function<double(core::Rng&)> at_d0;
    std::function<double(core::Rng&)> at_d1;
  };
  const std::vector<double> penta = {0.05, 0.15, 0.6, 0.15, 0.05};  // mean 0, mostly ties
  const std::vector<Case> cases = {
      {"rare goals (0.1 a side), H0 <= 0, H1 >= 0.3", {0.0, 0.3, 0.05, 0.05},
       PoissonPairs(0.1, 0.0), PoissonPairs(0.1, 0.3)},
      {"few goals (0.3 a side)", {0.0, 0.3, 0.05, 0.05}, PoissonPairs(0.3, 0.0),
       PoissonPairs(0.3, 0.3)},
      {"many goals (1.0 a side)", {0.0, 0.3, 0.05, 0.05}, PoissonPairs(1.0, 0.0),
       PoissonPairs(1.0, 0.3)},
      {"a large difference, H0 <= 0.5, H1 >= 1.5, alpha 0.05, beta 0.1", {0.5, 1.5, 0.05, 0.10},
       PoissonPairs(1.0, 0.5), PoissonPairs(1.0, 1.5)},
      {"pentanomial, H0 <= 0, H1 >= 0.25", {0.0, 0.25, 0.05, 0.05}, Pentanomial(penta, 0.0),
       Pentanomial(penta, 0.25)},
  };
  std::uint64_t seed = 2026;
  for (const auto& c : cases) {
    const Rates fp = Simulate(c.h, c.at_d0, kRuns, ++seed, kCap);
    const Rates fn = Simulate(c.h, c.at_d1, kRuns, ++seed, kCap);
    const double fp_rate = static_cast<double>(fp.accepted_h1) / kRuns;
    const double fn_rate = 1.0 - static_cast<double>(fn.accepted_h1) / kRuns;
    INFO(c.name << ": false positives " << fp_rate << " (mean " << fp.mean_pairs
                << " pairs), false negatives " << fn_rate << " (mean " << fn.mean_pairs
                << " pairs)");
    CHECK(fp_rate <= Limit(c.h.alpha, kRuns));
    CHECK(fn_rate <= Limit(c.h.beta, kRuns));
    // Every run decided well before the cap (so beta is not met by running forever).
    CHECK(fp.accepted_h0 + fp.accepted_h1 == kRuns);
    CHECK(fn.accepted_h0 + fn.accepted_h1 == kRuns);
  }
}
