#pragma once
// Plays a league's missing games on the worker pool (DESIGN 6.5, 7): each game is a worker
// process (`WORKER game --left A --right B --seed S --half-seconds H --profile P`) that prints
// one record; N run at once, each under the pool's deadline. Every result is stored in its own
// transaction as it arrives. Failures:
//   physics          the record says "aborted" (or the worker exits 3): stored as aborted, final
//   infrastructure   crash, hang, kill, no record, a record that is not valid JSON of a known
//                    version or does not answer the game asked: retried, then stored as failed
// A set stop flag (Ctrl-C) kills the games in flight, stores nothing for them, and returns;
// everything finished before is already stored, and `league resume` plays the rest.
//
// Back-ends (exec/backend.h): `local` (the worker pool, `jobs` at once) or `slurm`: the games
// still to play go to the cluster as one array job, one task per game, each running the same
// worker command and leaving its record as a result file RESULTS/game-ID.JOBID_TASK.json; this
// process merges each into the store as it appears (the store keeps one writer). The submitted
// task ids are stored (slurm_task), so a resume after this process died waits for the games
// still queued or running and takes the finished ones from their files without playing them
// again. A stop flag cancels the league's tasks (scancel). CollectResults merges result files
// by hand (`league collect`).

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "exec/backend.h"
#include "league/store.h"

namespace league {

struct RunOptions {
  std::string worker;              ///< executable that serves `game` (this holowalk by default)
  int jobs = 0;                    ///< concurrent games; 0: number of hardware threads
  double game_deadline_s = 3600.0; ///< per attempt
  int max_attempts = 3;            ///< attempts in all for infrastructure failures
  int standings_every = 10;        ///< print the standings line every this many games (0: never)
  double progress_interval_s = 10.0;
  const std::atomic<bool>* stop = nullptr;
  exec::BackendOptions backend;    ///< local or Slurm, and the Slurm settings
};

/// Prefix of the result-file keys of a league's games ("game-12").
inline constexpr const char* kGameKeyPrefix = "game-";

struct RunSummary {
  std::int64_t ok = 0;       ///< stored in this session
  std::int64_t aborted = 0;
  std::int64_t failed = 0;
  std::int64_t cancelled = 0;  ///< in flight or not started when the stop flag was set
  std::int64_t skipped = 0;    ///< not started: their pairing's sequential test had finished
  bool interrupted = false;
  StoreCounts counts;        ///< the whole store afterwards
};

/// The worker command line for one game.
std::vector<std::string> GameArgv(const std::string& worker, const ScheduledGame& game,
                                  const LeagueConfig& config);

/// Plays every game the store still lacks (none, failed), logging progress to `log`.
RunSummary RunLeague(LeagueStore& store, const RunOptions& options, std::ostream& log);

struct CollectSummary {
  std::int64_t merged = 0;      ///< new results written to the store
  std::int64_t already = 0;     ///< files of games that already had a final result
  std::int64_t unusable = 0;    ///< failed attempts (crash, timeout, no record): not merged
  std::vector<std::string> rejected;  ///< files that do not answer the schedule, with why
};

/// Merges the result files in `results_dir` into the store in one transaction: each valid
/// record of a game without a final result becomes its result; a file whose game id is not in
/// the schedule, or whose record's seed, agents or settings differ from the scheduled game's,
/// is rejected and reported. Idempotent: collecting twice merges nothing the second time.
CollectSummary CollectResults(LeagueStore& store, const std::string& results_dir);


}  // namespace league
