#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/sqlite.h"
#include "league/store.h"
#include "reports/fidelity_report.h"
#include "reports/table.h"
#include "tests/support/temp_dir.h"
#include "tests/support/usage_error.h"

namespace {

using Catch::Detail::Approx;

league::LeagueConfig Config(const std::string& profile, int games_per_pairing,
                            std::vector<std::string> agents, std::uint64_t seed = 7) {
  league::LeagueConfig c;
  c.name = "fidelity-" + profile;
  c.agents = std::move(agents);
  c.games_per_pairing = games_per_pairing;
  c.half_seconds = 300.0;
  c.profile = profile;
  c.seed = seed;
  return c;
}

// A result for the scheduled game of `store` with this left agent and pair index.
league::GameResult Result(league::LeagueStore& store, const std::string& left, int pair_index,
                          const char* status, int score_left, int score_right, int falls_left,
                          int falls_right) {
  for (const auto& g : store.Schedule()) {
    if (g.left != left || g.pair_index != pair_index) continue;
    league::GameResult r;
    r.game_id = g.game_id;
    r.status = status;
    r.attempts = 1;
    if (std::string(status) == league::kStatusOk) {
      r.score_left = score_left;
      r.score_right = score_right;
      r.telemetry = nlohmann::json{{"falls", {{"left", falls_left}, {"right", falls_right}}}}.dump();
    } else {
      r.error = "physics: NaN in body 3";
    }
    return r;
  }
  FAIL("no game with left " << left << " in pair " << pair_index);
  return {};
}

// The games in both stores (A plays left in pair k game 0, B in game 1; same seed per pair):
//   game  left-right  fast: score  falls L R   faithful: score  falls L R
//   g1    A-B (k 0)         2-1         3 1              1-1        4 1
//   g2    B-A (k 0)         0-0         2 2              1-0        2 3
//   g3    A-B (k 1)         1-1         0 4              2-0        1 5
//   g4    B-A (k 1)         3-0         1 5              3-1        0 6
// Pair 2: A-B aborted in faithful (ok in fast), B-A not played in faithful (ok in fast).
// Pair 3: scheduled in fast only (8 games there, 6 in faithful).
// The faithful store lists its agents as B, A: its game 0 is B-A, so game ids differ between
// the stores and only (left, right, seed, half seconds) can match them.
struct Stores {
  test_support::TempDir dir{"fidelity"};
  std::string fast = dir.File("fast.db");
  std::string faithful = dir.File("faithful.db");
  Stores() {
    auto f = league::LeagueStore::Create(fast, Config("fast", 8, {"A", "B"}), "test");
    f.WriteResults({Result(f, "A", 0, league::kStatusOk, 2, 1, 3, 1),
                    Result(f, "B", 0, league::kStatusOk, 0, 0, 2, 2),
                    Result(f, "A", 1, league::kStatusOk, 1, 1, 0, 4),
                    Result(f, "B", 1, league::kStatusOk, 3, 0, 1, 5),
                    Result(f, "A", 2, league::kStatusOk, 1, 0, 0, 0),
                    Result(f, "B", 2, league::kStatusOk, 1, 0, 0, 0),
                    Result(f, "A", 3, league::kStatusOk, 1, 0, 0, 0),
                    Result(f, "B", 3, league::kStatusOk, 1, 0, 0, 0)});
    auto s = league::LeagueStore::Create(faithful, Config("faithful", 6, {"B", "A"}), "test");
    s.WriteResults({Result(s, "A", 0, league::kStatusOk, 1, 1, 4, 1),
                    Result(s, "B", 0, league::kStatusOk, 1, 0, 2, 3),
                    Result(s, "A", 1, league::kStatusOk, 2, 0, 1, 5),
                    Result(s, "B", 1, league::kStatusOk, 3, 1, 0, 6),
                    Result(s, "A", 2, league::kStatusAborted, 0, 0, 0, 0)});
  }
};

const reports::FidelityMetric& Metric(const reports::FidelityReport& r, const std::string& name,
                                      const std::string& agent = "") {
  for (const auto& m : r.metrics)
    if (m.name == name && m.agent == agent) return m;
  FAIL("no metric " << name << " " << agent);
  return r.metrics.front();
}

std::string UsageMessage(const std::function<void()>& f) { return test_support::UsageErrorOf(f); }

// A plain game for the struct-level cases: A left, B right.
reports::FidelityGame Plain(std::uint64_t seed, int left_goals, int falls_each) {
  reports::FidelityGame g;
  g.game_id = static_cast<std::int64_t>(seed);
  g.left = "A";
  g.right = "B";
  g.seed = seed;
  g.half_seconds = 300.0;
  g.status = league::kStatusOk;
  g.score_left = left_goals;
  g.score_right = 0;
  g.falls_left = falls_each;
  g.falls_right = falls_each;
  return g;
}

}  // namespace

