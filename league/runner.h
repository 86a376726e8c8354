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

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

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
};

struct RunSummary {
  std::int64_t ok = 0;       ///< stored in this session
  std::int64_t aborted = 0;
  std::int64_t failed = 0;
  std::int64_t cancelled = 0;  ///< in flight or not started when the stop flag was set
  bool interrupted = false;
  StoreCounts counts;        ///< the whole store afterwards
};

/// The worker command line for one game.
std::vector<std::string> GameArgv(const std::string& worker, const ScheduledGame& game,
                                  const LeagueConfig& config);

/// Plays every game the store still lacks (none, failed), logging progress to `log`.
RunSummary RunLeague(LeagueStore& store, const RunOptions& options, std::ostream& log);


}  // namespace league
