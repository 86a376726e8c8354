#include "reports/league_report.h"

#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "core/error.h"
#include "core/text.h"
#include "league/standings.h"

namespace reports {
namespace {

using league::GameRow;
using nlohmann::json;

json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

// Goal difference of a finished game seen from `agent`.
double GoalDifference(const GameRow& row, const std::string& agent) {
  const int left = *row.result->score_left;
  const int right = *row.result->score_right;
  return row.game.left == agent ? left - right : right - left;
}

double LeftMinusRight(const GameRow& row) {
  return *row.result->score_left - *row.result->score_right;
}

bool Aborted(const GameRow* row) { return row && row->result && row->result->status == league::kStatusAborted; }

std::string GameLabel(const GameRow& row) {
  return fmt::format("game {} ({} vs {}, seed {})", row.game.game_id + 1, row.game.left,
                     row.game.right, row.game.seed);
}

double PValue(const core::Summary& s) {
  if (s.n < 2 || !std::isfinite(s.se)) return NAN;
  if (s.se == 0.0) return s.mean == 0.0 ? 1.0 : 0.0;
  return core::TwoSidedPValue(s.mean / s.se, static_cast<double>(s.n - 1));
}

CrossCell Negated(CrossCell cell) {
  cell.per_game.mean = -cell.per_game.mean;
  cell.per_pair.mean = -cell.per_pair.mean;
  return cell;
}

std::string CellText(const CrossCell& cell) {
  const std::string pair = FormatMean(cell.per_pair.mean);
  const std::string game = FormatMean(cell.per_game.mean);
  if (pair == game) return fmt::format("{} ({}) [{}]", pair, FormatSe(cell.per_pair.se), FormatSe(cell.per_game.se));
  return fmt::format("{} ({}) [{} {}]", pair, FormatSe(cell.per_pair.se), game,
                     FormatSe(cell.per_game.se));
}

std::string SummaryText(const core::Summary& s) {
  return fmt::format("{} ({})", FormatMean(s.mean), FormatSe(s.se));
}

const std::vector<league::Pairing> PairingsOf(const league::LeagueInfo& info) {
  return league::MakePairings(info.config);
}

// ---- cross -------------------------------------------------------------------------------

std::vector<Table> CrossTables(const CrossTable& t, const std::string& name) {
  Table table;
  table.title = fmt::format("League \"{}\": mean goal difference, row minus column", name);
  table.header.push_back("");
  for (const auto& a : t.agents) table.header.push_back(a);
  std::map<std::string, const SelfPlay*> self;
  for (const auto& s : t.self_play) self[s.agent] = &s;
  std::size_t min_pairs = SIZE_MAX, max_pairs = 0, min_games = SIZE_MAX, max_games = 0;
  std::vector<std::string> left_out;
  for (std::size_t r = 0; r < t.agents.size(); ++r) {
    std::vector<std::string> row{t.agents[r]};
    for (std::size_t c = 0; c < t.agents.size(); ++c) {
      if (r == c) {
        const auto it = self.find(t.agents[r]);
        row.push_back(it == self.end() ? "-" : "self " + SummaryText(it->second->left_minus_right));
        continue;
      }
      const auto& cell = t.cells[r][c];
      if (!cell) {
        row.push_back("-");
        continue;
      }
      row.push_back(CellText(*cell));
      min_pairs = std::min(min_pairs, cell->per_pair.n);
      max_pairs = std::max(max_pairs, cell->per_pair.n);
      min_games = std::min(min_games, static_cast<std::size_t>(cell->games));
      max_games = std::max(max_games, static_cast<std::size_t>(cell->games));
      if (r < c && (cell->pairs_with_aborted > 0 || cell->pairs_incomplete > 0)) {
        left_out.push_back(fmt::format("{} vs {}: {} pair(s) with an aborted game, {} incomplete",
                                       t.agents[r], t.agents[c], cell->pairs_with_aborted,
                                       cell->pairs_incomplete));
      }
    }
    table.rows.push_back(std::move(row));
  }
  table.notes.push_back(
      "Cell: mean goal difference over complete side-swapped pairs (paired s.e., primary) "
      "[per-game s.e., as the paper; with the per-game mean where it differs].");
  if (max_pairs > 0) {
    const auto range = [](std::size_t lo, std::size_t hi) {
      return lo == hi ? fmt::format("{}", lo) : fmt::format("{} to {}", lo, hi);
    };
    table.notes.push_back(fmt::format("Per cell: {} complete pairs, {} finished games.",
                                      range(min_pairs, max_pairs), range(min_games, max_games)));
  }
  if (!left_out.empty()) {
    table.notes.push_back("Pairs left out of the paired figures: " + core::Join(left_out, "; ") + ".");
  }
  table.notes.push_back(fmt::format(
      "Side bias (left minus right) over {} side-swapped pairs of distinct seeds: {}.",
      t.side_bias.n, SummaryText(t.side_bias)));
  for (const auto& s : t.self_play) {
    table.notes.push_back(fmt::format("Self-play {} (left minus right) over {} distinct seeds: {}.",
                                      s.agent, s.left_minus_right.n,
                                      SummaryText(s.left_minus_right)));
  }
  if (!t.aborted.empty()) {
    std::vector<std::string> items;
    for (const auto& g : t.aborted) items.push_back(GameLabel(g) + ": " + g.result->error);
    table.notes.push_back(fmt::format("Aborted games (physics; final; not in the statistics): {}: {}.",
                                      t.aborted.size(), core::Join(items, "; ")));
  }
  if (!t.failed.empty()) {
    std::vector<std::string> items;
    for (const auto& g : t.failed)
      items.push_back(fmt::format("{} after {} attempts", GameLabel(g), g.result->attempts));
    table.notes.push_back(fmt::format(
        "Failed games (infrastructure: crash, hang or bad record after retries, or a worker that "
        "refused its command line; not in the statistics; `league resume` plays them again): "
        "{}: {}.",
        t.failed.size(), core::Join(items, "; ")));
  }
  if (t.not_played > 0) table.notes.push_back(fmt::format("Not played yet: {} games.", t.not_played));
  return {table};
}

Table CrossCsv(const CrossTable& t) {
  Table table;
  table.header = {"row",     "column",       "games",          "mean_per_game", "se_per_game",
                  "pairs",   "mean_per_pair", "se_per_pair",    "p_value_paired",
                  "pairs_with_aborted_game", "pairs_incomplete"};
  const auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); };
  for (std::size_t r = 0; r < t.agents.size(); ++r) {
    for (std::size_t c = 0; c < t.agents.size(); ++c) {
      const auto& cell = t.cells[r][c];
      if (!cell) continue;
      table.rows.push_back({t.agents[r], t.agents[c], fmt::format("{}", cell->games),
                            num(cell->per_game.mean), num(cell->per_game.se),
                            fmt::format("{}", cell->per_pair.n), num(cell->per_pair.mean),
                            num(cell->per_pair.se), num(cell->p_value),
                            fmt::format("{}", cell->pairs_with_aborted),
                            fmt::format("{}", cell->pairs_incomplete)});
    }
  }
  for (const auto& s : t.self_play) {
    table.rows.push_back({s.agent, s.agent, fmt::format("{}", s.left_minus_right.n),
                          num(s.left_minus_right.mean), num(s.left_minus_right.se), "", "", "",
                          "", "", ""});
  }
  table.rows.push_back({"(left side)", "(right side)", "", "", "",
                        fmt::format("{}", t.side_bias.n), num(t.side_bias.mean),
                        num(t.side_bias.se), num(PValue(t.side_bias)), "", ""});
  return table;
}

