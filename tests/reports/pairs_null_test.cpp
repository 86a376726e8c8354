// The pairs report (pentanomial, LOS, replayed sequential test) and the null-league check,
// against hand-computed figures.

#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "reports/null_report.h"
#include "reports/pairs_report.h"

namespace {

using Catch::Detail::Approx;

league::GameRow Game(int k, int g, int left, int right, const char* status = league::kStatusOk) {
  league::GameRow row;
  row.game.game_id = 2 * k + g;
  row.game.pairing = 0;
  row.game.pair_index = k;
  row.game.game_in_pair = g;
  row.game.left = g == 0 ? "A" : "B";
  row.game.right = g == 0 ? "B" : "A";
  row.game.seed = 100 + static_cast<std::uint64_t>(k);
  league::GameResult r;
  r.game_id = row.game.game_id;
  r.status = status;
  r.score_left = left;
  r.score_right = right;
  r.attempts = 1;
  row.result = r;
  return row;
}

league::LeagueInfo Info(std::vector<std::string> agents, int games_per_pairing, bool self_play = false) {
  league::LeagueInfo info;
  info.config.name = "hand";
  info.config.agents = std::move(agents);
  info.config.games_per_pairing = games_per_pairing;
  info.config.self_play = self_play;
  return info;
}

// A's view: pair 0 +1, 0 (WT); pair 1 0, -2 (LT); pair 2 +3, +1 (WW); pair 3 aborted; pair 4
// not played.
std::vector<league::GameRow> HandGames() {
  return {Game(0, 0, 2, 1), Game(0, 1, 0, 0), Game(1, 0, 1, 1), Game(1, 1, 2, 0),
          Game(2, 0, 3, 0), Game(2, 1, 1, 2), Game(3, 0, 1, 0), Game(3, 1, 0, 0, league::kStatusAborted)};
}

// A self-play game of X on seed `seed` with goals (side, time) and a world hash.
league::GameRow SelfPlay(int k, std::uint64_t seed, std::vector<std::pair<std::string, double>> goals,
                         const std::string& world) {
  league::GameRow row;
  row.game.game_id = k;
  row.game.pair_index = k;
  row.game.left = row.game.right = "X";
  row.game.seed = seed;
  league::GameResult r;
  r.status = league::kStatusOk;
  int left = 0, right = 0;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [side, t] : goals) {
    (side == "left" ? left : right) += 1;
    list.push_back({{"side", side}, {"time_s", t}, {"own_goal", false}});
  }
  r.score_left = left;
  r.score_right = right;
  r.telemetry = nlohmann::json{{"goals", list}, {"world_hash", world}}.dump();
  row.result = r;
  return row;
}

}  // namespace

TEST_CASE("pentanomial counts classify pair outcomes by points") {
  reports::Pentanomial p;
  p.Add(-1, -2);  // LL
  p.Add(0, -1);   // LT
  p.Add(0, 0);    // TT
  p.Add(2, -1);   // WL
  p.Add(-3, 1);   // WL (either order)
  p.Add(0, 4);    // WT
  p.Add(1, 1);    // WW
  CHECK(p == reports::Pentanomial{1, 1, 1, 2, 1, 1});
  CHECK(p.pairs() == 7);
  CHECK(p.ByPoints() == std::vector<int>{1, 1, 3, 1, 1});
}

TEST_CASE("the pairs report matches hand-computed counts, mean and LOS") {
  const auto r = reports::ComputePairs(Info({"A", "B"}, 10), HandGames(), std::nullopt);
  REQUIRE(r.pairings.size() == 1);
  const auto& p = r.pairings[0];
  CHECK(p.a == "A");
  CHECK(p.pentanomial == reports::Pentanomial{0, 1, 0, 0, 1, 1});
  CHECK(p.per_pair.n == 3);
  CHECK(p.per_pair.mean == Approx(0.5));  // (0.5 - 1 + 2) / 3
  CHECK(p.games == core::WinLossTie{3, 1, 2});
  // LOS = Phi((3 - 1) / sqrt(4)) = Phi(1) = 0.8413447461.
  CHECK(p.los == Approx(0.8413447461).epsilon(1e-9));
  CHECK(p.pairs_with_aborted == 1);
  CHECK(p.pairs_unfinished == 0);
  CHECK(p.pairs_not_played == 1);
  CHECK_FALSE(p.sprt);
  CHECK(reports::HeadToHeadLos(6, 2) == Approx(0.9213503964748574).epsilon(1e-9));
  CHECK(reports::HeadToHeadLos(0, 0) == 0.5);
}

