// holowalk report cross|record|games|pairs|ratings|null|speeds|learning|fidelity: tables and
// figures from stores (DESIGN 6.2, 6.5, 9): cross, record, games, pairs (pentanomial and
// sequential tests), ratings (Elo and goal ratings with intervals) and null (self-play bias
// check) read a league store; speeds reads the speed
// campaigns of `holowalk speed --db` (Table 2); learning reads one or more `holowalk learn`
// stores (Figure 4, Figure 5 with --weights, as SVG drawn by gnuplot; or the numbers);
// fidelity compares two league stores of the same games, one fast and one faithful (DESIGN 4's fidelity suite, game part).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.h"
#include "core/error.h"
#include "core/sprt.h"
#include "core/text.h"
#include "league/speed_store.h"
#include "league/store.h"
#include "reports/fidelity_report.h"
#include "reports/league_report.h"
#include "reports/null_report.h"
#include "reports/pairs_report.h"
#include "reports/ratings_report.h"
#include "reports/learning_report.h"
#include "reports/speed_report.h"
#include "reports/table.h"

namespace app {
namespace {

const std::vector<std::string> kKinds = {"cross",   "record",  "games", "pairs", "ratings",
                                         "null",    "speeds",  "learning", "fidelity"};

struct ReportOptions {
  std::string kind;
  std::vector<std::string> db;
  std::string format;  ///< empty: text (learning: svg when --out is given)
  std::string out;     ///< empty: stdout
  bool weights = false;
  // ratings
  int bootstrap = 1000;
  std::int64_t seed = 1;
  // pairs: replay a sequential test with these hypotheses
  std::optional<double> sprt_d0;
  std::optional<double> sprt_d1;
  double sprt_alpha = 0.05;
  double sprt_beta = 0.05;
};

// The hypotheses to replay in `report pairs`: both of --sprt-d0 and --sprt-d1, or neither.
std::optional<core::SprtHypotheses> ReplayHypotheses(const ReportOptions& o) {
  if (!o.sprt_d0 && !o.sprt_d1) return std::nullopt;
  if (!o.sprt_d0 || !o.sprt_d1)
    throw core::UsageError("--sprt-d0 and --sprt-d1 go together: the test needs both hypotheses "
                           "(H0: difference <= D0, H1: difference >= D1 goals per game)");
  const core::SprtHypotheses h{*o.sprt_d0, *o.sprt_d1, o.sprt_alpha, o.sprt_beta};
  if (const std::string problem = core::SprtHypothesesProblem(h); !problem.empty())
    throw core::UsageError("--sprt-d0/--sprt-d1/--sprt-alpha/--sprt-beta: {}", problem);
  return h;
}

// Writes the report to --out (replacing the file whole) or stdout.
void Emit(const std::string& text, const std::string& out) {
  if (out.empty()) {
    std::cout << text;
    return;
  }
  const std::string tmp = out + ".tmp";
  {
    std::ofstream file(tmp);
    if (!file) throw core::UsageError("--out `{}` cannot be written", out);
    file << text;
    if (!file) throw core::UsageError("--out `{}` cannot be written", out);
  }
  std::filesystem::rename(tmp, out);
}

std::string OneStore(const ReportOptions& o, const char* default_db) {
  if (o.db.size() > 1) {
    throw core::UsageError(
        "--db was given {} times; `report {}` reads one store ({}); only "
        "`report learning` takes several (`report fidelity` exactly two)",
        o.db.size(), o.kind, core::Join(o.db, ", "));
  }
  return o.db.empty() ? default_db : o.db.front();
}

reports::Format TableFormat(const std::string& name) {
  if (name == "svg") {
    throw core::UsageError(
        "--format svg draws figures, which only `report learning` has; accepted here: {}",
        core::Join(reports::FormatNames(), ", "));
  }
  return reports::ParseFormat(name.empty() ? "text" : name);
}

void RunLearningReport(const ReportOptions& o) {
  std::vector<reports::LearningRun> runs;
  for (const auto& path : o.db.empty() ? std::vector<std::string>{"holowalk-learn.db"} : o.db)
    runs.push_back(reports::LoadLearningRun(path));
  reports::LabelRuns(runs);
  const bool svg = o.format == "svg" || (o.format.empty() && !o.out.empty());
  if (!svg) {
    if (o.weights) {
      throw core::UsageError(
          "--weights selects Figure 5 of the SVG output; with --format {} the "
          "weights are among the numbers already",
          o.format.empty() ? "text" : o.format);
    }
    Emit(reports::RenderLearningNumbers(TableFormat(o.format), runs), o.out);
    return;
  }
  if (o.out.empty()) {
    throw core::UsageError("--format svg needs --out FIG.svg, the file to draw into");
  }
  const auto figure =
      o.weights ? reports::LearningFigure::kWeights : reports::LearningFigure::kFitness;
  if (o.weights) {
    if (const auto left_out = reports::RunsWithoutWeights(runs);
        !left_out.empty() && left_out.size() < runs.size()) {
      fmt::print(stderr, "report learning: Figure 5 leaves out runs without reward weights: {}\n",
                 core::Join(left_out, "; "));
    }
  }
  reports::DrawLearningFigure(figure, runs, o.out);
  fmt::print(stderr, "report learning: Figure {} of {} run(s) written to {}\n", o.weights ? 5 : 4,
             runs.size(), o.out);
}

void RunReport(const ReportOptions& o) {
  bool known = false;
  for (const auto& k : kKinds) known |= k == o.kind;
  if (!known) {
    throw core::UsageError("report kind `{}` is not available; accepted: {}{}", o.kind,
                           core::Join(kKinds, ", "), core::DidYouMean(o.kind, kKinds));
  }
  if (o.kind != "pairs" && (o.sprt_d0 || o.sprt_d1))
    throw core::UsageError("--sprt-d0/--sprt-d1 belong to `report pairs` (a sequential test "
                           "replayed on the stored pairs), not `report {}`",
                           o.kind);
  if (o.kind != "learning" && o.weights)
    throw core::UsageError("--weights belongs to `report learning` (Figure 5), not `report {}`",
                           o.kind);
  if (o.kind == "learning") {
    RunLearningReport(o);
    return;
  }
  const reports::Format format = TableFormat(o.format);
  if (o.kind == "fidelity") {
    const auto stores = reports::LoadFidelityStores(o.db);
    Emit(reports::RenderFidelityReport(format, reports::ComputeFidelity(stores[0], stores[1])),
         o.out);
    return;
  }
  const std::string db = OneStore(o, "holowalk.db");
  if (o.kind == "speeds") {
    league::SpeedStore store = league::SpeedStore::OpenForReading(db);
    std::vector<reports::CampaignSpeeds> campaigns;
    for (const auto& c : store.Campaigns())
      campaigns.push_back(reports::ComputeCampaignSpeeds(c, store.Trials(c.id)));
    Emit(reports::RenderSpeedReport(format, campaigns, db), o.out);
    return;
  }
  league::LeagueStore store = league::LeagueStore::Open(db, /*read_only=*/true);
  if (o.kind == "pairs") {
    Emit(reports::RenderPairsReport(format, store.Info(), store.Games(), ReplayHypotheses(o)), o.out);
    return;
  }
  if (o.kind == "ratings") {
    if (o.seed < 0) throw core::UsageError("--seed {} is not accepted; a non-negative integer", o.seed);
    reports::RatingsOptions ro;
    ro.bootstrap = o.bootstrap;
    ro.seed = static_cast<std::uint64_t>(o.seed);
    Emit(reports::RenderRatingsReport(format, store.Info(), store.Games(), ro), o.out);
    return;
  }
  if (o.kind == "null") {
    Emit(reports::RenderNullReport(format, store.Info(), store.Games()), o.out);
    return;
  }
  const reports::ReportKind kind = reports::ParseReportKind(o.kind);
  Emit(reports::RenderLeagueReport(kind, format, store.Info(), store.Games()), o.out);
}

void AddReport(CLI::App& root) {
  auto options = std::make_shared<ReportOptions>();
  auto* cmd = root.add_subcommand(
      "report",
      "Tables and figures from a store: cross, record, games, speeds, learning, fidelity");
  cmd->add_option("KIND", options->kind,
                  "cross (Table 3: mean goal difference, row minus column), record (wins, "
                  "losses, ties, goals, points), games (raw), pairs (pair outcomes, "
                  "pentanomial, and each pairing's sequential test), ratings (Elo and goal "
                  "ratings with bootstrap intervals and LOS), null (self-play bias check), speeds (Table 2, from `speed "
                  "--db`), learning (Figures 4 and 5, from `learn --db`), fidelity (fast against "
                  "faithful: goals and falls per game of two league stores of the same games)")
      ->required();
  cmd->add_option("--db", options->db,
                  "Store to read (default holowalk.db; learning: holowalk-learn.db); learning "
                  "takes several, one curve each; fidelity exactly two: --db FAST.db --db "
                  "FAITHFUL.db");
  cmd->add_option("--format", options->format,
                  "text|markdown|csv|latex|html|json, or svg (learning; the default there when "
                  "--out is given) [default: text]");
  cmd->add_option("--out", options->out, "Write to this file instead of stdout (svg: required)");
  cmd->add_flag("--weights", options->weights,
                "learning: draw Figure 5 (reward weights against generation) instead of Figure 4");
  cmd->add_option("--bootstrap", options->bootstrap,
                  "ratings: bootstrap replicates over side-swapped pairs (100 to 100000)")
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "ratings: seed of the bootstrap")->capture_default_str();
  cmd->add_option("--sprt-d0", options->sprt_d0,
                  "pairs: replay a sequential test, H0: mean goal difference per game <= D0");
  cmd->add_option("--sprt-d1", options->sprt_d1,
                  "pairs: replay a sequential test, H1: mean goal difference per game >= D1");
  cmd->add_option("--sprt-alpha", options->sprt_alpha, "pairs: false-positive rate of the replay")
      ->capture_default_str();
  cmd->add_option("--sprt-beta", options->sprt_beta, "pairs: false-negative rate of the replay")
      ->capture_default_str();
  cmd->callback([options] { RunReport(*options); });
}

CommandRegistrar registrar(50, AddReport);

}  // namespace
}  // namespace app
