#include "core/ratings.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/error.h"

TEST_CASE("Davidson fit of two players matches the closed form", "[ratings]") {
  // With two players the MLE reproduces the observed frequencies: 6 wins, 2 ties, 2 losses give
  // pi_1 / pi_2 = 6 / 2 = 3 (r difference ln 3, 400 log10 3 = 190.85 Elo) and
  // nu = p_tie / sqrt(p_win p_loss) = 0.2 / sqrt(0.12) = 0.57735.
  const std::vector<core::HeadToHead> results = {{0, 1, 6.0, 2.0, 2.0}};
  const core::DavidsonFit fit = core::FitDavidson(2, results, 0.0);
  REQUIRE(fit.r.size() == 2);
  CHECK(fit.r[0] - fit.r[1] == Approx(std::log(3.0)).epsilon(1e-9));
  CHECK(fit.r[0] + fit.r[1] == Approx(0.0).margin(1e-12));
  CHECK(core::EloPerLogUnit() * (fit.r[0] - fit.r[1]) == Approx(190.84850188786498).epsilon(1e-9));
  CHECK(fit.nu == Approx(0.5773502691896258).epsilon(1e-9));
}

TEST_CASE("Davidson fit: the prior keeps a clean sweep finite, even data gives zeros", "[ratings]") {
  // 10 wins, no tie, no loss: the MLE is infinite. One virtual game split into a third of a win,
  // a tie and a loss gives the closed form on 10 1/3, 1/3, 1/3: pi_1 / pi_2 = 31 and
  // nu = (1/3) / sqrt((31/3) (1/3)) = 1 / sqrt(31).
  const std::vector<core::HeadToHead> sweep = {{0, 1, 10.0, 0.0, 0.0}};
  const core::DavidsonFit fit = core::FitDavidson(2, sweep, 1.0);
  CHECK(fit.r[0] - fit.r[1] == Approx(std::log(31.0)).epsilon(1e-9));
  CHECK(fit.nu == Approx(1.0 / std::sqrt(31.0)).epsilon(1e-9));
  // A round robin of three where every pairing is even: all strengths 0.
  const std::vector<core::HeadToHead> even = {{0, 1, 3, 4, 3}, {1, 2, 5, 2, 5}, {0, 2, 1, 8, 1}};
  const core::DavidsonFit flat = core::FitDavidson(3, even, 0.0);
  for (const double r : flat.r) CHECK(r == Approx(0.0).margin(1e-9));
}

TEST_CASE("Davidson fit rejects results that do not connect the players", "[ratings]") {
  const std::vector<core::HeadToHead> split = {{0, 1, 3, 1, 2}, {2, 3, 1, 1, 1}};
  CHECK_THROWS_WITH(core::FitDavidson(4, split, 1.0), Catch::Contains("player 2"));
}

TEST_CASE("goal ratings are the least-squares solution", "[ratings]") {
  // Consistent differences: A - B = 1, B - C = 0.5, A - C = 1.5 give (1, 0, -0.5) minus the mean.
  const std::vector<core::GoalObservation> consistent = {{0, 1, 1.0, 3}, {1, 2, 0.5, 5}, {0, 2, 1.5, 1}};
  const auto g = core::FitGoalRatings(3, consistent);
  CHECK(g[0] == Approx(1.0 - 0.5 / 3.0));
  CHECK(g[1] == Approx(-0.5 / 3.0));
  CHECK(g[2] == Approx(-0.5 - 0.5 / 3.0));
  // Inconsistent, equal weights: A - B = 1, B - C = 1, A - C = 0. Minimising
  // (x - 1)^2 + (y - 1)^2 + (x + y)^2 over x = gA - gB, y = gB - gC gives x = y = 1/3.
  const std::vector<core::GoalObservation> loop = {{0, 1, 1.0, 1}, {1, 2, 1.0, 1}, {0, 2, 0.0, 1}};
  const auto h = core::FitGoalRatings(3, loop);
  CHECK(h[0] == Approx(1.0 / 3.0));
  CHECK(h[1] == Approx(0.0).margin(1e-12));
  CHECK(h[2] == Approx(-1.0 / 3.0));
  // Weights matter: the heavier observation wins more of the disagreement.
  const std::vector<core::GoalObservation> weighted = {{0, 1, 1.0, 3}, {0, 1, 0.0, 1}};
  const auto w = core::FitGoalRatings(2, weighted);
  CHECK(w[0] - w[1] == Approx(0.75));
  CHECK_THROWS_AS(core::FitGoalRatings(3, weighted), core::Error);
}

TEST_CASE("percentiles interpolate between order statistics", "[ratings]") {
  CHECK(core::Percentile({3, 1, 2, 4, 5}, 0.5) == 3.0);
  CHECK(core::Percentile({3, 1, 2, 4, 5}, 0.25) == 2.0);
  CHECK(core::Percentile({1, 2}, 0.975) == Approx(1.975));
  CHECK(core::Percentile({7}, 0.025) == 7.0);
  CHECK(std::isnan(core::Percentile({}, 0.5)));
}
