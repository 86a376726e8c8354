#pragma once
// Ratings of players from their results against each other (pure statistics; reports/ratings.h
// turns league games into these inputs):
//   Davidson (1970) ties model, Bradley-Terry with draws: for players i and j with strengths
//   pi = exp(r),  P(i wins) = pi_i / D,  P(tie) = nu sqrt(pi_i pi_j) / D,  P(j wins) = pi_j / D,
//   D = pi_i + pi_j + nu sqrt(pi_i pi_j). Fitted by maximum likelihood (Newton's method on the
//   concave log-likelihood in r and ln nu), ratings centred to mean 0. Elo = 400 log10(pi), so a
//   difference of 400 Elo makes the stronger player's win odds 10 (ties aside).
//   Goal difference: the mean goal difference of i against j is g_i - g_j; g fitted by least
//   squares over observations weighted by their count, centred to mean 0.
// Both need the players' graph of results to be connected (an error names a player cut off).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace core {

/// Results of player i against player j (i != j): wins of i, ties, wins of j.
struct HeadToHead {
  std::size_t i = 0;
  std::size_t j = 0;
  double wins_i = 0.0;
  double ties = 0.0;
  double wins_j = 0.0;
};

struct DavidsonFit {
  std::vector<double> r;  ///< natural-log strengths, mean 0
  double nu = 0.0;        ///< tie parameter
  int iterations = 0;
};

/// Elo points per natural-log unit of strength: 400 / ln 10.
double EloPerLogUnit();

/// Fits the Davidson model. `prior_games` virtual games are added to every pair of players that
/// met, split equally between a win, a tie and a loss (a prior in the spirit of BayesElo's
/// virtual draws; ties alone would not do, since nu can grow with the strength gap), which
/// keeps every estimate finite when a player won every game or no game was tied.
/// Throws core::Error if the results do not connect all `players`.
DavidsonFit FitDavidson(std::size_t players, std::span<const HeadToHead> results,
                        double prior_games);

/// One observation of the goal-difference model: the mean goal difference of i against j per
/// game, over `weight` units (e.g. side-swapped pairs).
struct GoalObservation {
  std::size_t i = 0;
  std::size_t j = 0;
  double mean_difference = 0.0;
  double weight = 1.0;
};

/// Least-squares goal ratings g (mean 0): minimises sum weight * (mean - (g_i - g_j))^2.
std::vector<double> FitGoalRatings(std::size_t players, std::span<const GoalObservation> observations);

/// Empty if every player is connected to player 0 through pairs with positive weight, else a
/// message naming the first player that is not.
std::string ConnectivityProblem(std::size_t players,
                                const std::vector<std::pair<std::size_t, std::size_t>>& edges);

/// Percentile of a sample (linear interpolation between order statistics; p in [0, 1]); NaN for
/// an empty sample. Sorts a copy.
double Percentile(std::vector<double> values, double p);

}  // namespace core
