#include "reports/ratings_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "core/error.h"
#include "core/random.h"
#include "core/ratings.h"
#include "reports/league_report.h"

namespace reports {
namespace {

using league::GameRow;
using nlohmann::json;

// One side-swapped pair slot of a pairing: its ok games (first agent's goal differences) and,
// when both games are ok, the pair mean.
struct Slot {
  std::vector<double> differences;
  bool complete = false;
  double pair_mean = 0.0;
};

struct PairingSlots {
  std::size_t i = 0;  ///< the first agent (differences are its view)
  std::size_t j = 0;
  std::vector<Slot> slots;  ///< those with at least one ok game
};

std::vector<PairingSlots> CollectSlots(const std::vector<GameRow>& games,
                                       const std::map<std::string, std::size_t>& index) {
  std::map<int, std::map<int, std::array<const GameRow*, 2>>> by_pairing;
  std::map<int, std::pair<std::string, std::string>> names;
  for (const auto& row : games) {
    const auto& g = row.game;
    if (g.left == g.right || !index.count(g.left) || !index.count(g.right)) continue;
    by_pairing[g.pairing][g.pair_index][g.game_in_pair] = &row;
    names[g.pairing] = g.game_in_pair == 0 ? std::make_pair(g.left, g.right) : std::make_pair(g.right, g.left);
  }
  std::vector<PairingSlots> out;
  for (const auto& [pairing, pairs] : by_pairing) {
    PairingSlots ps;
    ps.i = index.at(names[pairing].first);
    ps.j = index.at(names[pairing].second);
    for (const auto& [k, pair] : pairs) {
      Slot s;
      for (const GameRow* g : pair) {
        if (!g || !g->ok()) continue;
        const double d = *g->result->score_left - *g->result->score_right;
        s.differences.push_back(g->game.left == names[pairing].first ? d : -d);
      }
      if (s.differences.empty()) continue;
      s.complete = s.differences.size() == 2;
      if (s.complete) s.pair_mean = 0.5 * (s.differences[0] + s.differences[1]);
      ps.slots.push_back(std::move(s));
    }
    if (!ps.slots.empty()) out.push_back(std::move(ps));
  }
  return out;
}

struct Fit {
  std::vector<double> elo;
  std::vector<double> goals;
  double nu = 0.0;
};

// Fits both models to the slots chosen by `pick` (indices into each pairing's slots).
Fit FitSlots(std::size_t n, const std::vector<PairingSlots>& pairings,
             const std::vector<std::vector<std::size_t>>& pick, double prior_games) {
  std::vector<core::HeadToHead> h2h;
  std::vector<core::GoalObservation> goals;
  for (std::size_t p = 0; p < pairings.size(); ++p) {
    core::HeadToHead h{pairings[p].i, pairings[p].j, 0.0, 0.0, 0.0};
    double sum = 0.0, complete = 0.0;
    for (const std::size_t k : pick[p]) {
      const Slot& s = pairings[p].slots[k];
      for (const double d : s.differences) (d > 0 ? h.wins_i : d < 0 ? h.wins_j : h.ties) += 1.0;
      if (s.complete) {
        sum += s.pair_mean;
        complete += 1.0;
      }
    }
    h2h.push_back(h);
    if (complete > 0.0) goals.push_back({pairings[p].i, pairings[p].j, sum / complete, complete});
  }
  Fit fit;
  const core::DavidsonFit d = core::FitDavidson(n, h2h, prior_games);
  for (const double r : d.r) fit.elo.push_back(core::EloPerLogUnit() * r);
  fit.nu = d.nu;
  fit.goals = core::FitGoalRatings(n, goals);
  return fit;
}

RatingModel Model(const std::string& name, const std::vector<std::string>& agents,
                  const std::vector<double>& point, const std::vector<std::vector<double>>& replicates) {
  RatingModel m;
  m.name = name;
  const std::size_t n = agents.size();
  m.los.assign(n, std::vector<double>(n, NAN));
  for (std::size_t a = 0; a < n; ++a) {
    std::vector<double> values;
    for (const auto& r : replicates) values.push_back(r[a]);
    m.ratings.push_back({agents[a], point[a], core::Percentile(values, 0.025),
                         core::Percentile(values, 0.975)});
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b || replicates.empty()) continue;
      double better = 0.0;
      for (const auto& r : replicates) better += r[a] > r[b] ? 1.0 : r[a] == r[b] ? 0.5 : 0.0;
      m.los[a][b] = better / static_cast<double>(replicates.size());
    }
  }
  return m;
}

