#include "league/runner.h"

#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "core/error.h"
#include "exec/progress.h"
#include "core/text.h"
#include "exec/backend.h"
#include "league/game_record.h"
#include "league/sprt.h"
#include "league/standings.h"

namespace league {
namespace {

std::string FormatNumber(double value) { return fmt::format("{}", value); }

std::string LastLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const auto pos = text.rfind('\n');
  return pos == std::string::npos ? text : text.substr(pos + 1);
}

// A stored result from a valid record.
GameResult FromRecord(const ScheduledGame& game, const GameRecord& rec, const std::string& text,
                      int attempts, const std::vector<std::string>& failures) {
  GameResult r;
  r.game_id = game.game_id;
  r.status = rec.status == "ok" ? kStatusOk : kStatusAborted;
  r.score_left = rec.score_left;
  r.score_right = rec.score_right;
  r.left_hash = rec.left.agent_hash;
  r.right_hash = rec.right.agent_hash;
  r.left_set_hashes = rec.left.set_hashes.dump();
  r.right_set_hashes = rec.right.set_hashes.dump();
  r.build = rec.build;
  r.telemetry = rec.telemetry.dump();
  r.wall_s = rec.wall_s;
  r.simulated_s = rec.simulated_s;
  r.real_time_factor = rec.real_time_factor;
  r.attempts = attempts;
  std::vector<std::string> notes = failures;
  if (rec.error) notes.insert(notes.begin(), *rec.error);
  if (r.status == kStatusAborted && !rec.error) notes.insert(notes.begin(), "aborted (no reason given)");
  r.error = core::Join(notes, "; ");
  r.record = text;
  return r;
}

GameResult Failed(const ScheduledGame& game, int attempts, const std::vector<std::string>& failures,
                  const std::string& record, double wall_s) {
  GameResult r;
  r.game_id = game.game_id;
  r.status = kStatusFailed;
  r.attempts = attempts;
  r.error = core::Join(failures, "; ");
  r.record = record;
  r.wall_s = wall_s;
  return r;
}

class Session {
 public:
  Session(LeagueStore& store, const RunOptions& options, std::ostream& log)
      : store_(store), options_(options), log_(log), info_(store.Info()),
        pairings_(MakePairings(info_.config)), rows_(store.Games()) {
    for (std::size_t i = 0; i < rows_.size(); ++i) row_index_[rows_[i].game.game_id] = i;
  }

