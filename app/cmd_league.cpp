// holowalk league run|resume|status: round-robin and gauntlet leagues of games played by worker
// processes, stored game by game in SQLite (DESIGN 6.5, 7, 9).

#include <signal.h>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "app/commands.h"
#include "core/error.h"
#include "core/fields.h"
#include "league/config.h"
#include "league/runner.h"
#include "league/standings.h"
#include "league/store.h"
#include "params/agent_def.h"
#include "reports/league_report.h"

namespace app {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnStopSignal(int) { g_stop.store(true); }

// SIGINT/SIGTERM set the stop flag while a league runs; a second one ends the process at once.
class StopSignals {
 public:
  StopSignals() {
    g_stop.store(false);
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

struct LeagueOptions {
  std::string config;
  std::string db = "holowalk.db";
  std::optional<int> jobs;
  std::optional<int> games_per_pairing;
  std::optional<double> half_seconds;
  std::optional<std::string> profile;
  std::optional<std::int64_t> seed;
  std::optional<std::string> worker;
  int standings_every = 10;
  double progress_interval_s = 10.0;
};

std::string SelfExecutable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw core::RuntimeError("cannot find this executable through /proc/self/exe: {}", ec.message());
  return path.string();
}

void PrintTables(league::LeagueStore& store) {
  const league::LeagueInfo info = store.Info();
  const auto games = store.Games();
  std::cout << reports::RenderLeagueReport(reports::ReportKind::kCross, reports::Format::kText, info, games)
            << "\n"
            << reports::RenderLeagueReport(reports::ReportKind::kRecord, reports::Format::kText, info, games);
  std::cout.flush();
}

void Play(league::LeagueStore& store, const LeagueOptions& o) {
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
  run.stop = &g_stop;
  league::RunSummary summary;
  {
    StopSignals signals;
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
  if (summary.counts.failed > 0) {
    throw core::RuntimeError(
        "{} game(s) failed (listed above: crashes, hangs and bad records were tried {} times; "
        "a worker that refused its command line, once); `holowalk league resume --db {}` plays "
        "them again",
        summary.counts.failed, run.max_attempts, store.path());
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

void RunNew(const LeagueOptions& o) {
  core::Document doc = core::Document::LoadToml(o.config);
  if (o.jobs) doc.Set("jobs", core::FieldValue(static_cast<int64_t>(*o.jobs)), "--jobs");
  if (o.games_per_pairing)
    doc.Set("games_per_pairing", core::FieldValue(static_cast<int64_t>(*o.games_per_pairing)),
            "--games-per-pairing");
  if (o.half_seconds) doc.Set("half_seconds", core::FieldValue(*o.half_seconds), "--half-seconds");
  if (o.profile) doc.Set("profile", core::FieldValue(*o.profile), "--profile");
  if (o.seed) doc.Set("seed", core::FieldValue(static_cast<int64_t>(*o.seed)), "--seed");
  if (o.worker) doc.Set("worker", core::FieldValue(*o.worker), "--worker");
  const league::LeagueConfig config = league::LoadLeagueConfig(doc);
  if (config.worker.empty()) CheckAgentsPlayable(config, doc);
  league::LeagueStore store = league::LeagueStore::Create(o.db, config, VersionString());
  Play(store, o);
}

void Resume(const LeagueOptions& o) {
  league::LeagueStore store = league::LeagueStore::Open(o.db, /*read_only=*/false);
  Play(store, o);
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
}

void AddPlayOptions(CLI::App* cmd, LeagueOptions& o) {
  cmd->add_option("--jobs", o.jobs, "Games at once (default: the file's `jobs`; 0: one per core)");
  cmd->add_option("--standings-every", o.standings_every, "Print the standings every N games (0: never)")
      ->capture_default_str();
  // Hidden: tests run a stand-in worker; and a shorter progress interval.
  cmd->add_option("--worker", o.worker, "")->group("");
  cmd->add_option("--progress-interval", o.progress_interval_s, "")->group("");
}

void AddLeague(CLI::App& root) {
  auto* league = root.add_subcommand("league", "Round-robin and gauntlet leagues (the paper's Table 3)");
  league->require_subcommand(1);
  auto options = std::make_shared<LeagueOptions>();

  auto* run = league->add_subcommand("run", "Start a league from a definition file (leagues/*.toml)");
  run->add_option("CONFIG", options->config, "League definition file (TOML)")->required();
  run->add_option("--db", options->db, "League store (SQLite) to create")->capture_default_str();
  run->add_option("--games-per-pairing", options->games_per_pairing, "Games per pairing (even)");
  run->add_option("--half-seconds", options->half_seconds, "Length of each half [s]");
  run->add_option("--profile", options->profile, "Physics profile: fast|faithful");
  run->add_option("--seed", options->seed, "League seed (every game seed derives from it)");
  AddPlayOptions(run, *options);
  run->callback([options] { RunNew(*options); });

  auto* resume = league->add_subcommand("resume", "Play the games a stopped league still lacks");
  resume->add_option("--db", options->db, "League store")->capture_default_str();
  AddPlayOptions(resume, *options);
  resume->callback([options] { Resume(*options); });

  auto* status = league->add_subcommand("status", "Games done, to play, and the standings");
  status->add_option("--db", options->db, "League store")->capture_default_str();
  status->callback([options] { Status(*options); });
}

CommandRegistrar registrar(40, AddLeague);

}  // namespace
}  // namespace app
