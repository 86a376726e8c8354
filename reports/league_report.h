#pragma once
// League reports (DESIGN 6.5; the paper's Table 3): the cross table of mean goal difference,
// row minus column, with two standard errors: per side-swapped pair (primary: s_p / sqrt(m) over
// the m complete pairs, harness-anchors 5.5.2) and per game (as the paper: s / sqrt(n) over the
// n finished games, 5.5.1); side bias and self-play as left minus right over distinct seeds; the
// record table (wins, losses, ties, goals for and against, points 3/1/0); the raw games.
// Aborted (physics) and failed (infrastructure) games are left out of every figure and listed.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/stats.h"
#include "league/store.h"
#include "reports/table.h"

namespace reports {

struct CrossCell {
  int games = 0;                  ///< finished (ok) games between row and column
  core::Summary per_game;         ///< d = goals(row) - goals(column), one value per game
  core::Summary per_pair;         ///< (d1 + d2) / 2 over complete side-swapped pairs
  int pairs_with_aborted = 0;     ///< pairs left out: a game of theirs was aborted
  int pairs_incomplete = 0;       ///< pairs left out: a game failed or is not played yet
  double p_value = 0.0;           ///< two-sided paired t-test of mean 0; NaN below 2 pairs
};

struct SelfPlay {
  std::string agent;
  core::Summary left_minus_right;  ///< over distinct seeds (one game each)
};

struct CrossTable {
  std::vector<std::string> agents;
  /// cells[r][c] for r != c where the two met; empty elsewhere.
  std::vector<std::vector<std::optional<CrossCell>>> cells;
  /// Left minus right over complete side-swapped pairs of distinct agents: the pair's mean of
  /// (left - right) cancels the agents' difference and leaves the side's effect.
  core::Summary side_bias;
  std::vector<SelfPlay> self_play;
  std::vector<league::GameRow> aborted;
  std::vector<league::GameRow> failed;
  int not_played = 0;
};

CrossTable ComputeCrossTable(const std::vector<league::GameRow>& games,
                             const std::vector<std::string>& agents);

enum class ReportKind { kCross, kRecord, kGames };

/// The report kinds this build implements: cross, record, games.
std::vector<std::string> ReportKindNames();
ReportKind ParseReportKind(std::string_view name);

/// "+0.20" (sign always shown), "n/a" for NaN.
std::string FormatMean(double value);
/// ".08" as the paper prints a standard error; "1.25" from 1 up; "n/a" for NaN.
std::string FormatSe(double value);

/// Renders one report of a league store's contents.
std::string RenderLeagueReport(ReportKind kind, Format format, const league::LeagueInfo& info,
                               const std::vector<league::GameRow>& games);

/// JSON of a summary: {"n":..,"mean":..,"sd":..,"se":..}; NaN becomes null.
nlohmann::json SummaryJson(const core::Summary& summary);

}  // namespace reports
