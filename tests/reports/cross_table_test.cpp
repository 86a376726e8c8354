
#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "league/standings.h"
#include "reports/league_report.h"
#include "reports/table.h"

namespace {

using Catch::Detail::Approx;

// A game of pairing 0 (A vs B): pair k, game g (0: A left, 1: B left), the left and right score.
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
  if (std::string(status) != league::kStatusFailed) {
    r.score_left = left;
    r.score_right = right;
  }
  r.attempts = 1;
  r.error = std::string(status) == league::kStatusAborted ? "physics: NaN" : "";
  row.result = r;
  return row;
}

// Three complete pairs, then a pair whose second game was aborted:
//   pair 0: A-B 2-1 (A: +1), B-A 0-0 (A:  0)  -> pair mean +0.5
//   pair 1: A-B 1-1 (A:  0), B-A 2-0 (A: -2)  -> pair mean -1.0
//   pair 2: A-B 3-0 (A: +3), B-A 1-2 (A: +1)  -> pair mean +2.0
//   pair 3: A-B 1-0 (A: +1), B-A aborted
std::vector<league::GameRow> HandGames() {
  return {Game(0, 0, 2, 1), Game(0, 1, 0, 0), Game(1, 0, 1, 1), Game(1, 1, 2, 0),
          Game(2, 0, 3, 0), Game(2, 1, 1, 2), Game(3, 0, 1, 0), Game(3, 1, 0, 0, league::kStatusAborted)};
}

}  // namespace

TEST_CASE("cross table cells match hand-computed goal-difference statistics") {
  const auto t = reports::ComputeCrossTable(HandGames(), {"A", "B"});
  REQUIRE(t.cells[0][1]);
  const auto& ab = *t.cells[0][1];
  // Per game (A minus B), the 7 finished games: d = 1, 0, 0, -2, 3, 1, 1.
  //   mean = 4/7 = 0.571429; sum d^2 = 16; sum (d - mean)^2 = 16 - 7 (4/7)^2 = 96/7;
  //   s^2 = (96/7) / 6 = 16/7; se = sqrt(16/7 / 7) = 4/7 = 0.571429.
  CHECK(ab.games == 7);
  CHECK(ab.per_game.n == 7);
  CHECK(ab.per_game.mean == Approx(4.0 / 7.0));
  CHECK(ab.per_game.se == Approx(4.0 / 7.0));
  // Per pair, the 3 complete pairs: p = 0.5, -1, 2; mean = 0.5;
  //   sum (p - mean)^2 = 0 + 2.25 + 2.25 = 4.5; s_p^2 = 4.5 / 2 = 2.25; s_p = 1.5;
  //   se = 1.5 / sqrt(3) = 0.866025.
  CHECK(ab.per_pair.n == 3);
  CHECK(ab.per_pair.mean == Approx(0.5));
  CHECK(ab.per_pair.sd == Approx(1.5));
  CHECK(ab.per_pair.se == Approx(1.5 / std::sqrt(3.0)));
  CHECK(ab.pairs_with_aborted == 1);
  CHECK(ab.pairs_incomplete == 0);
  // t = 0.5 / 0.866025 = 0.57735 with 2 degrees of freedom: p = 2 (1 - T_2(0.57735)).
  // T_2(t) = 1/2 + t / (2 sqrt(2 + t^2)) = 0.5 + 0.57735 / (2 * 1.52753) = 0.688982; p = 0.622036.
  CHECK(ab.p_value == Approx(0.622036).epsilon(1e-5));
  // Column minus row is the negation; the standard errors are the same.
  REQUIRE(t.cells[1][0]);
  CHECK(t.cells[1][0]->per_pair.mean == Approx(-0.5));
  CHECK(t.cells[1][0]->per_game.se == Approx(ab.per_game.se));
  CHECK_FALSE(t.cells[0][0]);
  REQUIRE(t.aborted.size() == 1);
  CHECK(t.aborted[0].game.game_id == 7);
}

TEST_CASE("side bias is left minus right averaged over the two games of each pair") {
  const auto t = reports::ComputeCrossTable(HandGames(), {"A", "B"});
  // Left minus right per game: pair 0: 1, 0 -> 0.5; pair 1: 0, 2 -> 1; pair 2: 3, -1 -> 1.
  //   mean = 2.5 / 3 = 0.833333; deviations -1/3, 1/6, 1/6: sum of squares 1/6;
  //   s^2 = 1/12; se = sqrt(1/12 / 3) = 1/6.
  CHECK(t.side_bias.n == 3);
  CHECK(t.side_bias.mean == Approx(2.5 / 3.0));
  CHECK(t.side_bias.se == Approx(1.0 / 6.0));
}