json GameRefJson(const GameRow& g) {
  return {{"game_id", g.game.game_id}, {"left", g.game.left},          {"right", g.game.right},
          {"seed", g.game.seed},       {"attempts", g.result->attempts}, {"error", g.result->error}};
}

json CrossJson(const CrossTable& t) {
  json cells = json::array();
  for (std::size_t r = 0; r < t.agents.size(); ++r) {
    for (std::size_t c = 0; c < t.agents.size(); ++c) {
      const auto& cell = t.cells[r][c];
      if (!cell) continue;
      cells.push_back({{"row", t.agents[r]},
                       {"column", t.agents[c]},
                       {"games", cell->games},
                       {"per_game", SummaryJson(cell->per_game)},
                       {"per_pair", SummaryJson(cell->per_pair)},
                       {"p_value_paired", Number(cell->p_value)},
                       {"pairs_with_aborted_game", cell->pairs_with_aborted},
                       {"pairs_incomplete", cell->pairs_incomplete}});
    }
  }
  json self = json::array();
  for (const auto& s : t.self_play)
    self.push_back({{"agent", s.agent}, {"left_minus_right", SummaryJson(s.left_minus_right)}});
  json aborted = json::array(), failed = json::array();
  for (const auto& g : t.aborted) aborted.push_back(GameRefJson(g));
  for (const auto& g : t.failed) failed.push_back(GameRefJson(g));
  return {{"agents", t.agents},
          {"cells", cells},
          {"side_bias", SummaryJson(t.side_bias)},
          {"self_play", self},
          {"aborted", aborted},
          {"failed", failed},
          {"not_played", t.not_played}};
}