TEST_CASE("fidelity statistics match hand-computed means, paired and Welch standard errors") {
  Stores s;
  const auto stores = reports::LoadFidelityStores({s.fast, s.faithful});
  CHECK(stores[0].profile == "fast");
  CHECK(stores[1].profile == "faithful");
  const auto r = reports::ComputeFidelity(stores[0], stores[1]);
  CHECK(r.matched == 4);

  // Total goals: fast x = 3, 0, 2, 3 (mean 2); faithful y = 2, 1, 2, 4 (mean 2.25).
  //   d = y - x = -1, 1, 0, 1: mean 0.25; sum (d - 0.25)^2 = 1.5625 + .5625 + .0625 + .5625 =
  //   2.75; s_d^2 = 2.75 / 3; paired se = sqrt(2.75 / 3) / 2 = 0.478714.
  //   s_x^2 = (1 + 4 + 0 + 1) / 3 = 2; s_y^2 = (.0625 + 1.5625 + .0625 + 3.0625) / 3 = 4.75 / 3;
  //   Welch se = sqrt(2 / 4 + 4.75 / 12) = sqrt(0.895833) = 0.946485 > paired: the verdict's SE.
  //   |0.25| <= 2 * 0.946485: agree.
  const auto& goals = Metric(r, "total goals per game");
  CHECK(goals.difference.n == 4);
  CHECK(goals.first.mean == Approx(2.0));
  CHECK(goals.second.mean == Approx(2.25));
  CHECK(goals.difference.mean == Approx(0.25));
  CHECK(goals.difference.se == Approx(std::sqrt(2.75 / 3.0) / 2.0));
  CHECK(goals.welch_se == Approx(std::sqrt(2.0 / 4.0 + 4.75 / 12.0)));
  CHECK(goals.verdict_se_welch);
  CHECK(goals.verdict_se == Approx(goals.welch_se));
  CHECK(goals.verdict == reports::FidelityVerdict::kAgree);

  // Goal difference, left minus right: x = 1, 0, 0, 3 (mean 1); y = 0, 1, 2, 2 (mean 1.25).
  //   d = -1, 1, 2, -1: mean 0.25; sum (d - 0.25)^2 = 1.5625 + .5625 + 3.0625 + 1.5625 = 6.75;
  //   s_d = sqrt(2.25) = 1.5; paired se = 0.75. s_x^2 = 6 / 3 = 2; s_y^2 = 2.75 / 3;
  //   Welch se = sqrt(2 / 4 + 2.75 / 12) = 0.853913.
  const auto& diff = Metric(r, "goal difference per game (left - right)");
  CHECK(diff.first.mean == Approx(1.0));
  CHECK(diff.second.mean == Approx(1.25));
  CHECK(diff.difference.se == Approx(0.75));
  CHECK(diff.welch_se == Approx(std::sqrt(0.5 + 2.75 / 12.0)));

  // Falls of both teams: x = 4, 4, 4, 6 (mean 4.5); y = 5, 5, 6, 6 (mean 5.5).
  //   d = 1, 1, 2, 0: mean 1; s_d^2 = 2 / 3; paired se = sqrt(2 / 3) / 2 = 0.408248.
  //   s_x^2 = 3 / 3 = 1; s_y^2 = 1 / 3; Welch se = sqrt(1 / 4 + 1 / 12) = 0.577350.
  const auto& falls = Metric(r, "falls per game (both teams)");
  CHECK(falls.first.mean == Approx(4.5));
  CHECK(falls.second.mean == Approx(5.5));
  CHECK(falls.difference.mean == Approx(1.0));
  CHECK(falls.difference.se == Approx(std::sqrt(2.0 / 3.0) / 2.0));
  CHECK(falls.welch_se == Approx(std::sqrt(1.0 / 3.0)));
  CHECK(falls.verdict == reports::FidelityVerdict::kAgree);

  // A's team (left in g1, g3; right in g2, g4): x = 3, 2, 0, 5; y = 4, 3, 1, 6.
  //   d = 1, 1, 1, 1: paired se 0, so the paired SE alone would call it a difference;
  //   s_x^2 = s_y^2 = (.25 + .25 + 6.25 + 6.25) / 3 = 13 / 3; Welch se = sqrt(13 / 6) = 1.471960;
  //   |1| <= 2.94: agree.
  const auto& a = Metric(r, "falls per game", "A");
  CHECK(a.first.mean == Approx(2.5));
  CHECK(a.second.mean == Approx(3.5));
  CHECK(a.difference.se == Approx(0.0).margin(1e-12));
  CHECK(a.welch_se == Approx(std::sqrt(13.0 / 6.0)));
  CHECK(a.verdict_se_welch);
  CHECK(a.verdict == reports::FidelityVerdict::kAgree);
  // B's team: x = 1, 2, 4, 1; y = 1, 2, 5, 0; d = 0, 0, 1, -1: mean 0, s_d^2 = 2 / 3.
  const auto& b = Metric(r, "falls per game", "B");
  CHECK(b.difference.mean == Approx(0.0).margin(1e-12));
  CHECK(b.difference.se == Approx(std::sqrt(2.0 / 3.0) / 2.0));
  CHECK(r.metrics.size() == 5);
}

