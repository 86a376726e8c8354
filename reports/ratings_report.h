#pragma once
// The ratings report (`holowalk report ratings`): one rating per agent from every game of a
// league between distinct agents (self-play, aborted and failed games left out), in two models
// (core/ratings.h):
//   Elo       the Davidson ties model on win / tie / loss, on the Elo scale (400 log10 of the
//             strength), mean 0; one virtual game per pairing that met (a third each of a win, a
//             tie and a loss: a weak prior) keeps an agent that won every game finite
//   goals     least squares on the mean goal difference per game of complete side-swapped pairs:
//             rating difference = expected goal difference per game, mean 0
// Intervals: 95% percentile bootstrap over side-swapped pairs, resampled within each pairing
// (a pair is the unit because its two games share a seed), B replicates from a stated seed, so
// the same store, B and seed print the same intervals. LOS(i, j): the fraction of replicates in
// which i's rating is above j's (ties count half), the likelihood that i is better than j.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "league/store.h"
#include "reports/table.h"

namespace reports {

struct RatingsOptions {
  int bootstrap = 1000;        ///< replicates (>= 100 for 95% intervals worth printing)
  std::uint64_t seed = 1;      ///< of the bootstrap
  double prior_games = 1.0;    ///< virtual games per pairing in the Elo model (a third each W/T/L)
};

struct AgentRating {
  std::string agent;
  double value = 0.0;  ///< Elo points, or goals per game
  double lo = 0.0;     ///< 95% interval
  double hi = 0.0;
};

struct RatingModel {
  std::string name;    ///< "elo" or "goals"
  std::vector<AgentRating> ratings;  ///< in league order
  /// los[i][j]: P(agent i better than agent j), from the bootstrap.
  std::vector<std::vector<double>> los;
};

struct AgentGames {
  std::string agent;
  int games = 0;  ///< ok games against other agents
  int wins = 0;
  int ties = 0;
  int losses = 0;
  int pairs = 0;  ///< complete side-swapped pairs
};

struct Ratings {
  std::vector<std::string> agents;
  RatingModel elo;
  RatingModel goals;
  double nu = 0.0;  ///< Davidson tie parameter
  std::vector<AgentGames> games;
  RatingsOptions options;
  int replicates_used = 0;  ///< bootstrap replicates that could be fitted
};

/// Throws core::Error (usage) if the games do not connect every agent.
Ratings ComputeRatings(const std::vector<league::GameRow>& games,
                       const std::vector<std::string>& agents, const RatingsOptions& options);

std::string RenderRatingsReport(Format format, const league::LeagueInfo& info,
                                const std::vector<league::GameRow>& games,
                                const RatingsOptions& options);

}  // namespace reports
