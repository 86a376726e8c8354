#include "reports/fidelity_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/text.h"
#include "reports/league_report.h"

namespace reports {
namespace {

using nlohmann::json;

constexpr const char* kExpected =
    "`report fidelity` compares two league stores written by `holowalk league run CONFIG --db "
    "FILE`, one per physics profile: --db FAST.db --db FAITHFUL.db";

// Games are matched on these: the same agents on the same sides, seed and half length.
using GameKey = std::tuple<std::string, std::string, std::uint64_t, double>;

GameKey KeyOf(const FidelityGame& g) { return {g.left, g.right, g.seed, g.half_seconds}; }

std::optional<int> TelemetryInt(const json& telemetry, const char* side) {
  if (!telemetry.is_object()) return std::nullopt;
  const auto falls = telemetry.find("falls");
  if (falls == telemetry.end() || !falls->is_object()) return std::nullopt;
  const auto value = falls->find(side);
  if (value == falls->end() || !value->is_number_integer()) return std::nullopt;
  return value->get<int>();
}

// An SQLite database file starts with these 16 bytes (sqlite.org/fileformat.html, 1.3).
bool IsSqliteFile(const std::string& path) {
  static constexpr char kHeader[] = "SQLite format 3";  // and its terminating NUL
  std::ifstream in(path, std::ios::binary);
  char bytes[sizeof kHeader] = {};
  in.read(bytes, sizeof bytes);
  return in.gcount() == static_cast<std::streamsize>(sizeof bytes) &&
         std::equal(bytes, bytes + sizeof bytes, kHeader);
}

std::string StoreLabel(const FidelityStore& s) { return fmt::format("{} (`{}`)", s.profile, s.path); }

std::string GameLabel(const FidelityGame& g) {
  return fmt::format("{} vs {}, seed {}, {:g} s halves", g.left, g.right, g.seed, g.half_seconds);
}

// Why a scheduled game of `store` does not count, empty when it is ok with score and falls.
std::string NotUsable(const FidelityGame& g, const FidelityStore& store) {
  if (g.status.empty()) return fmt::format("not played yet in {}", store.profile);
  if (g.status == league::kStatusAborted) return fmt::format("aborted in {} (physics)", store.profile);
  if (g.status != league::kStatusOk) return fmt::format("{} in {}", g.status, store.profile);
  if (!g.score_left || !g.score_right) return fmt::format("ok without a score in {}", store.profile);
  if (!g.falls_left || !g.falls_right)
    return fmt::format("no falls.left/right in the telemetry of {}", store.profile);
  return {};
}

struct Collector {
  std::vector<FidelityLeftOut> groups;
  void Add(const std::string& reason, const std::string& label, bool list) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const FidelityLeftOut& g) { return g.reason == reason; });
    if (it == groups.end()) {
      groups.push_back(FidelityLeftOut{reason, {}, list});
      it = groups.end() - 1;
    }
    it->games.push_back(label);
    it->list = it->list || list;
  }
};

struct MatchedGame {
  const FidelityGame* first = nullptr;
  const FidelityGame* second = nullptr;
};

using Extract = std::function<std::optional<double>(const FidelityGame&)>;

FidelityMetric MakeMetric(const std::string& name, const std::string& agent,
                          const std::vector<MatchedGame>& games, const Extract& extract) {
  std::vector<double> x, y;
  for (const auto& m : games) {
    const auto a = extract(*m.first);
    const auto b = extract(*m.second);
    if (!a || !b) continue;
    x.push_back(*a);
    y.push_back(*b);
  }
  FidelityMetric metric;
  metric.name = name;
  metric.agent = agent;
  metric.first = core::Summarize(x);
  metric.second = core::Summarize(y);
  metric.difference = core::Summarize(core::PairDifferences(y, x));
  const std::size_t n = x.size();
  if (n < 2) {
    metric.welch_se = NAN;
    metric.verdict_se = NAN;
    metric.verdict = FidelityVerdict::kUndecided;
    return metric;
  }
  const double dn = static_cast<double>(n);
  metric.welch_se = std::sqrt(metric.first.sd * metric.first.sd / dn +
                              metric.second.sd * metric.second.sd / dn);
  metric.verdict_se_welch = metric.welch_se > metric.difference.se;
  metric.verdict_se = std::max(metric.welch_se, metric.difference.se);
  metric.verdict = std::abs(metric.difference.mean) <= 2.0 * metric.verdict_se
                       ? FidelityVerdict::kAgree
                       : FidelityVerdict::kDiffer;
  return metric;
}