  RunSummary Run() {
    StartSprt();
    const std::vector<ScheduledGame> to_play = WithoutFinishedPairings(store_.ToPlay());
    const StoreCounts before = store_.Counts();
    const std::size_t dropped = static_cast<std::size_t>(before.scheduled - before.finished()) -
                                to_play.size();
    exec::ProgressPrinter progress(
        log_, exec::Progress(static_cast<std::size_t>(before.scheduled) - dropped,
                             static_cast<std::size_t>(before.finished()),
                             exec::ProgressPrinter::SteadyClock()()),
        exec::ProgressPrinter::SteadyClock(), options_.progress_interval_s);
    progress_ = &progress;
    const bool slurm = options_.backend.backend == exec::Backend::kSlurm;
    const std::string results_dir = exec::ResultsDir(options_.backend, store_.path());
    if (slurm) {
      const int max_running = options_.backend.slurm.max_running;
      log_ << fmt::format(
          "League \"{}\": {} games scheduled, {} to play, on Slurm ({}; results in {}) ({})\n",
          info_.config.name, before.scheduled, to_play.size(),
          max_running > 0 ? fmt::format("at most {} running", max_running)
                          : std::string("no limit on running tasks"),
          results_dir, store_.path());
    } else {
      log_ << fmt::format("League \"{}\": {} games scheduled, {} to play{}, {} at once ({})\n",
                          info_.config.name, before.scheduled, to_play.size(),
                          sprt() ? " at most (each pairing stops when its sequential test decides)"
                                 : "",
                          exec::WorkerPool(exec::LocalPoolConfig(RunnerConfigFor(results_dir))).jobs(),
                          store_.path());
    }

    // A record that does not parse or answers another game is an infrastructure failure: the
    // pool's record_problem hook rejects it, so the pool retries it like a crash.
    std::map<std::uint64_t, const ScheduledGame*> by_tag;
    std::vector<exec::WorkerJob> jobs;
    for (const auto& g : to_play) {
      exec::WorkerJob job;
      job.argv = GameArgv(options_.worker, g, info_.config);
      job.deadline_s = options_.game_deadline_s;
      job.tag = static_cast<std::uint64_t>(g.game_id);
      by_tag[job.tag] = &g;
      jobs.push_back(std::move(job));
    }
    const auto record_problem = [&](const exec::WorkerJob& job, std::string_view record) {
      return RecordProblem(*by_tag.at(job.tag), record);
    };
    const auto on_result = [&](const exec::JobResult& jr) {
      const ScheduledGame& game = *by_tag.at(jr.tag);
      if (slurm && jr.status != exec::JobStatus::kCancelled &&
          store_.database()
                  .QueryInt64("SELECT COUNT(*) FROM result WHERE game_id = ? AND status != 'failed'",
                              game.game_id)
                  .value_or(0) > 0) {
        // Merged meanwhile by `league collect`: the store keeps the first result.
        log_ << fmt::format("Game {} was merged meanwhile (league collect); kept as stored\n",
                            game.game_id + 1);
        if (progress_) progress_->Add();
        return;
      }
      std::vector<std::string> failures;
      // A game failed in an earlier session starts afresh with its earlier attempts noted.
      if (const auto& row = rows_[row_index_.at(game.game_id)]; row.result)
        failures.push_back(fmt::format("earlier session: {}", row.result->error));
      failures.insert(failures.end(), jr.failures.begin(), jr.failures.end());
      switch (jr.status) {
        case exec::JobStatus::kCancelled:
          ++summary_.cancelled;
          if (slurm) store_.DropSlurmTasks(game.game_id);  // cancelled: nothing to wait for
          return;
        case exec::JobStatus::kFailed:
          if (!jr.stderr_tail.empty())
            failures.push_back(fmt::format("stderr: {}", LastLine(jr.stderr_tail)));
          Store(Failed(game, jr.attempts, failures, jr.record, jr.wall_s));
          return;
        case exec::JobStatus::kPhysicsFailure:
          if (!RecordProblem(game, jr.record).empty()) {
            // Exit status 3 without a usable record: still a physics failure, final.
            GameResult r = Failed(game, jr.attempts, failures, jr.record, jr.wall_s);
            r.status = kStatusAborted;
            r.error = fmt::format("worker exited with the physics status {}: {}",
                                  exec::kWorkerExitPhysics, LastLine(jr.stderr_tail));
            Store(r);
            return;
          }
          break;
        case exec::JobStatus::kOk:
          break;
      }
      Store(FromRecord(game, ParseGameRecord(jr.record), jr.record, jr.attempts, failures));
    };
    exec::RunnerConfig runner = RunnerConfigFor(results_dir);
    runner.record_problem = record_problem;
    if (slurm) AddSlurmResume(runner);
    if (sprt()) {
      runner.skip = [&](const exec::WorkerJob& job) {
        return finished_pairings_.count(by_tag.at(job.tag)->pairing) > 0;
      };
    }
    const exec::PoolSummary ps = exec::MakeRunner(options_.backend, runner)->Run(jobs, on_result);
    summary_.cancelled += ps.not_started;
    summary_.skipped += ps.skipped;
    if (ps.stopped) summary_.interrupted = true;
    if (Stopped()) {
      summary_.interrupted = true;
    }
    // The printer prints by itself when the last game is stored.
    if (summary_.interrupted || to_play.empty()) progress.Print();
    summary_.counts = store_.Counts();
    if (options_.standings_every > 0 && (stored_ == 0 || stored_ % options_.standings_every != 0))
      log_ << StandingsLine(AgentRecords(rows_, info_.config.agents), summary_.counts.finished())
           << "\n";
    progress_ = nullptr;
    return summary_;
  }

 private:
  bool Stopped() const { return options_.stop && options_.stop->load(); }
  bool sprt() const { return info_.config.sprt.enabled; }

  // The sequential tests as the stored games give them; those already finished are reported.
  void StartSprt() {
    if (!sprt()) return;
    tests_ = EvaluateSprt(info_.config, rows_);
    StoreSprt(store_, tests_);
    for (const auto& t : tests_) {
      if (!t.finished()) continue;
      finished_pairings_.insert(t.pairing);
      log_ << SprtLine(t, info_.config.sprt.hypotheses()) << "\n";
    }
  }

  std::vector<ScheduledGame> WithoutFinishedPairings(std::vector<ScheduledGame> games) const {
    std::erase_if(games, [&](const ScheduledGame& g) { return finished_pairings_.count(g.pairing) > 0; });
    return games;
  }

