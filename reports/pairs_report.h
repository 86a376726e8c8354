#pragma once
// The pairs report (`holowalk report pairs`): for each pairing of distinct agents, the
// distribution of its side-swapped pair outcomes from the first agent's view, as fastchess
// reports chess pairs ("pentanomial"): both lost (LL), lost + tied (LT), both tied (TT) or won +
// lost (WL), won + tied (WT), both won (WW), by points 0, 0.5, 1, 1.5, 2 of 2 (TT and WL are
// counted apart too). Beside it: the mean goal difference per game over the complete pairs with
// its paired standard error, the games' win/tie/loss, the head-to-head likelihood of superiority
// LOS = Phi((W - L) / sqrt(W + L)) (fastchess's), and the pairing's sequential test: the
// league's own ([sprt]) or, with hypotheses given to the report, the test replayed on the
// stored pairs in schedule order (where it would have stopped). Pairs with an aborted game, and
// unfinished pairs, are left out of the counts and reported.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sprt.h"
#include "core/stats.h"
#include "league/sprt.h"
#include "league/store.h"
#include "reports/table.h"

namespace reports {

/// Pair outcomes by the first agent's points in the two games (win 1, tie 1/2, loss 0).
struct Pentanomial {
  int ll = 0;  ///< 0 points: both lost
  int lt = 0;  ///< 1/2: a loss and a tie
  int tt = 0;  ///< 1: both tied
  int wl = 0;  ///< 1: a win and a loss
  int wt = 0;  ///< 3/2: a win and a tie
  int ww = 0;  ///< 2: both won
  int pairs() const { return ll + lt + tt + wl + wt + ww; }
  /// Counts by points 0, 1/2, 1, 3/2, 2 (tt + wl in the middle).
  std::vector<int> ByPoints() const { return {ll, lt, tt + wl, wt, ww}; }
  void Add(double first_game_difference, double second_game_difference);
  bool operator==(const Pentanomial&) const = default;
};

/// Fastchess's likelihood of superiority from win and loss counts: Phi((W - L) / sqrt(W + L));
/// 0.5 with no decisive game.
double HeadToHeadLos(int wins, int losses);

struct PairingPairs {
  std::string a;  ///< the view: a's goals minus b's
  std::string b;
  Pentanomial pentanomial;
  core::Summary per_pair;  ///< mean goal difference per game over the complete pairs
  core::WinLossTie games;  ///< over the games of the complete pairs
  double los = 0.5;
  int pairs_with_aborted = 0;
  int pairs_unfinished = 0;  ///< a game stored, but not both with a final result
  int pairs_not_played = 0;  ///< no game stored (not played yet, or stopped by the test)
  std::optional<league::PairingTest> sprt;
};

struct PairsReport {
  std::vector<PairingPairs> pairings;
  std::optional<core::SprtHypotheses> hypotheses;  ///< of the sequential tests shown
  bool replayed = false;  ///< hypotheses given to the report, not the league's own
};

/// `replay`: hypotheses to test every pairing with (replaying the test); empty: the league's
/// own [sprt], if any.
PairsReport ComputePairs(const league::LeagueInfo& info, const std::vector<league::GameRow>& games,
                         const std::optional<core::SprtHypotheses>& replay);

std::string RenderPairsReport(Format format, const league::LeagueInfo& info,
                              const std::vector<league::GameRow>& games,
                              const std::optional<core::SprtHypotheses>& replay = std::nullopt);

}  // namespace reports
