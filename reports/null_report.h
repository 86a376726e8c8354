#pragma once
// The null-league check (`holowalk report null`, `holowalk league null`): an agent against
// itself, one game per seed, must show no effect of the harness. From a league's self-play
// games (status ok), per agent:
//   side      left minus right goals per game
//   kick-off  goals of the team kicking off a half minus the other's, summed over the two
//             halves (the left team kicks off the first half, the right team the second, 2011
//             rules): (L1 - R1) - (L2 - R2), from the goal times in the game record
//   seed      (a) the games on distinct seeds differ (distinct world hashes: a harness that
//             ignores the seed plays one game n times); (b) left minus right on even seeds
//             against odd seeds, a split that has nothing to do with the sides
// Verdict per figure: |mean| <= 2 standard errors (two-sided, about 5% false alarms each; with
// three figures about 14% that at least one fires by chance); the harness passes when every
// figure does and the games differ. Fewer than 10 games: no verdict.

#include <string>
#include <vector>

#include "core/stats.h"
#include "league/store.h"
#include "reports/table.h"

namespace reports {

inline constexpr double kNullCheckSe = 2.0;  ///< |mean| <= this many standard errors passes
inline constexpr std::size_t kNullCheckMinimumGames = 10;

struct NullFigure {
  std::string name;      ///< "side", "kick-off", "seed parity"
  core::Summary summary; ///< for "seed parity": mean = even - odd, se of the difference
  bool passes = false;   ///< |mean| <= kNullCheckSe * se (false without enough games)
};

struct NullCheck {
  std::string agent;
  int games = 0;
  int distinct_games = 0;        ///< by world hash (or score line and goal times without one)
  int games_without_goal_times = 0;  ///< left out of the kick-off figure
  std::vector<NullFigure> figures;
  bool enough = false;           ///< at least kNullCheckMinimumGames games
  bool passes = false;
};

std::vector<NullCheck> ComputeNullChecks(const std::vector<league::GameRow>& games,
                                         double half_seconds);

/// Throws a usage error when the store has no self-play game.
std::string RenderNullReport(Format format, const league::LeagueInfo& info,
                             const std::vector<league::GameRow>& games);

}  // namespace reports