std::vector<AgentGames> CountGames(const std::vector<std::string>& agents,
                                   const std::vector<PairingSlots>& pairings) {
  std::vector<AgentGames> out;
  for (const auto& a : agents) out.push_back(AgentGames{a});
  for (const auto& p : pairings) {
    for (const auto& s : p.slots) {
      for (const double d : s.differences) {
        auto& gi = out[p.i];
        auto& gj = out[p.j];
        ++gi.games;
        ++gj.games;
        if (d > 0) {
          ++gi.wins;
          ++gj.losses;
        } else if (d < 0) {
          ++gi.losses;
          ++gj.wins;
        } else {
          ++gi.ties;
          ++gj.ties;
        }
      }
      out[p.i].pairs += s.complete;
      out[p.j].pairs += s.complete;
    }
  }
  return out;
}

std::string Rating(double v, bool elo) {
  if (!std::isfinite(v)) return "n/a";
  return elo ? fmt::format("{:+.0f}", v) : FormatMean(v);
}

std::vector<std::size_t> ByRating(const RatingModel& m) {
  std::vector<std::size_t> order(m.ratings.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return m.ratings[a].value > m.ratings[b].value; });
  return order;
}

Table RatingTable(const Ratings& r, const RatingModel& m, bool elo) {
  Table t;
  t.title = elo ? "Elo ratings (Davidson ties model on win/tie/loss), mean 0"
                : "Goal-difference ratings (least squares on the mean goal difference per game), mean 0";
  t.header = {"rank", "agent", elo ? "Elo" : "goals/game", "95% interval",
              elo ? "games" : "pairs", elo ? "W-T-L" : ""};
  if (!elo) t.header.pop_back();
  t.left_columns = 2;
  int rank = 0;
  for (const std::size_t a : ByRating(m)) {
    const auto& x = m.ratings[a];
    const auto& g = r.games[a];
    std::vector<std::string> row{fmt::format("{}", ++rank), x.agent, Rating(x.value, elo),
                                 fmt::format("[{}, {}]", Rating(x.lo, elo), Rating(x.hi, elo))};
    if (elo) {
      row.push_back(fmt::format("{}", g.games));
      row.push_back(fmt::format("{}-{}-{}", g.wins, g.ties, g.losses));
    } else {
      row.push_back(fmt::format("{}", g.pairs));
    }
    t.rows.push_back(std::move(row));
  }
  const std::string boot = fmt::format(
      "95% percentile bootstrap over side-swapped pairs resampled within each pairing: {} of {} "
      "replicates fitted, seed {}.",
      r.replicates_used, r.options.bootstrap, r.options.seed);
  if (elo) {
    t.notes.push_back(fmt::format(
        "Elo = 400 log10(strength); P(i wins) = pi_i / D, P(tie) = nu sqrt(pi_i pi_j) / D, nu = "
        "{:.3f}; prior: {} virtual game(s) per pairing that met, a third each a win, a tie and a loss. Games between distinct agents "
        "with status ok only.",
        r.nu, r.options.prior_games));
  } else {
    t.notes.push_back("A rating difference is the expected goal difference per game; complete "
                      "side-swapped pairs only (a pair with an aborted or missing game is left out).");
  }
  t.notes.push_back(boot);
  return t;
}

Table LosTable(const Ratings& r, const RatingModel& m, bool elo) {
  Table t;
  t.title = fmt::format("Likelihood of superiority, {} model: P(row better than column)",
                        elo ? "Elo" : "goal-difference");
  const auto order = ByRating(m);
  t.header = {""};
  for (const std::size_t b : order) t.header.push_back(r.agents[b]);
  for (const std::size_t a : order) {
    std::vector<std::string> row{r.agents[a]};
    for (const std::size_t b : order)
      row.push_back(a == b || !std::isfinite(m.los[a][b]) ? "-" : fmt::format("{:.1f}%", 100.0 * m.los[a][b]));
    t.rows.push_back(std::move(row));
  }
  t.notes.push_back("The fraction of bootstrap replicates in which the row agent's rating is "
                    "above the column agent's (ties half).");
  return t;
}

json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json ModelJson(const RatingModel& m) {
  json ratings = json::array();
  for (const auto& x : m.ratings)
    ratings.push_back({{"agent", x.agent}, {"rating", Number(x.value)}, {"lo95", Number(x.lo)},
                       {"hi95", Number(x.hi)}});
  json los = json::array();
  for (std::size_t a = 0; a < m.ratings.size(); ++a) {
    for (std::size_t b = 0; b < m.ratings.size(); ++b) {
      if (a != b)
        los.push_back({{"agent", m.ratings[a].agent}, {"opponent", m.ratings[b].agent},
                       {"los", Number(m.los[a][b])}});
    }
  }
  return {{"model", m.name}, {"ratings", ratings}, {"los", los}};
}