std::string Decimals(double value) {
  return std::isfinite(value) ? fmt::format("{:.2f}", value) : std::string("n/a");
}

std::string MetricLabel(const FidelityMetric& m) {
  return m.agent.empty() ? m.name : fmt::format("{}, {}", m.name, m.agent);
}

json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

std::string CsvNumber(double value) {
  return std::isfinite(value) ? fmt::format("{}", value) : std::string();
}

std::string RuleNote(const FidelityReport& r) {
  std::vector<std::string> welch, paired;
  for (const auto& m : r.metrics) {
    if (m.verdict == FidelityVerdict::kUndecided) continue;
    (m.verdict_se_welch ? welch : paired).push_back(MetricLabel(m));
  }
  std::string text =
      "Verdict: agree when |difference| <= 2 SE, SE the larger of the paired and the Welch "
      "standard error (games are chaotic, so a shared seed need not make the two profiles' "
      "games alike, and the paired SE alone could be too small); the larger was";
  if (!welch.empty() && paired.empty()) {
    text += " Welch for every metric";
  } else if (welch.empty() && !paired.empty()) {
    text += " paired for every metric";
  } else if (!welch.empty()) {
    text += fmt::format(" Welch for {} and paired for {}", core::Join(welch, "; "),
                        core::Join(paired, "; "));
  }
  if (welch.empty() && paired.empty()) text += " not defined (fewer than 2 matched games)";
  return text + ".";
}

std::string LeftOutNote(const FidelityReport& r) {
  if (r.left_out.empty()) return "Left out: none.";
  std::vector<std::string> items;
  for (const auto& g : r.left_out) {
    std::string item = fmt::format("{} {}", g.games.size(), g.reason);
    if (g.list) item += fmt::format(" ({})", core::Join(g.games, "; "));
    items.push_back(item);
  }
  return fmt::format("Left out: {} game(s): {}.", r.LeftOutCount(), core::Join(items, "; "));
}

Table DisplayTable(const FidelityReport& r) {
  Table t;
  t.title = fmt::format("Fidelity (games): {} vs {}", StoreLabel(r.first), StoreLabel(r.second));
  t.header = {"metric",
              "games",
              r.first.profile,
              r.second.profile,
              fmt::format("{} - {}", r.second.profile, r.first.profile),
              "paired se",
              "Welch se",
              "verdict"};
  for (const auto& m : r.metrics) {
    t.rows.push_back({MetricLabel(m), fmt::format("{}", m.difference.n), Decimals(m.first.mean),
                      Decimals(m.second.mean), FormatMean(m.difference.mean),
                      FormatSe(m.difference.se), FormatSe(m.welch_se),
                      FidelityVerdictName(m.verdict)});
  }
  t.notes.push_back(fmt::format(
      "Matched: {} game(s) ok in both stores, by (left agent, right agent, seed, half seconds); "
      "{}: league `{}`, {}: league `{}`.",
      r.matched, r.first.profile, r.first.league, r.second.profile, r.second.league));
  t.notes.push_back(LeftOutNote(r));
  t.notes.push_back(fmt::format(
      "Means per matched game; difference = {} - {} per game, paired se = s_d / sqrt(n); "
      "Welch se = sqrt(s1^2 / n + s2^2 / n). Falls: upright-to-fallen transitions of a team's "
      "robots (telemetry falls); per agent: the falls of the team it played.",
      r.second.profile, r.first.profile));
  t.notes.push_back(RuleNote(r));
  return t;
}

Table CsvTable(const FidelityReport& r) {
  Table t;
  t.header = {"metric",       "agent",          "games",       "first_profile", "first_mean",
              "first_sd",     "second_profile", "second_mean", "second_sd",     "difference",
              "paired_se",    "welch_se",       "verdict_se",  "verdict_se_from", "verdict"};
  for (const auto& m : r.metrics) {
    const bool undecided = m.verdict == FidelityVerdict::kUndecided;
    t.rows.push_back({m.name, m.agent, fmt::format("{}", m.difference.n), r.first.profile,
                      CsvNumber(m.first.mean), CsvNumber(m.first.sd), r.second.profile,
                      CsvNumber(m.second.mean), CsvNumber(m.second.sd),
                      CsvNumber(m.difference.mean), CsvNumber(m.difference.se),
                      CsvNumber(m.welch_se), CsvNumber(m.verdict_se),
                      undecided ? "" : (m.verdict_se_welch ? "welch" : "paired"),
                      FidelityVerdictName(m.verdict)});
  }
  return t;
}

