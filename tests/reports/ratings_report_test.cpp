// Ratings with bootstrap intervals: hand-computed fits, and recovery of known strengths from
// simulated leagues at the intervals' stated 95% rate.

#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/random.h"
#include "core/ratings.h"
#include "reports/ratings_report.h"

namespace {

using Catch::Detail::Approx;

league::GameRow Game(int pairing, int k, int g, const std::string& a, const std::string& b,
                     int left, int right, const char* status = league::kStatusOk) {
  league::GameRow row;
  row.game.pairing = pairing;
  row.game.pair_index = k;
  row.game.game_in_pair = g;
  row.game.left = g == 0 ? a : b;
  row.game.right = g == 0 ? b : a;
  league::GameResult r;
  r.status = status;
  r.score_left = left;
  r.score_right = right;
  row.result = r;
  return row;
}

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

// A round robin of side-swapped pairs whose games are drawn by `play(i, j)`, which returns the
// goals of i and of j (i plays left in game 0 of the pair, right in game 1).
template <typename Play>
std::vector<league::GameRow> League(const std::vector<std::string>& agents, int pairs, Play play) {
  std::vector<league::GameRow> games;
  int pairing = 0;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (std::size_t j = i + 1; j < agents.size(); ++j, ++pairing) {
      for (int k = 0; k < pairs; ++k) {
        for (int g = 0; g < 2; ++g) {
          const auto [gi, gj] = play(i, j);
          games.push_back(Game(pairing, k, g, agents[i], agents[j], g == 0 ? gi : gj, g == 0 ? gj : gi));
        }
      }
    }
  }
  return games;
}

}  // namespace

TEST_CASE("ratings of two agents match the closed forms") {
  // A against B: pair means +0.5, -1, +2 (complete) and one pair whose second game was aborted.
  // A's games: +1, 0, 0, -2, +3, +1, and +1 from the half-aborted pair: 4 wins, 2 ties, 1 loss.
  const std::vector<league::GameRow> games = {
      Game(0, 0, 0, "A", "B", 2, 1), Game(0, 0, 1, "A", "B", 0, 0), Game(0, 1, 0, "A", "B", 1, 1),
      Game(0, 1, 1, "A", "B", 2, 0), Game(0, 2, 0, "A", "B", 3, 0), Game(0, 2, 1, "A", "B", 1, 2),
      Game(0, 3, 0, "A", "B", 1, 0), Game(0, 3, 1, "A", "B", 0, 0, league::kStatusAborted)};
  reports::RatingsOptions o;
  o.bootstrap = 200;
  const reports::Ratings r = reports::ComputeRatings(games, {"A", "B"}, o);
  // Elo: the prior adds a third of a game to each outcome: 13/3, 7/3, 4/3; the two-player MLE
  // gives pi_A / pi_B = 13/4: 400 log10(3.25) = 204.75 Elo apart, +-102.37 around 0.
  CHECK(r.elo.ratings[0].value == Approx(200.0 * std::log10(3.25)).epsilon(1e-9));
  CHECK(r.elo.ratings[1].value == Approx(-200.0 * std::log10(3.25)).epsilon(1e-9));
  CHECK(r.nu == Approx((7.0 / 3.0) / std::sqrt(13.0 / 3.0 * 4.0 / 3.0)).epsilon(1e-9));
  // Goals: the mean of the complete pairs' means, 0.5, split +-0.25.
  CHECK(r.goals.ratings[0].value == Approx(0.25));
  CHECK(r.goals.ratings[1].value == Approx(-0.25));
  CHECK(r.games[0].games == 7);
  CHECK(r.games[0].wins == 4);
  CHECK(r.games[0].pairs == 3);
  // A replicate whose four draws are all the half-aborted pair has no complete pair and no goal
  // model: (1/4)^4 of them, about 1 in 256.
  CHECK(r.replicates_used >= 190);
  CHECK(r.replicates_used <= 200);
  CHECK(r.elo.ratings[0].lo <= r.elo.ratings[0].value);
  CHECK(r.elo.ratings[0].hi >= r.elo.ratings[0].value);
  CHECK(r.elo.los[0][1] + r.elo.los[1][0] == Approx(1.0));
  CHECK(r.elo.los[0][1] > 0.5);
  // The same seed gives the same intervals; another seed other ones.
  const reports::Ratings again = reports::ComputeRatings(games, {"A", "B"}, o);
  CHECK(again.elo.ratings[0].lo == r.elo.ratings[0].lo);
  o.seed = 2;
  const reports::Ratings other = reports::ComputeRatings(games, {"A", "B"}, o);
  CHECK((other.elo.ratings[0].lo != r.elo.ratings[0].lo || other.elo.los[0][1] != r.elo.los[0][1]));
  // Every format renders; the bootstrap count is checked.
  league::LeagueInfo info;
  info.config.name = "hand";
  info.config.agents = {"A", "B"};
  for (const auto format : {reports::Format::kText, reports::Format::kMarkdown, reports::Format::kCsv,
                            reports::Format::kLatex, reports::Format::kHtml}) {
    CHECK_THAT(reports::RenderRatingsReport(format, info, games, o), Catch::Contains("A"));
  }
  const auto j = nlohmann::json::parse(reports::RenderRatingsReport(reports::Format::kJson, info, games, o));
  CHECK(j["elo"]["ratings"][0]["rating"].get<double>() == Approx(200.0 * std::log10(3.25)));
  o.bootstrap = 10;
  CHECK_THROWS_WITH(reports::ComputeRatings(games, {"A", "B"}, o), Catch::Contains("--bootstrap 10"));
}