// ---- record ------------------------------------------------------------------------------

std::vector<std::string> RecordCells(const league::Record& r) {
  return {fmt::format("{}", r.games),          fmt::format("{}", r.wins),
          fmt::format("{}", r.losses),         fmt::format("{}", r.ties),
          fmt::format("{}", r.goals_for),      fmt::format("{}", r.goals_against),
          fmt::format("{:+d}", r.goal_difference()), fmt::format("{}", r.points()),
          fmt::format("{}", r.aborted),        fmt::format("{}", r.failed)};
}

const std::vector<std::string> kRecordHeader = {"games", "W",  "L",   "T",       "GF",
                                                "GA",    "GD", "Pts", "aborted", "failed"};

std::vector<Table> RecordTables(const std::vector<league::Record>& agents,
                                const std::vector<league::Record>& pairings, const std::string& name) {
  Table standings;
  standings.title = fmt::format("League \"{}\": standings (points 3/1/0)", name);
  standings.header = {"rank", "agent"};
  standings.header.insert(standings.header.end(), kRecordHeader.begin(), kRecordHeader.end());
  standings.left_columns = 2;
  int rank = 0;
  for (const auto& r : agents) {
    std::vector<std::string> row{fmt::format("{}", ++rank), r.agent};
    const auto cells = RecordCells(r);
    row.insert(row.end(), cells.begin(), cells.end());
    standings.rows.push_back(std::move(row));
  }
  standings.notes.push_back(
      "Self-play, aborted (physics) and failed (infrastructure) games count neither as a win "
      "nor as a loss.");
  Table head;
  head.title = "Head to head (first agent's view)";
  head.header = {"agent", "opponent"};
  head.header.insert(head.header.end(), kRecordHeader.begin(), kRecordHeader.end());
  head.left_columns = 2;
  for (const auto& r : pairings) {
    std::vector<std::string> row{r.agent, r.opponent};
    const auto cells = RecordCells(r);
    row.insert(row.end(), cells.begin(), cells.end());
    head.rows.push_back(std::move(row));
  }
  return {standings, head};
}

Table RecordCsv(const std::vector<league::Record>& agents, const std::vector<league::Record>& pairings) {
  Table table;
  table.header = {"scope", "agent", "opponent", "games", "wins", "losses", "ties", "goals_for",
                  "goals_against", "goal_difference", "points", "aborted", "failed"};
  const auto add = [&](const char* scope, const league::Record& r) {
    std::vector<std::string> row{scope, r.agent, r.opponent};
    auto cells = RecordCells(r);
    cells[6] = fmt::format("{}", r.goal_difference());
    row.insert(row.end(), cells.begin(), cells.end());
    table.rows.push_back(std::move(row));
  };
  for (const auto& r : agents) add("total", r);
  for (const auto& r : pairings) add("pairing", r);
  return table;
}

json RecordJson(const league::Record& r) {
  json j = {{"agent", r.agent},     {"games", r.games},         {"wins", r.wins},
            {"losses", r.losses},   {"ties", r.ties},           {"goals_for", r.goals_for},
            {"goals_against", r.goals_against}, {"goal_difference", r.goal_difference()},
            {"points", r.points()}, {"aborted", r.aborted},     {"failed", r.failed}};
  if (!r.opponent.empty()) j["opponent"] = r.opponent;
  return j;
}

// ---- games -------------------------------------------------------------------------------

std::string Status(const GameRow& g) { return g.result ? g.result->status : "pending"; }

std::string Score(const std::optional<int>& s) { return s ? fmt::format("{}", *s) : ""; }