  // After a result of pairing `pairing`: the test again; a new state is stored, a decision logged.
  void UpdateSprt(int pairing) {
    if (!sprt() || finished_pairings_.count(pairing)) return;
    for (auto& t : tests_) {
      if (t.pairing != pairing) continue;
      PairingTest now = EvaluatePairing(info_.config.sprt.hypotheses(), pairings_[pairing], rows_);
      if (now == t) return;
      t = now;
      StoreSprt(store_, {t});
      if (t.finished()) {
        finished_pairings_.insert(pairing);
        log_ << SprtLine(t, info_.config.sprt.hypotheses()) << "\n";
      }
    }
  }

  // Empty when `record` is a valid record answering `game`, else why it is not.
  std::string RecordProblem(const ScheduledGame& game, std::string_view record) const {
    try {
      const GameRecord rec = ParseGameRecord(std::string(record));
      const std::string mismatch = RecordMismatch(rec, game.left, game.right, game.seed,
                                                  info_.config.half_seconds, info_.config.profile);
      if (!mismatch.empty()) return "record does not answer the game: " + mismatch;
      return {};
    } catch (const core::Error& e) {
      return e.what();
    }
  }

  // What the league asks of its back-end: the games' deadline and retries, the stop flag.
  exec::RunnerConfig RunnerConfigFor(const std::string& results_dir) const {
    exec::RunnerConfig c;
    c.jobs = options_.jobs;
    c.default_deadline_s = options_.game_deadline_s;
    c.max_attempts = options_.max_attempts;
    c.stop = options_.stop;
    c.job_name = "holowalk-league";
    c.key_prefix = kGameKeyPrefix;
    c.results_dir = results_dir;
    c.status = [this](const std::string& line) { log_ << line << "\n"; };
    return c;
  }

  // Slurm: wait for the tasks an earlier session submitted, and store every new submission's
  // task ids before it can finish (slurm_task), for the next resume.
  void AddSlurmResume(exec::RunnerConfig& runner) {
    for (const auto& t : store_.OpenSlurmTasks())
      runner.known.push_back(exec::SlurmTask{static_cast<std::uint64_t>(t.game_id), t.attempt, t.job_id});
    if (!runner.known.empty())
      log_ << fmt::format("Slurm: {} task(s) submitted earlier for games without a result; "
                          "waiting for those still queued or running\n",
                          runner.known.size());
    runner.on_submitted = [this](const std::vector<exec::SlurmTask>& tasks) {
      std::vector<SlurmTaskRow> rows;
      for (const auto& t : tasks)
        rows.push_back(SlurmTaskRow{t.job_id, static_cast<std::int64_t>(t.tag), t.attempt, ""});
      store_.AddSlurmTasks(rows);
      log_ << fmt::format("Slurm: submitted {} task(s) as array job {}\n", tasks.size(),
                          tasks.front().job_id.substr(0, tasks.front().job_id.find('_')));
    };
  }

  void Store(const GameResult& result) {
    store_.WriteResult(result);
    GameRow& row = rows_[row_index_.at(result.game_id)];
    row.result = result;
    const ScheduledGame& g = row.game;
    const std::string head =
        fmt::format("game {} of {} ({} vs {}, seed {})", g.game_id + 1, rows_.size(), g.left,
                    g.right, g.seed);
    if (result.status == kStatusOk) {
      ++summary_.ok;
      log_ << fmt::format("Finished {}: {}-{}{}\n", head, *result.score_left, *result.score_right,
                          result.attempts > 1 ? fmt::format(" (attempt {})", result.attempts) : "");
    } else if (result.status == kStatusAborted) {
      ++summary_.aborted;
      log_ << fmt::format("Aborted {}: {{{}}}\n", head, result.error);
    } else {
      ++summary_.failed;
      log_ << fmt::format("Failed {} after {} attempts: {}\n", head, result.attempts, result.error);
    }
    ++stored_;
    UpdateSprt(g.pairing);
    if (progress_) progress_->Add();
    if (options_.standings_every > 0 && stored_ % options_.standings_every == 0) {
      std::int64_t finished = 0;
      for (const auto& r : rows_) finished += r.result && r.result->status != kStatusFailed;
      log_ << StandingsLine(AgentRecords(rows_, info_.config.agents), finished) << "\n";
    }
  }