Table RatingsCsv(const Ratings& r) {
  Table t;
  t.header = {"model", "agent", "rating", "lo95", "hi95", "games", "wins", "ties", "losses", "pairs"};
  const auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); };
  for (const RatingModel* m : {&r.elo, &r.goals}) {
    for (std::size_t a = 0; a < m->ratings.size(); ++a) {
      const auto& x = m->ratings[a];
      const auto& g = r.games[a];
      t.rows.push_back({m->name, x.agent, num(x.value), num(x.lo), num(x.hi),
                        fmt::format("{}", g.games), fmt::format("{}", g.wins),
                        fmt::format("{}", g.ties), fmt::format("{}", g.losses),
                        fmt::format("{}", g.pairs)});
    }
  }
  return t;
}

}  // namespace

Ratings ComputeRatings(const std::vector<GameRow>& games, const std::vector<std::string>& agents,
                       const RatingsOptions& options) {
  if (options.bootstrap < 100 || options.bootstrap > 100000)
    throw core::UsageError("--bootstrap {} is not accepted; 100 to 100000 replicates", options.bootstrap);
  if (!(options.prior_games >= 0.0) || options.prior_games > 100.0)
    throw core::UsageError("prior games {} is not accepted; 0 to 100", options.prior_games);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < agents.size(); ++i) index[agents[i]] = i;
  const std::vector<PairingSlots> pairings = CollectSlots(games, index);
  Ratings r;
  r.agents = agents;
  r.options = options;
  r.games = CountGames(agents, pairings);
  std::vector<std::vector<std::size_t>> all;
  for (const auto& p : pairings) {
    all.emplace_back(p.slots.size());
    std::iota(all.back().begin(), all.back().end(), 0);
  }
  Fit point;
  try {
    point = FitSlots(agents.size(), pairings, all, options.prior_games);
  } catch (const core::Error& e) {
    throw core::UsageError("{} (finished games between distinct agents: {} pairings)", e.what(),
                           pairings.size());
  }
  r.nu = point.nu;
  core::Rng rng(core::DeriveSeed(options.seed, "reports/ratings/bootstrap"));
  std::vector<std::vector<double>> elo, goals;
  for (int b = 0; b < options.bootstrap; ++b) {
    std::vector<std::vector<std::size_t>> pick;
    for (const auto& p : pairings) {
      std::vector<std::size_t> k(p.slots.size());
      for (auto& x : k) x = static_cast<std::size_t>(rng.Below(p.slots.size()));
      pick.push_back(std::move(k));
    }
    try {
      Fit f = FitSlots(agents.size(), pairings, pick, options.prior_games);
      elo.push_back(std::move(f.elo));
      goals.push_back(std::move(f.goals));
    } catch (const core::Error&) {
      // A replicate that drew no complete pair of some pairing cannot place every agent.
    }
  }
  r.replicates_used = static_cast<int>(elo.size());
  r.elo = Model("elo", agents, point.elo, elo);
  r.goals = Model("goals", agents, point.goals, goals);
  return r;
}

std::string RenderRatingsReport(Format format, const league::LeagueInfo& info,
                                const std::vector<GameRow>& games, const RatingsOptions& options) {
  const Ratings r = ComputeRatings(games, info.config.agents, options);
  if (format == Format::kJson) {
    json g = json::array();
    for (const auto& x : r.games)
      g.push_back({{"agent", x.agent}, {"games", x.games}, {"wins", x.wins}, {"ties", x.ties},
                   {"losses", x.losses}, {"pairs", x.pairs}});
    json j = {{"league", info.config.name},
              {"config_hash", info.config_hash},
              {"report", "ratings"},
              {"bootstrap", {{"replicates", options.bootstrap}, {"fitted", r.replicates_used},
                             {"seed", options.seed}, {"unit", "side-swapped pair"}}},
              {"elo", ModelJson(r.elo)},
              {"davidson_nu", Number(r.nu)},
              {"prior_games", options.prior_games},
              {"goals", ModelJson(r.goals)},
              {"agents", g}};
    return j.dump(2) + "\n";
  }
  if (format == Format::kCsv) return RenderCsv(RatingsCsv(r));
  Table elo = RatingTable(r, r.elo, true);
  elo.title = fmt::format("League \"{}\": {}", info.config.name, elo.title);
  return Render(format,
                {elo, LosTable(r, r.elo, true), RatingTable(r, r.goals, false),
                 LosTable(r, r.goals, false)},
                fmt::format("holowalk league {} ratings", info.config.name));
}

}  // namespace reports
