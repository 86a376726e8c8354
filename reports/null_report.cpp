#include "reports/null_report.h"

#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/text.h"
#include "reports/league_report.h"

namespace reports {
namespace {

using league::GameRow;
using nlohmann::json;

json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

struct GameFigures {
  double side = 0.0;
  bool has_kick_off = false;
  double kick_off = 0.0;
  std::string identity;
};

GameFigures Figures(const GameRow& row, double half_seconds) {
  GameFigures f;
  const auto& r = *row.result;
  f.side = *r.score_left - *r.score_right;
  json telemetry = json::object();
  try {
    telemetry = json::parse(r.telemetry);
  } catch (const json::exception&) {
  }
  f.identity = telemetry.contains("world_hash") && telemetry["world_hash"].is_string()
                   ? telemetry["world_hash"].get<std::string>()
                   : fmt::format("{}-{} {}", *r.score_left, *r.score_right,
                                 telemetry.value("goals", json::array()).dump());
  if (!telemetry.contains("goals") || !telemetry["goals"].is_array()) return f;
  double l1 = 0, r1 = 0, l2 = 0, r2 = 0;
  for (const auto& g : telemetry["goals"]) {
    if (!g.contains("side") || !g.contains("time_s") || !g["time_s"].is_number()) return f;
    const bool left = g["side"] == "left";
    const bool first = g["time_s"].get<double>() < half_seconds;
    (first ? (left ? l1 : r1) : (left ? l2 : r2)) += 1.0;
  }
  if (l1 + l2 != *r.score_left || r1 + r2 != *r.score_right) return f;  // goal list incomplete
  f.has_kick_off = true;
  f.kick_off = (l1 - r1) - (l2 - r2);
  return f;
}

NullFigure Figure(std::string name, const core::Summary& s, bool enough) {
  NullFigure f{std::move(name), s, false};
  f.passes = enough && std::isfinite(s.se) && std::fabs(s.mean) <= kNullCheckSe * s.se + 1e-12;
  return f;
}

std::string Verdict(const NullCheck& c) {
  if (!c.enough)
    return fmt::format("no verdict: {} games, at least {} needed", c.games, kNullCheckMinimumGames);
  if (c.passes) return "no bias detected";
  std::vector<std::string> failed;
  if (c.distinct_games < 2) failed.push_back("the seed does not change the game");
  for (const auto& f : c.figures)
    if (!f.passes) failed.push_back(f.name);
  return "BIASED: " + core::Join(failed, ", ");
}

}  // namespace

std::vector<NullCheck> ComputeNullChecks(const std::vector<GameRow>& games, double half_seconds) {
  std::map<std::string, std::vector<const GameRow*>> by_agent;
  std::vector<std::string> order;
  for (const auto& row : games) {
    if (row.game.left != row.game.right || !row.ok()) continue;
    if (!by_agent.count(row.game.left)) order.push_back(row.game.left);
    by_agent[row.game.left].push_back(&row);
  }
  std::vector<NullCheck> out;
  for (const auto& agent : order) {
    NullCheck c;
    c.agent = agent;
    std::vector<double> side, kick_off, even, odd;
    std::set<std::string> identities;
    for (const GameRow* row : by_agent[agent]) {
      const GameFigures f = Figures(*row, half_seconds);
      side.push_back(f.side);
      (row->game.seed % 2 == 0 ? even : odd).push_back(f.side);
      if (f.has_kick_off) {
        kick_off.push_back(f.kick_off);
      } else {
        ++c.games_without_goal_times;
      }
      identities.insert(f.identity);
    }
    c.games = static_cast<int>(side.size());
    c.distinct_games = static_cast<int>(identities.size());
    c.enough = side.size() >= kNullCheckMinimumGames;
    c.figures.push_back(Figure("side", core::Summarize(side), c.enough));
    c.figures.push_back(Figure("kick-off", core::Summarize(kick_off),
                               c.enough && kick_off.size() >= kNullCheckMinimumGames));
    const core::Summary e = core::Summarize(even), o = core::Summarize(odd);
    core::Summary parity;
    parity.n = side.size();
    parity.mean = e.mean - o.mean;
    parity.se = std::sqrt(e.se * e.se + o.se * o.se);
    parity.sd = NAN;
    c.figures.push_back(Figure("seed parity", parity, c.enough && e.n >= 2 && o.n >= 2));
    c.passes = c.enough && c.distinct_games >= 2;
    for (const auto& f : c.figures) c.passes = c.passes && f.passes;
    out.push_back(std::move(c));
  }
  return out;
}

std::string RenderNullReport(Format format, const league::LeagueInfo& info,
                             const std::vector<GameRow>& games) {
  const auto checks = ComputeNullChecks(games, info.config.half_seconds);
  if (checks.empty()) {
    throw core::UsageError(
        "league \"{}\" has no finished self-play game; the null check needs an agent against "
        "itself: `holowalk league null --agent NAME --db F`, or a league with self_play = true",
        info.config.name);
  }
  if (format == Format::kJson) {
    json out = json::array();
    for (const auto& c : checks) {
      json figures = json::array();
      for (const auto& f : c.figures)
        figures.push_back({{"figure", f.name}, {"n", f.summary.n}, {"mean", Number(f.summary.mean)},
                           {"se", Number(f.summary.se)}, {"passes", f.passes}});
      out.push_back({{"agent", c.agent}, {"games", c.games}, {"distinct_games", c.distinct_games},
                     {"games_without_goal_times", c.games_without_goal_times},
                     {"figures", figures}, {"enough_games", c.enough}, {"passes", c.passes},
                     {"verdict", Verdict(c)}});
    }
    json j = {{"league", info.config.name}, {"config_hash", info.config_hash},
              {"report", "null"}, {"test", fmt::format("|mean| <= {} s.e. per figure", kNullCheckSe)},
              {"checks", out}};
    return j.dump(2) + "\n";
  }
  Table t;
  t.title = fmt::format("League \"{}\": null check (self-play, one game per seed)", info.config.name);
  t.header = {"agent", "games", "distinct", "side L-R", "kick-off", "seed parity (even-odd)", "verdict"};
  t.left_columns = 1;
  const auto cell = [](const NullFigure& f) {
    return fmt::format("{} ({}){}", FormatMean(f.summary.mean), FormatSe(f.summary.se),
                       f.passes ? "" : " *");
  };
  for (const auto& c : checks) {
    t.rows.push_back({c.agent, fmt::format("{}", c.games), fmt::format("{}", c.distinct_games),
                      cell(c.figures[0]), cell(c.figures[1]), cell(c.figures[2]), Verdict(c)});
  }
  t.notes.push_back(fmt::format(
      "Goals per game, mean (s.e.). side: left minus right; kick-off: the kicking-off team's "
      "goals minus the other's, over both halves ((L1 - R1) - (L2 - R2)); seed parity: left minus "
      "right on even seeds minus odd seeds. A figure passes when |mean| <= {} s.e. (* marks one "
      "that does not); distinct: games with distinct world hashes (a harness ignoring the seed "
      "plays one game again and again).",
      kNullCheckSe));
  for (const auto& c : checks) {
    if (c.games_without_goal_times > 0)
      t.notes.push_back(fmt::format("{}: {} game(s) without complete goal times, left out of the "
                                    "kick-off figure.",
                                    c.agent, c.games_without_goal_times));
  }
  if (format == Format::kCsv) {
    Table csv;
    csv.header = {"agent", "figure", "n", "mean", "se", "passes", "verdict"};
    for (const auto& c : checks)
      for (const auto& f : c.figures)
        csv.rows.push_back({c.agent, f.name, fmt::format("{}", f.summary.n),
                            std::isfinite(f.summary.mean) ? fmt::format("{}", f.summary.mean) : "",
                            std::isfinite(f.summary.se) ? fmt::format("{}", f.summary.se) : "",
                            f.passes ? "true" : "false", Verdict(c)});
    return RenderCsv(csv);
  }
  return Render(format, {t}, fmt::format("holowalk league {} null check", info.config.name));
}

}  // namespace reports