json StoreJson(const FidelityStore& s) {
  return {{"path", s.path}, {"league", s.league}, {"profile", s.profile}};
}

json ReportJson(const FidelityReport& r) {
  json metrics = json::array();
  for (const auto& m : r.metrics) {
    const bool undecided = m.verdict == FidelityVerdict::kUndecided;
    metrics.push_back({{"metric", m.name},
                       {"agent", m.agent.empty() ? json(nullptr) : json(m.agent)},
                       {"first", SummaryJson(m.first)},
                       {"second", SummaryJson(m.second)},
                       {"difference", SummaryJson(m.difference)},
                       {"paired_se", Number(m.difference.se)},
                       {"welch_se", Number(m.welch_se)},
                       {"verdict_se", Number(m.verdict_se)},
                       {"verdict_se_from", undecided ? json(nullptr)
                                                     : json(m.verdict_se_welch ? "welch" : "paired")},
                       {"verdict", FidelityVerdictName(m.verdict)}});
  }
  json left_out = json::array();
  for (const auto& g : r.left_out)
    left_out.push_back({{"reason", g.reason}, {"count", g.games.size()}, {"games", g.games}});
  return {{"report", "fidelity"},
          {"first", StoreJson(r.first)},
          {"second", StoreJson(r.second)},
          {"matched", r.matched},
          {"left_out_count", r.LeftOutCount()},
          {"left_out", left_out},
          {"difference", "second - first"},
          {"verdict_rule", "agree when |difference| <= 2 * max(paired_se, welch_se)"},
          {"metrics", metrics}};
}

}  // namespace

std::size_t FidelityReport::LeftOutCount() const {
  std::size_t n = 0;
  for (const auto& g : left_out) n += g.games.size();
  return n;
}

FidelityGame FidelityGameOf(const league::GameRow& row, double half_seconds) {
  FidelityGame g;
  g.game_id = row.game.game_id;
  g.left = row.game.left;
  g.right = row.game.right;
  g.seed = row.game.seed;
  g.half_seconds = half_seconds;
  if (!row.result) return g;
  g.status = row.result->status;
  g.score_left = row.result->score_left;
  g.score_right = row.result->score_right;
  g.error = row.result->error;
  const json telemetry = json::parse(row.result->telemetry, nullptr, /*allow_exceptions=*/false);
  g.falls_left = TelemetryInt(telemetry, "left");
  g.falls_right = TelemetryInt(telemetry, "right");
  return g;
}

FidelityStore FidelityStoreOf(const std::string& path, const league::LeagueInfo& info,
                              const std::vector<league::GameRow>& games) {
  FidelityStore s;
  s.path = path;
  s.league = info.config.name;
  s.profile = info.config.profile;
  for (const auto& row : games) s.games.push_back(FidelityGameOf(row, info.config.half_seconds));
  return s;
}

FidelityStore LoadFidelityStore(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw core::UsageError("--db `{}`: no such file; {}", path, kExpected);
  if (!IsSqliteFile(path))
    throw core::UsageError("--db `{}` is not an SQLite database; {}", path, kExpected);
  try {
    league::LeagueStore store = league::LeagueStore::Open(path, /*read_only=*/true);
    const league::LeagueInfo info = store.Info();
    return FidelityStoreOf(path, info, store.Games());
  } catch (const core::Error& e) {
    if (e.kind() != core::ErrorKind::kUsage) throw;
    throw core::UsageError("--db `{}` is not a league store: {}; {}", path, e.what(), kExpected);
  }
}

std::vector<FidelityStore> LoadFidelityStores(const std::vector<std::string>& paths) {
  if (paths.size() != 2) {
    throw core::UsageError("--db was given {} time(s){}; {}", paths.size(),
                           paths.empty() ? "" : fmt::format(" ({})", core::Join(paths, ", ")),
                           kExpected);
  }
  return {LoadFidelityStore(paths[0]), LoadFidelityStore(paths[1])};
}