TEST_CASE("fidelity matches by agents and seed and lists the games left out by reason") {
  Stores s;
  const auto stores = reports::LoadFidelityStores({s.fast, s.faithful});
  const auto r = reports::ComputeFidelity(stores[0], stores[1]);
  // 8 fast games: 4 matched; pair 2: one aborted in faithful, one not played there; pair 3
  // (2 games) is not in the faithful schedule.
  CHECK(r.LeftOutCount() == 4);
  std::map<std::string, std::size_t> reasons;
  for (const auto& g : r.left_out) reasons[g.reason] = g.games.size();
  CHECK(reasons["aborted in faithful (physics)"] == 1);
  CHECK(reasons["not played yet in faithful"] == 1);
  CHECK(reasons["not in the schedule of faithful"] == 2);
  const std::string text = reports::RenderFidelityReport(reports::Format::kText, r);
  CHECK_THAT(text, Catch::Contains("Matched: 4 game(s)"));
  CHECK_THAT(text, Catch::Contains("physics: NaN in body 3"));  // the aborted game is named
  CHECK_THAT(text, Catch::Contains("faithful - fast"));
  CHECK_THAT(text, Catch::Contains("the larger was Welch for every metric"));
  const auto j = nlohmann::json::parse(reports::RenderFidelityReport(reports::Format::kJson, r));
  CHECK(j.at("matched") == 4);
  CHECK(j.at("metrics").size() == 5);
  CHECK(j.at("metrics")[0].at("verdict") == "agree");
  const std::string csv = reports::RenderFidelityReport(reports::Format::kCsv, r);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 6);  // header and five metrics
}

