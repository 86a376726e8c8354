#pragma once
// The fidelity report, game part (DESIGN 4 and 6.5): do the fast and the faithful physics
// profiles agree on games? Two league stores (`holowalk league run`), one per profile, are
// matched game by game on (left agent, right agent, seed, half seconds); only games that are ok
// in both count. For each metric (total goals per game, goal difference left minus right per
// game, falls per game of both teams, falls per game of each agent's team, falls read from the
// record's telemetry "falls": {"left": n, "right": n}) the report gives the mean in each store,
// the paired difference (second minus first) with its standard error s_d / sqrt(n) over the
// matched games, the unpaired (Welch) standard error sqrt(s1^2 / n + s2^2 / n), and the verdict
// "agree" when |difference| <= 2 SE, SE the larger of the two: games are chaotic, so sharing a
// seed need not make the two profiles' games alike, and the paired SE alone could be too small.
// Games left out are counted by reason (not scheduled in the other store, not played yet,
// aborted, failed, no falls in the telemetry).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/stats.h"
#include "league/store.h"
#include "reports/table.h"

namespace reports {

/// One scheduled game of a league store, as the fidelity report needs it.
struct FidelityGame {
  std::int64_t game_id = 0;
  std::string left;
  std::string right;
  std::uint64_t seed = 0;
  double half_seconds = 0.0;
  std::string status;  ///< league::kStatusOk, kStatusAborted, kStatusFailed; empty: not played
  std::optional<int> score_left;
  std::optional<int> score_right;
  std::optional<int> falls_left;  ///< telemetry falls.left (the left team's robots together)
  std::optional<int> falls_right;
  std::string error;
};

/// A league store's profile and its whole schedule with results.
struct FidelityStore {
  std::string path;
  std::string league;   ///< the league's name
  std::string profile;  ///< the league config's physics profile
  std::vector<FidelityGame> games;
};

FidelityGame FidelityGameOf(const league::GameRow& row, double half_seconds);
FidelityStore FidelityStoreOf(const std::string& path, const league::LeagueInfo& info,
                              const std::vector<league::GameRow>& games);

/// Opens a league store read-only. A usage error names the file when it does not exist or is
/// not a league store, and says what `report fidelity` reads.
FidelityStore LoadFidelityStore(const std::string& path);
/// Exactly two paths (a usage error otherwise, naming them), each loaded as above.
std::vector<FidelityStore> LoadFidelityStores(const std::vector<std::string>& paths);

enum class FidelityVerdict { kAgree, kDiffer, kUndecided };  ///< undecided: fewer than 2 games

struct FidelityMetric {
  std::string name;   ///< "total goals per game", "goal difference per game (left - right)", ...
  std::string agent;  ///< per-agent falls: the agent; empty for the game metrics
  core::Summary first;       ///< the metric over the matched games in the first store
  core::Summary second;      ///< in the second store
  core::Summary difference;  ///< second - first per matched game; its se is the paired SE
  double welch_se = 0.0;     ///< sqrt(s1^2 / n + s2^2 / n); NaN below 2 games
  double verdict_se = 0.0;   ///< max(paired SE, Welch SE)
  bool verdict_se_welch = false;  ///< the Welch SE was the larger
  FidelityVerdict verdict = FidelityVerdict::kUndecided;
};

/// Games left out for one reason.
struct FidelityLeftOut {
  std::string reason;              ///< "not played yet in faithful", ...
  std::vector<std::string> games;  ///< one label each
  bool list = false;               ///< aborted or failed: the report names the games
};

struct FidelityReport {
  FidelityStore first;  ///< schedules kept for the report's header; games unused
  FidelityStore second;
  std::size_t matched = 0;
  std::vector<FidelityMetric> metrics;
  std::vector<FidelityLeftOut> left_out;  ///< in order of first occurrence
  std::size_t LeftOutCount() const;
};

/// Matches the two stores' games and computes every metric. Usage errors: the two stores have
/// the same profile; no game is ok in both.
FidelityReport ComputeFidelity(const FidelityStore& first, const FidelityStore& second);

/// "agree", "differ", "n/a".
std::string FidelityVerdictName(FidelityVerdict verdict);

/// text, markdown, latex, html: the metrics table with notes; csv: one row per metric; json:
/// the numbers.
std::string RenderFidelityReport(Format format, const FidelityReport& report);

}  // namespace reports