TEST_CASE("the pairs report replays a sequential test up to the first gap") {
  // Three complete pairs, then the aborted pair (skipped, final), then a gap: 3 pairs counted,
  // below the minimum of 8 (and too few for the variance: LLR 0), so the test is still running.
  const auto r = reports::ComputePairs(Info({"A", "B"}, 10), HandGames(),
                                       core::SprtHypotheses{0.0, 0.3, 0.05, 0.05});
  REQUIRE(r.pairings[0].sprt);
  const auto& t = *r.pairings[0].sprt;
  CHECK(t.outcome == "running");
  CHECK(t.pairs_counted == 3);
  CHECK(t.pairs_aborted == 1);
  CHECK(t.state.mean == Approx(0.5));
  CHECK(t.state.variance == Approx(1.5));  // 4.5 / 3
  CHECK(t.state.llr == 0.0);
  for (const auto format : {reports::Format::kText, reports::Format::kMarkdown, reports::Format::kCsv,
                            reports::Format::kLatex, reports::Format::kHtml}) {
    const std::string out = reports::RenderPairsReport(format, Info({"A", "B"}, 10), HandGames(),
                                                       core::SprtHypotheses{0.0, 0.3, 0.05, 0.05});
    CHECK_THAT(out, Catch::Contains("running"));
  }
  const auto j = nlohmann::json::parse(reports::RenderPairsReport(
      reports::Format::kJson, Info({"A", "B"}, 10), HandGames()));
  CHECK(j["pairings"][0]["pentanomial"]["wt"] == 1);
  CHECK_FALSE(j.contains("sprt"));
}

TEST_CASE("the null check passes an unbiased self-play league and names the figures") {
  // Ten games on seeds 10..19; side (L - R) = 1, -1, 0, 1, -1, 0, 0, 0, 0, 0 (mean 0,
  // s^2 = 4/9, se = 0.2108); kick-off (L1 - R1) - (L2 - R2) = 1, 1, 0, -1, -1, 0, 2, -2, 0, 0
  // (mean 0, se = sqrt(12/90) = 0.3651); seed parity: even seeds side 1, 0, -1, 0, 0 and odd
  // -1, 1, 0, 0, 0, both mean 0, se of the difference sqrt(0.1 + 0.1).
  using G = std::vector<std::pair<std::string, double>>;
  const std::vector<G> goals = {{{"left", 100}}, {{"right", 400}}, {}, {{"left", 400}}, {{"right", 100}},
                                {}, {{"left", 50}, {"right", 500}}, {{"right", 50}, {"left", 500}}, {}, {}};
  std::vector<league::GameRow> games;
  for (int k = 0; k < 10; ++k) games.push_back(SelfPlay(k, 10 + k, goals[k], "w" + std::to_string(k)));
  const auto checks = reports::ComputeNullChecks(games, 300.0);
  REQUIRE(checks.size() == 1);
  const auto& c = checks[0];
  CHECK(c.games == 10);
  CHECK(c.distinct_games == 10);
  CHECK(c.figures[0].summary.mean == Approx(0.0).margin(1e-12));
  CHECK(c.figures[0].summary.se == Approx(std::sqrt(4.0 / 90.0)));
  CHECK(c.figures[1].summary.se == Approx(std::sqrt(12.0 / 90.0)));
  CHECK(c.figures[2].summary.se == Approx(std::sqrt(0.2)));
  CHECK(c.passes);
  CHECK_THAT(reports::RenderNullReport(reports::Format::kText, Info({"X"}, 10, true), games),
             Catch::Contains("no bias detected"));
}

TEST_CASE("the null check flags a side bias and a harness that ignores the seed") {
  std::vector<league::GameRow> games;
  for (int k = 0; k < 12; ++k) games.push_back(SelfPlay(k, 10 + k, {{"left", 100}}, "same"));
  const auto c = reports::ComputeNullChecks(games, 300.0).at(0);
  CHECK_FALSE(c.passes);
  CHECK(c.distinct_games == 1);
  CHECK_FALSE(c.figures[0].passes);  // side: +1 every game
  CHECK_FALSE(c.figures[1].passes);  // kick-off: the left team kicked off the first half
  const std::string text = reports::RenderNullReport(reports::Format::kText, Info({"X"}, 12, true), games);
  CHECK_THAT(text, Catch::Contains("BIASED: the seed does not change the game, side, kick-off"));
  // Too few games: no verdict. No self-play game at all: a usage error.
  games.resize(4);
  CHECK_THAT(reports::RenderNullReport(reports::Format::kCsv, Info({"X"}, 4, true), games),
             Catch::Contains("no verdict"));
  CHECK_THROWS_AS(reports::RenderNullReport(reports::Format::kText, Info({"A", "B"}, 10), HandGames()),
                  core::Error);
}