TEST_CASE("fidelity verdicts: a shift without spread differs, a paired SE larger than Welch wins") {
  reports::FidelityStore fast{"f.db", "f", "fast", {Plain(1, 1, 0), Plain(2, 2, 0), Plain(3, 3, 0)}};
  reports::FidelityStore faithful{"s.db", "s", "faithful",
                                  {Plain(1, 3, 1), Plain(2, 2, 1), Plain(3, 1, 1)}};
  const auto r = reports::ComputeFidelity(fast, faithful);
  // Total goals x = 1, 2, 3; y = 3, 2, 1; d = 2, 0, -2: mean 0, s_d = 2, paired se =
  // 2 / sqrt(3) = 1.154701; s_x = s_y = 1, Welch se = sqrt(2 / 3) = 0.816497: paired is larger.
  const auto& goals = Metric(r, "total goals per game");
  CHECK(goals.difference.se == Approx(2.0 / std::sqrt(3.0)));
  CHECK(goals.welch_se == Approx(std::sqrt(2.0 / 3.0)));
  CHECK_FALSE(goals.verdict_se_welch);
  CHECK(goals.verdict_se == Approx(goals.difference.se));
  CHECK(goals.verdict == reports::FidelityVerdict::kAgree);
  // Falls 0 in every fast game, 2 in every faithful one: difference 2, both SEs 0: differ.
  const auto& falls = Metric(r, "falls per game (both teams)");
  CHECK(falls.difference.mean == Approx(2.0));
  CHECK(falls.verdict == reports::FidelityVerdict::kDiffer);
  const std::string markdown = reports::RenderFidelityReport(reports::Format::kMarkdown, r);
  CHECK_THAT(markdown, Catch::Contains("| differ |") && Catch::Contains("paired for every metric"));

  // One matched game: no standard error, no verdict.
  const auto one = reports::ComputeFidelity(
      reports::FidelityStore{"f.db", "f", "fast", {Plain(1, 1, 0)}},
      reports::FidelityStore{"s.db", "s", "faithful", {Plain(1, 1, 0)}});
  CHECK(one.metrics.front().verdict == reports::FidelityVerdict::kUndecided);
}

TEST_CASE("fidelity refuses missing files, non-league files, a wrong count, one profile, no match") {
  Stores s;
  const std::string missing = s.dir.File("nope.db");
  auto message = UsageMessage([&] { reports::LoadFidelityStores({s.fast, missing}); });
  CHECK_THAT(message, Catch::Contains(missing) && Catch::Contains("no such file") &&
                          Catch::Contains("holowalk league run"));

  const std::string text_file = s.dir.File("notes.txt");
  std::ofstream(text_file) << "not a database\n";
  message = UsageMessage([&] { reports::LoadFidelityStores({text_file, s.faithful}); });
  CHECK_THAT(message, Catch::Contains(text_file) && Catch::Contains("not an SQLite database"));

  const std::string other = s.dir.File("other.db");
  {
    core::Database db(other);
    db.Run("CREATE TABLE unrelated (x INTEGER)");
  }
  message = UsageMessage([&] { reports::LoadFidelityStores({s.fast, other}); });
  CHECK_THAT(message, Catch::Contains(other) && Catch::Contains("not a league store"));

  message = UsageMessage([&] { reports::LoadFidelityStores({s.fast}); });
  CHECK_THAT(message, Catch::Contains("given 1 time") && Catch::Contains("--db FAST.db --db FAITHFUL.db"));
  message = UsageMessage([&] { reports::LoadFidelityStores({s.fast, s.faithful, s.fast}); });
  CHECK_THAT(message, Catch::Contains("given 3 time"));

  const auto fast = reports::LoadFidelityStore(s.fast);
  message = UsageMessage([&] { reports::ComputeFidelity(fast, fast); });
  CHECK_THAT(message, Catch::Contains("both stores are profile fast") &&
                          Catch::Contains("fidelity compares a fast and a faithful store"));

  // Another league seed: the same agents and sides, but no seed in common.
  const std::string reseeded = s.dir.File("reseeded.db");
  league::LeagueStore::Create(reseeded, Config("faithful", 4, {"A", "B"}, 8), "test");
  message = UsageMessage(
      [&] { reports::ComputeFidelity(fast, reports::LoadFidelityStore(reseeded)); });
  CHECK_THAT(message, Catch::Contains("no game of fast") && Catch::Contains("left agent, right agent, seed"));
}