TEST_CASE("ratings recover known strengths within their 95% intervals at the stated rate") {
  // 100 simulated leagues each for both models, four agents, round robin of 30 side-swapped
  // pairs per pairing (360 games a league). Each agent's true (centred) rating should lie in
  // its interval in 95% of leagues; 400 intervals a model, so the observed rate must be at least
  // 0.95 - 3 binomial s.e. = 0.917.
  constexpr int kLeagues = 100;
  const std::vector<std::string> agents = {"P", "Q", "R", "S"};
  reports::RatingsOptions o;
  o.bootstrap = 200;
  core::Rng rng(20261217);

  // Elo: Davidson outcomes with true Elo -150, -50, +50, +150 and nu = 1 (a 1-0, 0-0 or 0-1 game).
  const std::vector<double> elo = {-150, -50, 50, 150};
  const double nu = 1.0;
  int elo_covered = 0;
  for (int league = 0; league < kLeagues; ++league) {
    const auto games = League(agents, 30, [&](std::size_t i, std::size_t j) {
      const double pi = std::pow(10.0, elo[i] / 400.0), pj = std::pow(10.0, elo[j] / 400.0);
      const double d = pi + pj + nu * std::sqrt(pi * pj);
      const double u = rng.Uniform01() * d;
      return u < pi ? std::pair{1, 0} : u < pi + pj ? std::pair{0, 1} : std::pair{0, 0};
    });
    o.seed = static_cast<std::uint64_t>(league);
    const auto r = reports::ComputeRatings(games, agents, o);
    for (std::size_t a = 0; a < agents.size(); ++a)
      elo_covered += r.elo.ratings[a].lo <= elo[a] && elo[a] <= r.elo.ratings[a].hi;
  }

  // Goals: Poisson goals, i scoring 1 + (g_i - g_j) / 2 and j 1 - (g_i - g_j) / 2 per game, so
  // the expected goal difference is g_i - g_j; true g = -0.3, -0.1, +0.1, +0.3.
  const std::vector<double> g = {-0.3, -0.1, 0.1, 0.3};
  int goals_covered = 0;
  for (int league = 0; league < kLeagues; ++league) {
    const auto games = League(agents, 30, [&](std::size_t i, std::size_t j) {
      const double half = 0.5 * (g[i] - g[j]);
      return std::pair{Poisson(rng, 1.0 + half), Poisson(rng, 1.0 - half)};
    });
    o.seed = static_cast<std::uint64_t>(league);
    const auto r = reports::ComputeRatings(games, agents, o);
    for (std::size_t a = 0; a < agents.size(); ++a)
      goals_covered += r.goals.ratings[a].lo <= g[a] && g[a] <= r.goals.ratings[a].hi;
  }
  const double total = 4.0 * kLeagues;
  INFO("Elo coverage " << elo_covered / total << ", goal coverage " << goals_covered / total);
  const double limit = 0.95 - 3.0 * std::sqrt(0.95 * 0.05 / total);
  CHECK(elo_covered / total >= limit);
  CHECK(goals_covered / total >= limit);
  // Not vacuous: the intervals are not so wide that they always cover.
  CHECK(elo_covered < 4 * kLeagues);
}