  LeagueStore& store_;
  const RunOptions& options_;
  std::ostream& log_;
  LeagueInfo info_;
  std::vector<Pairing> pairings_;
  std::vector<GameRow> rows_;
  std::map<std::int64_t, std::size_t> row_index_;
  exec::ProgressPrinter* progress_ = nullptr;
  RunSummary summary_;
  std::int64_t stored_ = 0;
  std::vector<PairingTest> tests_;     ///< sequential tests (leagues with [sprt])
  std::set<int> finished_pairings_;    ///< decided or at the cap: no new game starts
};

}  // namespace

std::vector<std::string> GameArgv(const std::string& worker, const ScheduledGame& game,
                                  const LeagueConfig& config) {
  return {worker,           "game",    "--left",
          game.left,        "--right", game.right,
          "--seed",         fmt::format("{}", game.seed),
          "--half-seconds", FormatNumber(config.half_seconds),
          "--profile",      config.profile};
}

RunSummary RunLeague(LeagueStore& store, const RunOptions& options, std::ostream& log) {
  if (options.worker.empty()) throw core::UsageError("no worker executable given for the games");
  exec::CheckBackendOptions(options.backend);
  if (options.backend.backend == exec::Backend::kSlurm && store.Info().config.sprt.enabled)
    throw core::UsageError(
        "--backend slurm does not run leagues with a sequential test ([sprt] or --sprt) in this "
        "version: an array job submits every game at once; use --backend local");
  return Session(store, options, log).Run();
}

CollectSummary CollectResults(LeagueStore& store, const std::string& results_dir) {
  CollectSummary summary;
  const LeagueInfo info = store.Info();
  std::map<std::int64_t, GameRow> rows;
  for (auto& row : store.Games()) rows[row.game.game_id] = row;
  std::vector<std::string> bad;
  const auto files = exec::ReadSlurmResults(results_dir, kGameKeyPrefix, &bad);
  for (const auto& b : bad) summary.rejected.push_back(b);
  std::vector<GameResult> to_write;
  std::map<std::int64_t, bool> taken;  // games given a result by this collect
  for (const auto& f : files) {
    const std::string name = std::filesystem::path(f.path).filename().string();
    const auto reject = [&](const std::string& why) {
      summary.rejected.push_back(fmt::format("{}: {}", name, why));
    };
    const std::int64_t game_id = static_cast<std::int64_t>(f.tag);
    if (f.key != fmt::format("{}{}", kGameKeyPrefix, f.tag)) {
      reject(fmt::format("key \"{}\" does not name game {}", f.key, f.tag));
      continue;
    }
    if (!name.starts_with(f.key + ".")) {
      reject(fmt::format("the file name does not match its key \"{}\"", f.key));
      continue;
    }
    const auto it = rows.find(game_id);
    if (it == rows.end()) {
      reject(fmt::format("game id {} is not in the schedule ({} games)", game_id, rows.size()));
      continue;
    }
    const ScheduledGame& game = it->second.game;
    const bool ended = f.launch_error.empty() && !f.timed_out && f.term_signal == 0;
    const bool physics_exit = ended && f.exit_code == exec::kWorkerExitPhysics;
    if (!ended || (f.exit_code != 0 && !physics_exit)) {
      ++summary.unusable;  // a failed attempt: history, not a result
      continue;
    }
    GameResult result;
    try {
      const GameRecord rec = ParseGameRecord(f.record);
      const std::string mismatch = RecordMismatch(rec, game.left, game.right, game.seed,
                                                  info.config.half_seconds, info.config.profile);
      if (!mismatch.empty()) {
        reject(fmt::format("does not answer game {} of the schedule ({} vs {}, seed {}): {}",
                           game_id, game.left, game.right, game.seed, mismatch));
        continue;
      }
      result = FromRecord(game, rec, f.record, f.attempt, {});
    } catch (const core::Error& e) {
      if (!physics_exit) {
        ++summary.unusable;  // the campaign retried it as an infrastructure failure
        continue;
      }
      result = Failed(game, f.attempt, {}, f.record, f.wall_s);
      result.status = kStatusAborted;
      result.error = fmt::format("worker exited with the physics status {}", exec::kWorkerExitPhysics);
    }
    const auto& row = it->second;
    if ((row.result && row.result->status != kStatusFailed) || taken[game_id]) {
      ++summary.already;
      continue;
    }
    taken[game_id] = true;
    to_write.push_back(result);
  }
  store.WriteResults(to_write);
  summary.merged = static_cast<std::int64_t>(to_write.size());
  return summary;
}

}  // namespace league
