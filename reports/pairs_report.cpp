#include "reports/pairs_report.h"

#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "league/schedule.h"
#include "reports/league_report.h"

namespace reports {
namespace {

using league::GameRow;
using nlohmann::json;

json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

double DifferenceFor(const GameRow& row, const std::string& agent) {
  const int d = *row.result->score_left - *row.result->score_right;
  return row.game.left == agent ? d : -d;
}

PairingPairs ComputePairing(const league::Pairing& p, const std::vector<GameRow>& games) {
  PairingPairs out;
  out.a = p.a;
  out.b = p.b;
  std::map<int, std::array<const GameRow*, 2>> pairs;
  for (const auto& row : games) {
    if (row.game.pairing == p.index) pairs[row.game.pair_index][row.game.game_in_pair] = &row;
  }
  std::vector<double> first, second, all;
  for (const auto& [k, pair] : pairs) {
    const GameRow* g0 = pair[0];
    const GameRow* g1 = pair[1];
    if (g0 && g1 && g0->ok() && g1->ok()) {
      const double d0 = DifferenceFor(*g0, p.a), d1 = DifferenceFor(*g1, p.a);
      out.pentanomial.Add(d0, d1);
      first.push_back(d0);
      second.push_back(d1);
      all.push_back(d0);
      all.push_back(d1);
    } else if ((g0 && g0->result && g0->result->status == league::kStatusAborted) ||
               (g1 && g1->result && g1->result->status == league::kStatusAborted)) {
      ++out.pairs_with_aborted;
    } else {
      ++out.pairs_unfinished;
    }
  }
  out.pairs_not_played = p.pairs - static_cast<int>(pairs.size());
  out.per_pair = core::SummarizePairs(first, second);
  out.games = core::CountWinLossTie(all);
  out.los = HeadToHeadLos(out.games.wins, out.games.losses);
  return out;
}

std::string Percent(int count, int total) {
  return total > 0 ? fmt::format("{:.0f}%", 100.0 * count / total) : "n/a";
}

std::string SprtCell(const PairingPairs& p) {
  if (!p.sprt) return "-";
  const auto& t = *p.sprt;
  const std::string verdict = t.outcome == league::kSprtH1   ? "H1"
                              : t.outcome == league::kSprtH0 ? "H0"
                              : t.outcome == league::kSprtCap ? "cap, undecided"
                                                              : "running";
  return fmt::format("{} after {} pairs, LLR {:.2f} ({:.2f}, {:.2f})", verdict, t.pairs_counted,
                     t.state.llr, t.state.bounds.lower, t.state.bounds.upper);
}

std::vector<Table> PairsTables(const PairsReport& r, const std::string& name) {
  Table t;
  t.title = fmt::format("League \"{}\": side-swapped pairs (first agent's view)", name);
  t.header = {"agent", "opponent", "pairs", "LL", "LT", "TT+WL", "WT", "WW", "(TT, WL)",
              "mean GD/game", "W-T-L", "LOS"};
  if (r.hypotheses) t.header.push_back("SPRT");
  t.left_columns = 2;
  for (const auto& p : r.pairings) {
    const auto& pt = p.pentanomial;
    const int n = pt.pairs();
    std::vector<std::string> row{p.a, p.b, fmt::format("{}", n)};
    for (const int c : pt.ByPoints()) row.push_back(fmt::format("{} ({})", c, Percent(c, n)));
    row.push_back(fmt::format("({}, {})", pt.tt, pt.wl));
    row.push_back(fmt::format("{} ({})", FormatMean(p.per_pair.mean), FormatSe(p.per_pair.se)));
    row.push_back(fmt::format("{}-{}-{}", p.games.wins, p.games.ties, p.games.losses));
    row.push_back(fmt::format("{:.1f}%", 100.0 * p.los));
    if (r.hypotheses) row.push_back(SprtCell(p));
    t.rows.push_back(std::move(row));
  }
  t.notes.push_back(
      "Pair outcomes by the first agent's points over its two games (win 1, tie 1/2): LL 0, LT "
      "1/2, TT or WL 1, WT 3/2, WW 2 (fastchess's pentanomial); mean goal difference per game "
      "over the complete pairs (paired s.e.); LOS = Phi((W - L) / sqrt(W + L)) over their games.");
  if (r.hypotheses) {
    const auto& h = *r.hypotheses;
    t.notes.push_back(fmt::format(
        "SPRT{}: H0 mean goal difference per game <= {}, H1 >= {}, alpha {}, beta {}; pairs read "
        "in schedule order up to the first gap, stopping at the first decision (core/sprt.h: "
        "generalised SPRT on pair means, LLR bounds in parentheses).",
        r.replayed ? " replayed on the stored pairs" : " (the league's own)", FormatMean(h.d0),
        FormatMean(h.d1), h.alpha, h.beta));
  }
  for (const auto& p : r.pairings) {
    if (p.pairs_with_aborted > 0 || p.pairs_unfinished > 0)
      t.notes.push_back(fmt::format("{} vs {}: {} pair(s) with an aborted game, {} unfinished, left out.",
                                    p.a, p.b, p.pairs_with_aborted, p.pairs_unfinished));
    if (p.pairs_not_played > 0)
      t.notes.push_back(fmt::format(
          "{} vs {}: {} scheduled pair(s) not played{}.", p.a, p.b, p.pairs_not_played,
          p.sprt && p.sprt->finished() && !r.replayed ? " (the sequential test stopped the pairing)" : " yet"));
  }
  return {t};
}

Table PairsCsv(const PairsReport& r) {
  Table t;
  t.header = {"agent", "opponent", "pairs", "ll", "lt", "tt", "wl", "wt", "ww", "mean_per_game",
              "se_per_pair", "wins", "ties", "losses", "los", "pairs_with_aborted_game",
              "pairs_unfinished", "pairs_not_played", "sprt_outcome", "sprt_pairs", "sprt_llr", "sprt_lower",
              "sprt_upper"};
  const auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); };
  for (const auto& p : r.pairings) {
    const auto& pt = p.pentanomial;
    std::vector<std::string> row{p.a, p.b, fmt::format("{}", pt.pairs()), fmt::format("{}", pt.ll),
                                 fmt::format("{}", pt.lt), fmt::format("{}", pt.tt),
                                 fmt::format("{}", pt.wl), fmt::format("{}", pt.wt),
                                 fmt::format("{}", pt.ww), num(p.per_pair.mean), num(p.per_pair.se),
                                 fmt::format("{}", p.games.wins), fmt::format("{}", p.games.ties),
                                 fmt::format("{}", p.games.losses), num(p.los),
                                 fmt::format("{}", p.pairs_with_aborted),
                                 fmt::format("{}", p.pairs_unfinished),
                                 fmt::format("{}", p.pairs_not_played)};
    if (p.sprt) {
      row.insert(row.end(), {p.sprt->outcome, fmt::format("{}", p.sprt->pairs_counted),
                             num(p.sprt->state.llr), num(p.sprt->state.bounds.lower),
                             num(p.sprt->state.bounds.upper)});
    } else {
      row.insert(row.end(), {"", "", "", "", ""});
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

json PairsJson(const PairsReport& r) {
  json out = json::array();
  for (const auto& p : r.pairings) {
    const auto& pt = p.pentanomial;
    json j = {{"agent", p.a},
              {"opponent", p.b},
              {"pairs", pt.pairs()},
              {"pentanomial", {{"ll", pt.ll}, {"lt", pt.lt}, {"tt", pt.tt}, {"wl", pt.wl},
                               {"wt", pt.wt}, {"ww", pt.ww}}},
              {"by_points", pt.ByPoints()},
              {"per_pair", SummaryJson(p.per_pair)},
              {"games", {{"wins", p.games.wins}, {"ties", p.games.ties}, {"losses", p.games.losses}}},
              {"los", Number(p.los)},
              {"pairs_with_aborted_game", p.pairs_with_aborted},
              {"pairs_unfinished", p.pairs_unfinished},
              {"pairs_not_played", p.pairs_not_played}};
    if (p.sprt) {
      const auto& t = *p.sprt;
      j["sprt"] = {{"outcome", t.outcome},
                   {"pairs_counted", t.pairs_counted},
                   {"games_counted", 2 * t.pairs_counted},
                   {"pairs_aborted", t.pairs_aborted},
                   {"pairs_scheduled", t.pairs_scheduled},
                   {"games_stored_uncounted", t.games_stored_uncounted},
                   {"llr", Number(t.state.llr)},
                   {"lower_bound", Number(t.state.bounds.lower)},
                   {"upper_bound", Number(t.state.bounds.upper)},
                   {"mean", Number(t.state.mean)},
                   {"variance", Number(t.state.variance)}};
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace

void Pentanomial::Add(double first, double second) {
  const auto points = [](double d) { return d > 0 ? 2 : d == 0 ? 1 : 0; };  // half points
  const int a = points(first), b = points(second);
  switch (a + b) {
    case 0: ++ll; break;
    case 1: ++lt; break;
    case 2: (a == 1 ? tt : wl) += 1; break;
    case 3: ++wt; break;
    default: ++ww; break;
  }
}

double HeadToHeadLos(int wins, int losses) {
  if (wins + losses == 0) return 0.5;
  return core::NormalCdf((wins - losses) / std::sqrt(static_cast<double>(wins + losses)));
}

PairsReport ComputePairs(const league::LeagueInfo& info, const std::vector<GameRow>& games,
                         const std::optional<core::SprtHypotheses>& replay) {
  PairsReport r;
  if (replay) {
    r.hypotheses = replay;
    r.replayed = true;
  } else if (info.config.sprt.enabled) {
    r.hypotheses = info.config.sprt.hypotheses();
  }
  for (const auto& p : league::MakePairings(info.config)) {
    if (p.self_play()) continue;
    PairingPairs pp = ComputePairing(p, games);
    if (r.hypotheses) pp.sprt = league::EvaluatePairing(*r.hypotheses, p, games);
    r.pairings.push_back(std::move(pp));
  }
  return r;
}

std::string RenderPairsReport(Format format, const league::LeagueInfo& info,
                              const std::vector<GameRow>& games,
                              const std::optional<core::SprtHypotheses>& replay) {
  const PairsReport r = ComputePairs(info, games, replay);
  if (format == Format::kJson) {
    json j = {{"league", info.config.name}, {"config_hash", info.config_hash},
              {"report", "pairs"}, {"pairings", PairsJson(r)}};
    if (r.hypotheses) {
      j["sprt"] = {{"d0_goals", r.hypotheses->d0}, {"d1_goals", r.hypotheses->d1},
                   {"alpha", r.hypotheses->alpha}, {"beta", r.hypotheses->beta},
                   {"replayed", r.replayed}};
    }
    return j.dump(2) + "\n";
  }
  if (format == Format::kCsv) return RenderCsv(PairsCsv(r));
  return Render(format, PairsTables(r, info.config.name), fmt::format("holowalk league {}", info.config.name));
}

}  // namespace reports
