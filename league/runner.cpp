#include "league/runner.h"

#include <map>
#include <optional>

#include <fmt/format.h>

#include "core/error.h"
#include "core/progress.h"
#include "core/text.h"
#include "core/worker_pool.h"
#include "league/game_record.h"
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
    const std::vector<ScheduledGame> to_play = store_.ToPlay();
    const StoreCounts before = store_.Counts();
    core::ProgressPrinter progress(
        log_, core::Progress(static_cast<std::size_t>(before.scheduled),
                             static_cast<std::size_t>(before.scheduled) - to_play.size(),
                             core::ProgressPrinter::SteadyClock()()),
        core::ProgressPrinter::SteadyClock(), options_.progress_interval_s);
    progress_ = &progress;
    log_ << fmt::format("League \"{}\": {} games scheduled, {} to play, {} at once ({})\n",
                        info_.config.name, before.scheduled, to_play.size(),
                        core::WorkerPool(PoolConfig(1)).jobs(), store_.path());

    // A record that does not parse or answers another game is an infrastructure failure: the
    // pool's record_problem hook rejects it, so the pool retries it like a crash.
    std::map<std::uint64_t, const ScheduledGame*> by_tag;
    std::vector<core::WorkerJob> jobs;
    for (const auto& g : to_play) {
      core::WorkerJob job;
      job.argv = GameArgv(options_.worker, g, info_.config);
      job.deadline_s = options_.game_deadline_s;
      job.tag = static_cast<std::uint64_t>(g.game_id);
      by_tag[job.tag] = &g;
      jobs.push_back(std::move(job));
    }
    core::WorkerPoolConfig pool_config = PoolConfig(options_.max_attempts);
    pool_config.record_problem = [&](const core::WorkerJob& job, std::string_view record) {
      return RecordProblem(*by_tag.at(job.tag), record);
    };
    core::WorkerPool pool(pool_config);
    const core::PoolSummary ps = pool.Run(jobs, [&](const core::JobResult& jr) {
      const ScheduledGame& game = *by_tag.at(jr.tag);
      std::vector<std::string> failures;
      // A game failed in an earlier session starts afresh with its earlier attempts noted.
      if (const auto& row = rows_[row_index_.at(game.game_id)]; row.result)
        failures.push_back(fmt::format("earlier session: {}", row.result->error));
      failures.insert(failures.end(), jr.failures.begin(), jr.failures.end());
      switch (jr.status) {
        case core::JobStatus::kCancelled:
          ++summary_.cancelled;
          return;
        case core::JobStatus::kFailed:
          if (!jr.stderr_tail.empty())
            failures.push_back(fmt::format("stderr: {}", LastLine(jr.stderr_tail)));
          Store(Failed(game, jr.attempts, failures, jr.record, jr.wall_s));
          return;
        case core::JobStatus::kPhysicsFailure:
          if (!RecordProblem(game, jr.record).empty()) {
            // Exit status 3 without a usable record: still a physics failure, final.
            GameResult r = Failed(game, jr.attempts, failures, jr.record, jr.wall_s);
            r.status = kStatusAborted;
            r.error = fmt::format("worker exited with the physics status {}: {}",
                                  core::kWorkerExitPhysics, LastLine(jr.stderr_tail));
            Store(r);
            return;
          }
          break;
        case core::JobStatus::kOk:
          break;
      }
      Store(FromRecord(game, ParseGameRecord(jr.record), jr.record, jr.attempts, failures));
    });
    summary_.cancelled += ps.not_started;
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

  core::WorkerPoolConfig PoolConfig(int max_attempts) const {
    core::WorkerPoolConfig c;
    c.jobs = options_.jobs;
    c.default_deadline_s = options_.game_deadline_s;
    c.max_attempts = std::max(1, max_attempts);
    c.stop = options_.stop;
    return c;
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
  core::ProgressPrinter* progress_ = nullptr;
  RunSummary summary_;
  std::int64_t stored_ = 0;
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
  return Session(store, options, log).Run();
}

}  // namespace league