TEST_CASE("self-play is left minus right over its distinct seeds") {
  auto games = HandGames();
  const int scores[][2] = {{1, 0}, {0, 0}, {2, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    league::GameRow row = Game(i, 0, scores[i][0], scores[i][1]);
    row.game.game_id = 100 + i;
    row.game.pairing = 1;
    row.game.left = row.game.right = "A";
    games.push_back(row);
  }
  const auto t = reports::ComputeCrossTable(games, {"A", "B"});
  REQUIRE(t.self_play.size() == 1);
  // d = 1, 0, 1, -1: mean 0.25; sum (d - mean)^2 = 0.5625 + 0.0625 + 0.5625 + 1.5625 = 2.75;
  //   s^2 = 2.75 / 3; se = sqrt(2.75 / 3 / 4) = 0.478714.
  CHECK(t.self_play[0].agent == "A");
  CHECK(t.self_play[0].left_minus_right.mean == Approx(0.25));
  CHECK(t.self_play[0].left_minus_right.se == Approx(std::sqrt(2.75 / 12.0)));
  // Self-play counts in no record.
  const auto records = league::AgentRecords(games, {"A", "B"});
  for (const auto& r : records) CHECK(r.games == 7);
}

TEST_CASE("records count wins, losses, ties, goals and 3/1/0 points, failures apart") {
  auto games = HandGames();
  games.push_back(Game(4, 0, 0, 0, league::kStatusFailed));
  const auto records = league::AgentRecords(games, {"B", "A"});
  REQUIRE(records.size() == 2);
  // A: +1 W, 0 T, 0 T, -2 L, +3 W, +1 W, +1 W -> 4 W, 1 L, 2 T, 14 points;
  //    goals for 2+0+1+0+3+2+1 = 9, against 1+0+1+2+0+1+0 = 5.
  const auto& a = records[0];
  CHECK(a.agent == "A");  // ranked first on points although listed second
  CHECK(a.wins == 4);
  CHECK(a.losses == 1);
  CHECK(a.ties == 2);
  CHECK(a.goals_for == 9);
  CHECK(a.goals_against == 5);
  CHECK(a.points() == 14);
  CHECK(a.aborted == 1);
  CHECK(a.failed == 1);
  const auto& b = records[1];
  CHECK(b.wins == 1);
  CHECK(b.losses == 4);
  CHECK(b.points() == 5);
  const auto head = league::PairingRecords(games, {league::Pairing{0, "A", "B", 5}});
  REQUIRE(head.size() == 1);
  auto against_b = a;
  against_b.opponent = "B";
  CHECK(head[0] == against_b);  // A's whole record is against B
}

TEST_CASE("cross table text shows the paired and the per-game figures") {
  league::LeagueInfo info;
  info.config.name = "hand";
  info.config.agents = {"A", "B"};
  info.config.games_per_pairing = 8;
  const std::string text =
      reports::RenderLeagueReport(reports::ReportKind::kCross, reports::Format::kText, info, HandGames());
  // Paired mean +0.50 (se .87); per game +0.57 (se .57) differs, so both are shown.
  CHECK_THAT(text, Catch::Contains("+0.50 (.87) [+0.57 .57]"));
  CHECK_THAT(text, Catch::Contains("-0.50 (.87) [-0.57 .57]"));
  CHECK_THAT(text, Catch::Contains("A vs B: 1 pair(s) with an aborted game"));
  CHECK_THAT(text, Catch::Contains("Side bias (left minus right) over 3"));
  const auto json = nlohmann::json::parse(
      reports::RenderLeagueReport(reports::ReportKind::kCross, reports::Format::kJson, info, HandGames()));
  CHECK(json["cells"][0]["per_pair"]["n"] == 3);
  CHECK(json["aborted"][0]["game_id"] == 7);
}

TEST_CASE("figures print as the paper prints them") {
  CHECK(reports::FormatMean(0.2) == "+0.20");
  CHECK(reports::FormatMean(-1.654) == "-1.65");
  CHECK(reports::FormatMean(-0.001) == "+0.00");
  CHECK(reports::FormatMean(NAN) == "n/a");
  CHECK(reports::FormatSe(0.08) == ".08");
  CHECK(reports::FormatSe(1.25) == "1.25");
  CHECK(reports::FormatSe(NAN) == "n/a");
}

TEST_CASE("tables render in every format with the format's escaping") {
  reports::Table t;
  t.title = "T_1 & co";
  t.header = {"name", "value"};
  t.rows = {{"a,b \"q\"", "1|2"}, {"<x>", "50%"}};
  t.notes = {"note"};
  CHECK(reports::RenderCsv(t) == "name,value\n\"a,b \"\"q\"\"\",1|2\n<x>,50%\n");
  CHECK_THAT(reports::RenderMarkdown({t}), Catch::Contains("| a,b \"q\" | 1\\|2 |"));
  CHECK_THAT(reports::RenderLatex({t}), Catch::Contains("\\caption{T\\_1 \\& co}"));
  CHECK_THAT(reports::RenderLatex({t}), Catch::Contains("50\\% \\\\"));
  CHECK_THAT(reports::RenderHtml({t}, "p"), Catch::Contains("<td>&lt;x&gt;</td>"));
  const std::string text = reports::RenderText({t});
  CHECK_THAT(text, Catch::Contains("a,b \"q\"    1|2"));
  CHECK_THAT(text, Catch::Contains("<x>        50%"));
  CHECK(reports::ParseFormat("latex") == reports::Format::kLatex);
  CHECK_THROWS_WITH(reports::ParseFormat("svg"), Catch::Contains("accepted: text, markdown, csv, latex, html, json"));
  CHECK_THROWS_WITH(reports::ParseReportKind("crosss"), Catch::Contains("accepted: cross, record, games"));
}