FidelityReport ComputeFidelity(const FidelityStore& first, const FidelityStore& second) {
  if (first.profile == second.profile) {
    throw core::UsageError(
        "both stores are profile {} (`{}`, `{}`); fidelity compares a fast and a faithful store "
        "(two leagues of the same games on different physics profiles)",
        first.profile, first.path, second.path);
  }
  FidelityReport r;
  r.first = first;
  r.second = second;
  r.first.games.clear();
  r.second.games.clear();

  std::map<GameKey, std::vector<const FidelityGame*>> in_second;
  for (const auto& g : second.games) in_second[KeyOf(g)].push_back(&g);
  std::map<GameKey, int> seen_first;
  Collector left_out;
  std::vector<MatchedGame> matched;
  const auto label = [&](const FidelityGame* a, const FidelityGame* b) {
    std::string text = GameLabel(a ? *a : *b);
    std::vector<std::string> ids;
    if (a) ids.push_back(fmt::format("{} game {}", first.profile, a->game_id + 1));
    if (b) ids.push_back(fmt::format("{} game {}", second.profile, b->game_id + 1));
    text += fmt::format(" ({})", core::Join(ids, ", "));
    for (const FidelityGame* g : {a, b}) {
      if (g && g->status == league::kStatusAborted && !g->error.empty()) text += ": " + g->error;
    }
    return text;
  };
  for (const auto& g : first.games) {
    const GameKey key = KeyOf(g);
    const int index = seen_first[key]++;
    const auto it = in_second.find(key);
    const FidelityGame* other =
        it != in_second.end() && index < static_cast<int>(it->second.size()) ? it->second[index]
                                                                              : nullptr;
    if (!other) {
      left_out.Add(fmt::format("not in the schedule of {}", second.profile), label(&g, nullptr),
                   false);
      continue;
    }
    std::vector<std::string> reasons;
    for (const auto& reason : {NotUsable(g, first), NotUsable(*other, second)})
      if (!reason.empty()) reasons.push_back(reason);
    if (!reasons.empty()) {
      const bool list = g.status == league::kStatusAborted || g.status == league::kStatusFailed ||
                        other->status == league::kStatusAborted ||
                        other->status == league::kStatusFailed;
      left_out.Add(core::Join(reasons, " and "), label(&g, other), list);
      continue;
    }
    matched.push_back({&g, other});
  }
  for (const auto& [key, games] : in_second) {
    const auto seen = seen_first.find(key);
    const std::size_t used = seen == seen_first.end() ? 0 : static_cast<std::size_t>(seen->second);
    for (std::size_t i = used; i < games.size(); ++i) {
      left_out.Add(fmt::format("not in the schedule of {}", first.profile),
                   label(nullptr, games[i]), false);
    }
  }
  r.left_out = std::move(left_out.groups);
  r.matched = matched.size();
  if (matched.empty()) {
    throw core::UsageError(
        "no game of {} matches one of {} with status ok in both (games are matched by left "
        "agent, right agent, seed and half seconds); left out{}",
        StoreLabel(first), StoreLabel(second), LeftOutNote(r).substr(std::string("Left out").size()));
  }

  r.metrics.push_back(MakeMetric("total goals per game", "", matched, [](const FidelityGame& g) {
    return std::optional<double>(*g.score_left + *g.score_right);
  }));
  r.metrics.push_back(MakeMetric("goal difference per game (left - right)", "", matched,
                                 [](const FidelityGame& g) {
                                   return std::optional<double>(*g.score_left - *g.score_right);
                                 }));
  r.metrics.push_back(MakeMetric("falls per game (both teams)", "", matched,
                                 [](const FidelityGame& g) {
                                   return std::optional<double>(*g.falls_left + *g.falls_right);
                                 }));
  std::vector<std::string> agents;
  for (const auto& m : matched) {
    for (const auto* name : {&m.first->left, &m.first->right})
      if (std::find(agents.begin(), agents.end(), *name) == agents.end()) agents.push_back(*name);
  }
  for (const auto& agent : agents) {
    r.metrics.push_back(MakeMetric(
        "falls per game", agent, matched, [&agent](const FidelityGame& g) -> std::optional<double> {
          if (g.left != agent && g.right != agent) return std::nullopt;
          return (g.left == agent ? *g.falls_left : 0) + (g.right == agent ? *g.falls_right : 0);
        }));
  }
  return r;
}

std::string FidelityVerdictName(FidelityVerdict verdict) {
  switch (verdict) {
    case FidelityVerdict::kAgree: return "agree";
    case FidelityVerdict::kDiffer: return "differ";
    case FidelityVerdict::kUndecided: return "n/a";
  }
  return "n/a";
}

std::string RenderFidelityReport(Format format, const FidelityReport& report) {
  if (format == Format::kJson) return ReportJson(report).dump(2) + "\n";
  if (format == Format::kCsv) return RenderCsv(CsvTable(report));
  return Render(format, {DisplayTable(report)},
                fmt::format("holowalk fidelity {} vs {}", report.first.path, report.second.path));
}

}  // namespace reports