Table GamesTable(const std::vector<GameRow>& games, bool full) {
  Table table;
  if (full) {
    table.header = {"game_id",  "pairing", "pair_index", "game_in_pair", "left",
                    "right",    "seed",    "status",     "score_left",   "score_right",
                    "left_hash", "right_hash", "build",  "wall_s",       "simulated_s",
                    "real_time_factor", "attempts", "error", "finished_utc", "telemetry"};
  } else {
    table.header = {"game", "left", "right", "seed", "status", "score", "attempts", "wall_s", "error"};
    table.left_columns = 0;
  }
  for (const auto& g : games) {
    const auto* r = g.result ? &*g.result : nullptr;
    if (full) {
      table.rows.push_back(
          {fmt::format("{}", g.game.game_id), fmt::format("{}", g.game.pairing),
           fmt::format("{}", g.game.pair_index), fmt::format("{}", g.game.game_in_pair),
           g.game.left, g.game.right, fmt::format("{}", g.game.seed), Status(g),
           r ? Score(r->score_left) : "", r ? Score(r->score_right) : "", r ? r->left_hash : "",
           r ? r->right_hash : "", r ? r->build : "", r ? fmt::format("{}", r->wall_s) : "",
           r ? fmt::format("{}", r->simulated_s) : "",
           r ? fmt::format("{}", r->real_time_factor) : "", r ? fmt::format("{}", r->attempts) : "",
           r ? r->error : "", r ? r->finished_utc : "", r ? r->telemetry : ""});
    } else {
      std::string score;
      if (r && r->score_left && r->score_right) score = fmt::format("{}-{}", *r->score_left, *r->score_right);
      table.rows.push_back({fmt::format("{}", g.game.game_id + 1), g.game.left, g.game.right,
                            fmt::format("{}", g.game.seed), Status(g), score,
                            r ? fmt::format("{}", r->attempts) : "",
                            r ? fmt::format("{:.1f}", r->wall_s) : "", r ? r->error : ""});
    }
  }
  return table;
}

json ParsedOr(const std::string& text, json fallback) {
  try {
    return json::parse(text);
  } catch (const json::exception&) {
    return fallback;
  }
}

