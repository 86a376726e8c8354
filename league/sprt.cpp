#include "league/sprt.h"

#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>

namespace league {
namespace {

// The goal difference of a finished game seen from `agent`.
double DifferenceFor(const GameResult& r, const ScheduledGame& g, const std::string& agent) {
  const int d = *r.score_left - *r.score_right;
  return g.left == agent ? d : -d;
}

bool Final(const GameRow* row) {
  return row && row->result && row->result->status != kStatusFailed;
}

std::string Signed(double v) {
  std::string text = fmt::format("{:+.2f}", v);
  return text == "-0.00" ? "+0.00" : text;
}

}  // namespace

bool PairingTest::operator==(const PairingTest& o) const {
  return pairing == o.pairing && a == o.a && b == o.b && outcome == o.outcome &&
         pairs_counted == o.pairs_counted && pairs_aborted == o.pairs_aborted &&
         pairs_scheduled == o.pairs_scheduled && state.llr == o.state.llr &&
         state.mean == o.state.mean && state.variance == o.state.variance;
}

PairingTest EvaluatePairing(const core::SprtHypotheses& hypotheses, const Pairing& pairing,
                            const std::vector<GameRow>& games) {
  PairingTest t;
  t.pairing = pairing.index;
  t.a = pairing.a;
  t.b = pairing.b;
  t.pairs_scheduled = pairing.pairs;
  std::map<int, std::array<const GameRow*, 2>> pairs;
  int stored = 0;
  for (const auto& row : games) {
    if (row.game.pairing != pairing.index) continue;
    pairs[row.game.pair_index][row.game.game_in_pair] = &row;
    stored += Final(&row);
  }
  core::SequentialTest test(hypotheses);
  int games_read = 0;
  int k = 0;
  for (; k < pairing.pairs; ++k) {
    const auto it = pairs.find(k);
    if (it == pairs.end() || !Final(it->second[0]) || !Final(it->second[1])) break;
    games_read += 2;
    const GameRow& g0 = *it->second[0];
    const GameRow& g1 = *it->second[1];
    if (!g0.ok() || !g1.ok()) {
      ++t.pairs_aborted;
      continue;
    }
    const double mean = 0.5 * (DifferenceFor(*g0.result, g0.game, pairing.a) +
                               DifferenceFor(*g1.result, g1.game, pairing.a));
    if (test.Add(mean) != core::SprtDecision::kContinue) {
      ++k;
      break;
    }
  }
  t.state = test.state();
  t.pairs_counted = static_cast<int>(t.state.n);
  t.games_stored_uncounted = stored - games_read;
  switch (t.state.decision) {
    case core::SprtDecision::kAcceptH0: t.outcome = kSprtH0; break;
    case core::SprtDecision::kAcceptH1: t.outcome = kSprtH1; break;
    case core::SprtDecision::kContinue: t.outcome = k >= pairing.pairs ? kSprtCap : kSprtRunning;
  }
  return t;
}

std::vector<PairingTest> EvaluateSprt(const LeagueConfig& config, const std::vector<GameRow>& games) {
  std::vector<PairingTest> tests;
  if (!config.sprt.enabled) return tests;
  for (const auto& p : MakePairings(config)) {
    if (!p.self_play()) tests.push_back(EvaluatePairing(config.sprt.hypotheses(), p, games));
  }
  return tests;
}

void StoreSprt(LeagueStore& store, const std::vector<PairingTest>& tests) {
  core::Database& db = store.database();
  core::Transaction tx(db);
  const std::string now = UtcNow();
  for (const auto& t : tests) {
    db.Run("INSERT OR REPLACE INTO sprt (pairing, agent_a, agent_b, outcome, pairs_counted, "
           "pairs_aborted, pairs_scheduled, llr, lower_bound, upper_bound, mean, variance, "
           "updated_utc) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
           t.pairing, t.a, t.b, t.outcome, t.pairs_counted, t.pairs_aborted, t.pairs_scheduled,
           t.state.llr, t.state.bounds.lower, t.state.bounds.upper, t.state.mean,
           t.state.variance, now);
  }
  tx.Commit();
}

std::vector<PairingTest> StoredSprt(LeagueStore& store) {
  std::vector<PairingTest> out;
  core::Database& db = store.database();
  if (db.QueryInt64("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'sprt'")
          .value_or(0) == 0)
    return out;
  auto q = db.Prepare(
      "SELECT pairing, agent_a, agent_b, outcome, pairs_counted, pairs_aborted, pairs_scheduled, "
      "llr, lower_bound, upper_bound, mean, variance FROM sprt ORDER BY pairing");
  while (q.Step()) {
    PairingTest t;
    t.pairing = static_cast<int>(q.ColumnInt64(0));
    t.a = q.ColumnText(1);
    t.b = q.ColumnText(2);
    t.outcome = q.ColumnText(3);
    t.pairs_counted = static_cast<int>(q.ColumnInt64(4));
    t.pairs_aborted = static_cast<int>(q.ColumnInt64(5));
    t.pairs_scheduled = static_cast<int>(q.ColumnInt64(6));
    t.state.n = static_cast<std::size_t>(t.pairs_counted);
    t.state.llr = q.ColumnDouble(7);
    t.state.bounds = {q.ColumnDouble(8), q.ColumnDouble(9)};
    t.state.mean = q.ColumnDouble(10);
    t.state.variance = q.ColumnDouble(11);
    t.state.decision = t.outcome == kSprtH0   ? core::SprtDecision::kAcceptH0
                       : t.outcome == kSprtH1 ? core::SprtDecision::kAcceptH1
                                              : core::SprtDecision::kContinue;
    out.push_back(std::move(t));
  }
  return out;
}

std::string SprtLine(const PairingTest& t, const core::SprtHypotheses& h) {
  std::string verdict;
  if (t.outcome == kSprtH1) {
    verdict = fmt::format("H1 accepted (difference >= {} goals per game)", Signed(h.d1));
  } else if (t.outcome == kSprtH0) {
    verdict = fmt::format("H0 accepted (difference <= {} goals per game)", Signed(h.d0));
  } else if (t.outcome == kSprtCap) {
    verdict = "undecided at the cap";
  } else {
    verdict = "running";
  }
  const double se = t.state.n >= 2 ? std::sqrt(t.state.variance / static_cast<double>(t.state.n - 1))
                                   : NAN;
  return fmt::format("SPRT {} vs {}: {} after {} pairs ({} games) of {}; LLR {:.2f} ({:.2f}, "
                     "{:.2f}) [{}, {}]; mean {} ({}) goals per game{}",
                     t.a, t.b, verdict, t.pairs_counted, 2 * t.pairs_counted, t.pairs_scheduled,
                     t.state.llr, t.state.bounds.lower, t.state.bounds.upper, Signed(h.d0),
                     Signed(h.d1), Signed(t.state.mean),
                     std::isfinite(se) ? fmt::format("{:.2f}", se) : "n/a",
                     t.pairs_aborted > 0 ? fmt::format("; {} pair(s) with an aborted game skipped",
                                                       t.pairs_aborted)
                                         : "");
}

}  // namespace league
