// holowalk league run|resume|status|collect: round-robin and gauntlet leagues of games played by
// worker processes, here or on a Slurm cluster (--backend slurm), stored game by game in SQLite
// (DESIGN 6.5, 7, 9).

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/backend_flags.h"
#include "app/commands.h"
#include "app/flag_ranges.h"
#include "referee/limits.h"
#include "params/limits.h"
#include "league/limits.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "core/fields.h"
#include "league/config.h"
#include "league/runner.h"
#include "league/sprt.h"
#include "league/standings.h"
#include "league/store.h"
#include "params/agent_def.h"
#include "reports/league_report.h"
#include "reports/null_report.h"
#include "reports/pairs_report.h"

namespace app {
namespace {

// SIGINT/SIGTERM set the stop flag while a league runs; a second one ends the process at once.

struct LeagueOptions {
  std::string config;
  std::string db = "holowalk.db";
  std::optional<int> jobs;
  std::optional<int> games_per_pairing;
  std::optional<double> half_seconds;
  std::optional<std::string> profile;
  std::optional<std::int64_t> seed;
  std::optional<std::string> worker;
  // Sequential test ([sprt] keys; --sprt alone takes the file's or the defaults).
  bool sprt = false;
  std::optional<double> sprt_d0;
  std::optional<double> sprt_d1;
  std::optional<double> sprt_alpha;
  std::optional<double> sprt_beta;
  int standings_every = 10;
  double progress_interval_s = 10.0;
  BackendFlags backend;
};

void PrintTables(league::LeagueStore& store) {
  const league::LeagueInfo info = store.Info();
  const auto games = store.Games();
  std::cout << reports::RenderLeagueReport(reports::ReportKind::kCross, reports::Format::kText, info, games)
            << "\n"
            << reports::RenderLeagueReport(reports::ReportKind::kRecord, reports::Format::kText, info, games);
  if (info.config.sprt.enabled)
    std::cout << "\n"
              << reports::RenderPairsReport(reports::Format::kText, info, games);
  std::cout.flush();
}

// --sprt and --sprt-*: each given flag overrides its [sprt] key; with any of them, keys the file
// lacks take the defaults (H0: <= 0, H1: >= 0.3 goals per game, alpha = beta = 0.05).
void ApplySprtFlags(const LeagueOptions& o, core::Document& doc) {
  const bool any = o.sprt || o.sprt_d0 || o.sprt_d1 || o.sprt_alpha || o.sprt_beta;
  if (!any) return;
  const league::SprtSettings defaults;
  const auto apply = [&](const char* key, const std::optional<double>& flag, double fallback,
                         const char* flag_name) {
    const std::string full = fmt::format("{}.{}", league::kSprtSection, key);
    if (flag) {
      doc.Set(full, core::FieldValue(*flag), flag_name);
    } else if (!doc.Has(full)) {
      doc.Set(full, core::FieldValue(fallback), fmt::format("--sprt (default of {})", flag_name));
    }
  };
  apply("d0_goals", o.sprt_d0, defaults.d0_goals, "--sprt-d0");
  apply("d1_goals", o.sprt_d1, defaults.d1_goals, "--sprt-d1");
  apply("alpha", o.sprt_alpha, defaults.alpha, "--sprt-alpha");
  apply("beta", o.sprt_beta, defaults.beta, "--sprt-beta");
}

// Failed games a resume would play: all of them, except in pairings whose sequential test has
// finished (those play no more).
std::int64_t FailedStillToPlay(league::LeagueStore& store) {
  const league::LeagueInfo info = store.Info();
  if (!info.config.sprt.enabled) return store.Counts().failed;
  std::set<int> finished;
  for (const auto& t : league::StoredSprt(store))
    if (t.finished()) finished.insert(t.pairing);
  std::int64_t failed = 0;
  for (const auto& row : store.Games())
    failed += row.result && row.result->status == league::kStatusFailed && !finished.count(row.game.pairing);
  return failed;
}

void Play(league::LeagueStore& store, const LeagueOptions& o, const exec::BackendOptions& backend) {
  const league::LeagueInfo info = store.Info();
  league::RunOptions run;
  const std::string worker = o.worker ? *o.worker : info.config.worker;
  run.worker = worker.empty() ? SelfExecutable() : worker;
  run.jobs = o.jobs ? *o.jobs : info.config.jobs;
  if (run.jobs < 0) throw core::UsageError("--jobs {} is not accepted; >= 1, or 0 for one per core", run.jobs);
  run.game_deadline_s = info.config.game_deadline_s;
  run.max_attempts = info.config.retries + 1;
  run.standings_every = o.standings_every;
  run.progress_interval_s = o.progress_interval_s;
  run.stop = &ScopedStopSignals::flag();
  run.backend = backend;
  if (run.backend.backend == exec::Backend::kLocal) {
    const auto queued = store.OpenSlurmTasks();
    if (!queued.empty())
      std::cerr << fmt::format(
          "Note: {} game(s) were submitted to Slurm by an earlier session and have no result "
          "yet; they are played here again. `--backend slurm` would wait for them instead.\n",
          queued.size());
  }
  league::RunSummary summary;
  {
    ScopedStopSignals signals;
    summary = league::RunLeague(store, run, std::cerr);
  }
  if (summary.interrupted) {
    throw core::RuntimeError(
        "league interrupted: {} of {} games stored ({} in flight dropped); continue with "
        "`holowalk league resume --db {}`",
        summary.counts.finished() + summary.counts.failed, summary.counts.scheduled,
        summary.cancelled, store.path());
  }
  PrintTables(store);
  const std::int64_t failed = FailedStillToPlay(store);
  if (failed > 0) {
    throw core::RuntimeError(
        "{} game(s) failed (listed above: crashes, hangs and bad records were tried {} times; "
        "a worker that refused its command line, once); `holowalk league resume --db {}` plays "
        "them again",
        failed, run.max_attempts, store.path());
  }
}

// With holowalk itself as the worker, every agent must load (its file and its parameter sets)
// before a single game is scheduled; a stand-in worker knows its own agents.
void CheckAgentsPlayable(const league::LeagueConfig& config, const core::Document& doc) {
  std::vector<std::string> problems;
  for (const auto& name : config.agents) {
    try {
      params::LoadAgentDefinition(name);
    } catch (const core::Error& e) {
      problems.push_back(fmt::format("agent \"{}\": {}", name, e.what()));
    }
  }
  if (problems.empty()) return;
  const core::DocumentEntry* entry = doc.Find("agents");
  std::string message = fmt::format("{}: `agents`: {} of {} agents cannot play:",
                                    entry ? entry->origin : doc.source(), problems.size(),
                                    config.agents.size());
  for (const auto& p : problems) message += "\n  " + p;
  throw core::Error(core::ErrorKind::kUsage, message);
}

void RunNewFrom(core::Document& doc, const LeagueOptions& o) {
  const exec::BackendOptions backend = BackendFrom(o.backend);
  if (o.jobs) doc.Set("jobs", core::FieldValue(static_cast<int64_t>(*o.jobs)), "--jobs");
  if (o.games_per_pairing)
    doc.Set("games_per_pairing", core::FieldValue(static_cast<int64_t>(*o.games_per_pairing)),
            "--games-per-pairing");
  if (o.half_seconds) doc.Set("half_seconds", core::FieldValue(*o.half_seconds), "--half-seconds");
  if (o.profile) doc.Set("profile", core::FieldValue(*o.profile), "--profile");
  if (o.seed) doc.Set("seed", core::FieldValue(static_cast<int64_t>(*o.seed)), "--seed");
  if (o.worker) doc.Set("worker", core::FieldValue(*o.worker), "--worker");
  ApplySprtFlags(o, doc);
  const league::LeagueConfig config = league::LoadLeagueConfig(doc);
  if (config.worker.empty()) CheckAgentsPlayable(config, doc);
  league::LeagueStore store = league::LeagueStore::Create(o.db, config, VersionString());
  Play(store, o, backend);
}

void RunNew(const LeagueOptions& o) {
  core::Document doc = core::Document::LoadToml(o.config);
  RunNewFrom(doc, o);
}

// `league null`: the agent against itself, one game per seed, then the null check's verdict.
// A store that already holds the null league goes on (as `league resume`).
void RunNull(const LeagueOptions& o, const std::string& agent) {
  if (std::filesystem::exists(o.db)) {
    league::LeagueStore store = league::LeagueStore::Open(o.db, /*read_only=*/false);
    const league::LeagueInfo info = store.Info();
    if (info.config.agents != std::vector<std::string>{agent} || !info.config.self_play)
      throw core::UsageError("`{}` holds league \"{}\", not the null league of {}; give another --db",
                             o.db, info.config.name, agent);
    std::cerr << fmt::format("`{}` holds the null league of {}; resuming it\n", o.db, agent);
    Play(store, o, BackendFrom(o.backend));
  } else {
    if (agent.empty() || agent.find_first_of("\"\\ \t\n") != std::string::npos)
      throw core::UsageError("--agent \"{}\" is not accepted; an agent name (params/agents/NAME.toml)",
                             agent);
    core::Document doc = core::Document::ParseToml(
        fmt::format("name = \"null-{}\"\nagents = [\"{}\"]\nformat = \"round-robin\"\n"
                    "self_play = true\ngames_per_pairing = 40\nhalf_seconds = 300\n"
                    "profile = \"fast\"\nseed = 1\n",
                    agent, agent),
        "league null");
    RunNewFrom(doc, o);
  }
  league::LeagueStore store = league::LeagueStore::Open(o.db, /*read_only=*/true);
  std::cout << "\n" << reports::RenderNullReport(reports::Format::kText, store.Info(), store.Games());
  std::cout.flush();
}

void Resume(const LeagueOptions& o) {
  const exec::BackendOptions backend = BackendFrom(o.backend);
  league::LeagueStore store = league::LeagueStore::Open(o.db, /*read_only=*/false);
  Play(store, o, backend);
}

void Status(const LeagueOptions& o) {
  league::LeagueStore store = league::LeagueStore::Open(o.db, /*read_only=*/true);
  const league::LeagueInfo info = store.Info();
  const league::StoreCounts c = store.Counts();
  const auto games = store.Games();
  std::cout << fmt::format(
      "League \"{}\" ({}, created {} by {})\n"
      "{}/{} games finished: {} ok, {} aborted (physics); {} failed (infrastructure); {} to play\n",
      info.config.name, o.db, info.created_utc, info.build, c.finished(), c.scheduled, c.ok,
      c.aborted, c.failed, c.missing() + c.failed);
  std::cout << league::StandingsLine(league::AgentRecords(games, info.config.agents), c.finished())
            << "\n";
  for (const auto& t : league::StoredSprt(store))
    std::cout << league::SprtLine(t, info.config.sprt.hypotheses()) << "\n";
  if (store.HasSlurmTable()) {
    const auto queued = store.OpenSlurmTasks();
    if (!queued.empty())
      std::cout << fmt::format("{} Slurm task(s) submitted for games without a result yet\n",
                               queued.size());
  }
}

void Collect(const LeagueOptions& o) {
  league::LeagueStore store = league::LeagueStore::Open(o.db, /*read_only=*/false);
  const std::string dir = exec::ResultsDir(o.backend.options, o.db);
  if (!std::filesystem::is_directory(dir))
    throw core::UsageError("`{}`: no results directory; give the one the league used with --results", dir);
  const league::CollectSummary c = league::CollectResults(store, dir);
  const league::StoreCounts counts = store.Counts();
  std::cout << fmt::format(
      "Collected {}: {} result(s) merged, {} already stored, {} failed attempt(s) (not "
      "results), {} rejected; the store has {}/{} games finished\n",
      dir, c.merged, c.already, c.unusable, c.rejected.size(), counts.finished(), counts.scheduled);
  for (const auto& r : c.rejected) std::cout << "  rejected " << r << "\n";
  std::cout.flush();
  if (!c.rejected.empty())
    throw core::RuntimeError("{} result file(s) in `{}` do not answer this league's schedule "
                             "(listed above); they were not merged",
                             c.rejected.size(), dir);
}

void AddPlayOptions(CLI::App* cmd, LeagueOptions& o) {
  cmd->add_option("--jobs", o.jobs, "Games at once (default: the file's `jobs`; 0: one per core)")
      ->check(RangeCheck(league::kJobsRange, "0: one per core"));
  AddBackendFlags(cmd, o.backend,
                  {"games", "game", "an array job", "the league's game_deadline_s"});
  cmd->add_option("--standings-every", o.standings_every, "Print the standings every N games (0: never)")
      ->capture_default_str()
      ->check(RangeCheck(league::kStandingsEveryRange, "0: never"));
  // Hidden: tests run a stand-in worker; and a shorter progress interval.
  cmd->add_option("--worker", o.worker, "")->group("");
  cmd->add_option("--progress-interval", o.progress_interval_s, "")->group("")
      ->check(RangeCheck(league::kIntervalSecondsRange));
}

void AddLeague(CLI::App& root) {
  auto* league = root.add_subcommand("league", "Round-robin and gauntlet leagues (the paper's Table 3)");
  league->require_subcommand(1);
  auto options = std::make_shared<LeagueOptions>();

  auto* run = league->add_subcommand("run", "Start a league from a definition file (leagues/*.toml)");
  run->add_option("CONFIG", options->config, "League definition file (TOML)")->required();
  run->add_option("--db", options->db, "League store (SQLite) to create")->capture_default_str();
  run->add_option("--games-per-pairing", options->games_per_pairing, "Games per pairing (even)")
      ->check(RangeCheck(league::kGamesPerPairingRange, "even"));
  run->add_option("--half-seconds", options->half_seconds, "Length of each half [s]")
      ->check(RangeCheck(referee::kHalfSecondsRange, "length of one half"));
  run->add_option("--profile", options->profile, "Physics profile: fast|faithful");
  run->add_option("--seed", options->seed, "League seed (every game seed derives from it)");
  run->add_flag("--sprt", options->sprt,
                "Stop each pairing by a sequential test of its mean goal difference per game "
                "(the file's [sprt] keys, or H0: <= 0, H1: >= 0.3, alpha = beta = 0.05)");
  run->add_option("--sprt-d0", options->sprt_d0,
                  "SPRT H0: mean goal difference per game <= D0 (implies --sprt)");
  run->add_option("--sprt-d1", options->sprt_d1,
                  "SPRT H1: mean goal difference per game >= D1 (> D0; implies --sprt)");
  run->add_option("--sprt-alpha", options->sprt_alpha,
                  "SPRT false-positive rate, P(accept H1 | D0) (implies --sprt)");
  run->add_option("--sprt-beta", options->sprt_beta,
                  "SPRT false-negative rate, P(accept H0 | D1) (implies --sprt)");
  AddPlayOptions(run, *options);
  run->callback([options] { RunNew(*options); });

  auto* null = league->add_subcommand(
      "null", "Null-league check: an agent against itself, one game per seed, and whether the "
              "harness shows a side, kick-off or seed bias");
  auto agent = std::make_shared<std::string>();
  null->add_option("--agent", *agent, "The agent to play against itself")->required();
  null->add_option("--db", options->db, "League store (created, or resumed if it holds this check)")
      ->capture_default_str();
  null->add_option("--games", options->games_per_pairing, "Self-play games, each on its own seed "
                                                          "(even; default 40)");
  null->add_option("--half-seconds", options->half_seconds, "Length of each half [s] (default 300)");
  null->add_option("--profile", options->profile, "Physics profile: fast|faithful (default fast)");
  null->add_option("--seed", options->seed, "League seed (default 1)");
  AddPlayOptions(null, *options);
  null->callback([options, agent] { RunNull(*options, *agent); });

  auto* resume = league->add_subcommand("resume", "Play the games a stopped league still lacks");
  resume->add_option("--db", options->db, "League store")->capture_default_str();
  AddPlayOptions(resume, *options);
  resume->callback([options] { Resume(*options); });

  auto* status = league->add_subcommand("status", "Games done, to play, and the standings");
  status->add_option("--db", options->db, "League store")->capture_default_str();
  status->callback([options] { Status(*options); });

  auto* collect = league->add_subcommand(
      "collect", "Merge a Slurm league's result files into its store (idempotent)");
  collect->add_option("--db", options->db, "League store")->capture_default_str();
  collect->add_option("--results", options->backend.options.results_dir, "Results directory (default: DB.results)");
  collect->callback([options] { Collect(*options); });
}

CommandRegistrar registrar(40, AddLeague);

}  // namespace
}  // namespace app