json GamesJson(const std::vector<GameRow>& games) {
  json out = json::array();
  for (const auto& g : games) {
    json j = {{"game_id", g.game.game_id},     {"pairing", g.game.pairing},
              {"pair_index", g.game.pair_index}, {"game_in_pair", g.game.game_in_pair},
              {"left", g.game.left},           {"right", g.game.right},
              {"seed", g.game.seed},           {"status", Status(g)}};
    if (const auto* r = g.result ? &*g.result : nullptr) {
      j["score"] = {{"left", r->score_left ? json(*r->score_left) : json(nullptr)},
                    {"right", r->score_right ? json(*r->score_right) : json(nullptr)}};
      j["left_hash"] = r->left_hash;
      j["right_hash"] = r->right_hash;
      j["left_set_hashes"] = ParsedOr(r->left_set_hashes, json::object());
      j["right_set_hashes"] = ParsedOr(r->right_set_hashes, json::object());
      j["build"] = r->build;
      j["wall_s"] = r->wall_s;
      j["simulated_s"] = r->simulated_s;
      j["real_time_factor"] = r->real_time_factor;
      j["attempts"] = r->attempts;
      j["error"] = r->error.empty() ? json(nullptr) : json(r->error);
      j["finished_utc"] = r->finished_utc;
      j["telemetry"] = ParsedOr(r->telemetry, json::object());
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace

std::string FormatMean(double value) {
  if (!std::isfinite(value)) return "n/a";
  std::string text = fmt::format("{:+.2f}", value);
  if (text == "-0.00") text = "+0.00";
  return text;
}

std::string FormatSe(double value) {
  if (!std::isfinite(value)) return "n/a";
  std::string text = fmt::format("{:.2f}", value);
  if (text.rfind("0.", 0) == 0) text.erase(0, 1);
  return text;
}

json SummaryJson(const core::Summary& s) {
  return {{"n", s.n}, {"mean", Number(s.mean)}, {"sd", Number(s.sd)}, {"se", Number(s.se)}};
}

CrossTable ComputeCrossTable(const std::vector<GameRow>& games, const std::vector<std::string>& agents) {
  CrossTable t;
  t.agents = agents;
  t.cells.assign(agents.size(), std::vector<std::optional<CrossCell>>(agents.size()));
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < agents.size(); ++i) index[agents[i]] = i;

  // Games by pairing and pair index; self-play games apart.
  struct Pair {
    const GameRow* game[2] = {nullptr, nullptr};
  };
  std::map<int, std::map<int, Pair>> pairs;
  std::map<int, std::pair<std::string, std::string>> pairing_agents;  // (a, b)
  std::map<std::string, std::vector<double>> self;
  for (const auto& row : games) {
    const auto& g = row.game;
    if (!row.result) {
      ++t.not_played;
    } else if (row.result->status == league::kStatusAborted) {
      t.aborted.push_back(row);
    } else if (row.result->status == league::kStatusFailed) {
      t.failed.push_back(row);
    }
    if (g.left == g.right) {
      if (row.ok()) self[g.left].push_back(LeftMinusRight(row));
      continue;
    }
    pairs[g.pairing][g.pair_index].game[g.game_in_pair] = &row;
    pairing_agents[g.pairing] = g.game_in_pair == 0 ? std::make_pair(g.left, g.right)
                                                    : std::make_pair(g.right, g.left);
  }

  std::vector<double> side_first, side_second;
  for (const auto& [pairing, by_index] : pairs) {
    const auto& [a, b] = pairing_agents[pairing];
    if (!index.count(a) || !index.count(b)) continue;
    CrossCell cell;
    std::vector<double> per_game, first, second;
    for (const auto& [k, pair] : by_index) {
      for (const GameRow* g : pair.game) {
        if (g && g->ok()) per_game.push_back(GoalDifference(*g, a));
      }
      const GameRow* g0 = pair.game[0];
      const GameRow* g1 = pair.game[1];
      if (g0 && g1 && g0->ok() && g1->ok()) {
        first.push_back(GoalDifference(*g0, a));
        second.push_back(GoalDifference(*g1, a));
        side_first.push_back(LeftMinusRight(*g0));
        side_second.push_back(LeftMinusRight(*g1));
      } else if (Aborted(g0) || Aborted(g1)) {
        ++cell.pairs_with_aborted;
      } else if ((g0 && g0->result) || (g1 && g1->result)) {
        ++cell.pairs_incomplete;
      }
    }
    cell.games = static_cast<int>(per_game.size());
    cell.per_game = core::Summarize(per_game);
    cell.per_pair = core::SummarizePairs(first, second);
    cell.p_value = PValue(cell.per_pair);
    const std::size_t r = index[a], c = index[b];
    t.cells[r][c] = cell;
    t.cells[c][r] = Negated(cell);
  }
  t.side_bias = core::SummarizePairs(side_first, side_second);
  for (const auto& agent : agents) {
    const auto it = self.find(agent);
    if (it != self.end()) t.self_play.push_back(SelfPlay{agent, core::Summarize(it->second)});
  }
  return t;
}

std::vector<std::string> ReportKindNames() { return {"cross", "record", "games"}; }

ReportKind ParseReportKind(std::string_view name) {
  const auto names = ReportKindNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<ReportKind>(i);
  }
  throw core::UsageError("league report kind `{}` is not known; accepted: {}{}", name,
                         core::Join(names, ", "), core::DidYouMean(name, names));
}

std::string RenderLeagueReport(ReportKind kind, Format format, const league::LeagueInfo& info,
                               const std::vector<GameRow>& games) {
  const std::string& name = info.config.name;
  const json head = {{"league", name},
                     {"config_hash", info.config_hash},
                     {"games_per_pairing", info.config.games_per_pairing},
                     {"half_seconds", info.config.half_seconds},
                     {"profile", info.config.profile},
                     {"seed", info.config.seed}};
  const std::string page = fmt::format("holowalk league {}", name);
  switch (kind) {
    case ReportKind::kCross: {
      const CrossTable t = ComputeCrossTable(games, info.config.agents);
      if (format == Format::kJson) {
        json j = head;
        j["report"] = "cross";
        j.update(CrossJson(t));
        return j.dump(2) + "\n";
      }
      if (format == Format::kCsv) return RenderCsv(CrossCsv(t));
      return Render(format, CrossTables(t, name), page);
    }
    case ReportKind::kRecord: {
      const auto agents = league::AgentRecords(games, info.config.agents);
      const auto pairings = league::PairingRecords(games, PairingsOf(info));
      if (format == Format::kJson) {
        json j = head;
        j["report"] = "record";
        j["points"] = {{"win", league::kPointsWin}, {"tie", league::kPointsTie}, {"loss", 0}};
        j["standings"] = json::array();
        for (const auto& r : agents) j["standings"].push_back(RecordJson(r));
        j["pairings"] = json::array();
        for (const auto& r : pairings) j["pairings"].push_back(RecordJson(r));
        return j.dump(2) + "\n";
      }
      if (format == Format::kCsv) return RenderCsv(RecordCsv(agents, pairings));
      return Render(format, RecordTables(agents, pairings, name), page);
    }
    case ReportKind::kGames: {
      if (format == Format::kJson) {
        json j = head;
        j["report"] = "games";
        j["games"] = GamesJson(games);
        return j.dump(2) + "\n";
      }
      if (format == Format::kCsv) return RenderCsv(GamesTable(games, true));
      Table t = GamesTable(games, false);
      t.title = fmt::format("League \"{}\": games", name);
      return Render(format, {t}, page);
    }
  }
  return {};
}

}  // namespace reports
