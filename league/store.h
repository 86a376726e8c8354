#pragma once
// The league store (DESIGN 7): one SQLite file (WAL) per league, written only by the process
// running the league. Tables:
//   league    one row: name, the resolved config (canonical TOML) and its hash, the build that
//             created it, the creation time, the league seed
//   schedule  every game before play starts: game id, pairing, pair index, game in pair,
//             left, right, seed
//   result    at most one row per game (primary key = game id): status ok|aborted|failed,
//             score, agents' hashes, build, telemetry JSON, wall/simulated time, attempts,
//             error, the record as printed
// Each result is written in its own transaction as it arrives, so a SIGKILL at any moment loses
// at most the games in flight; the primary key rules out duplicates. A `failed` row
// (infrastructure failures on every attempt) is replaced when a resume plays the game again.
//   slurm_task (schema 2) every array task the Slurm back-end submitted: job id ("4711_3"),
//             game id, attempt, submission time; a resume waits for those of games without a
//             result instead of submitting them again. Stores of schema 1 are upgraded on open.
//   sprt (schema 3) the sequential test of each pairing of a league with [sprt] (league/sprt.h)

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/sqlite.h"
#include "league/config.h"
#include "league/schedule.h"

namespace league {

inline constexpr const char* kStatusOk = "ok";
inline constexpr const char* kStatusAborted = "aborted";  ///< physics failure: final
inline constexpr const char* kStatusFailed = "failed";    ///< infrastructure, after retries

struct GameResult {
  std::int64_t game_id = 0;
  std::string status;                  ///< kStatusOk, kStatusAborted or kStatusFailed
  std::optional<int> score_left;
  std::optional<int> score_right;
  std::string left_hash;               ///< agent hashes as the worker reported them
  std::string right_hash;
  std::string left_set_hashes = "{}";  ///< JSON objects
  std::string right_set_hashes = "{}";
  std::string build;                   ///< the worker's build string
  std::string telemetry = "{}";        ///< JSON object
  double wall_s = 0.0;
  double simulated_s = 0.0;
  double real_time_factor = 0.0;
  int attempts = 0;
  std::string error;                   ///< physics error, or the infrastructure failures
  std::string record;                  ///< the worker's stdout as printed (empty if none)
  std::string finished_utc;            ///< "2026-12-13T10:02:03Z"
};

/// A scheduled game with its result, if any.
struct GameRow {
  ScheduledGame game;
  std::optional<GameResult> result;
  bool ok() const { return result && result->status == kStatusOk; }
};

struct LeagueInfo {
  LeagueConfig config;
  std::string config_toml;
  std::string config_hash;
  std::string build;
  std::string created_utc;
};

struct StoreCounts {
  std::int64_t scheduled = 0;
  std::int64_t ok = 0;
  std::int64_t aborted = 0;
  std::int64_t failed = 0;
  std::int64_t missing() const { return scheduled - ok - aborted - failed; }
  std::int64_t finished() const { return ok + aborted; }
};

/// A game's attempt submitted to Slurm.
struct SlurmTaskRow {
  std::string job_id;
  std::int64_t game_id = 0;
  int attempt = 1;
  std::string submitted_utc;
};

class LeagueStore {
 public:
  /// Creates the store with the league row and its whole schedule, in one transaction. A file
  /// that already holds a league is an error pointing at `league resume`.
  static LeagueStore Create(const std::string& path, const LeagueConfig& config,
                            const std::string& build);
  /// Opens an existing store (an error names the path if it holds no league).
  static LeagueStore Open(const std::string& path, bool read_only);

  LeagueInfo Info();
  std::vector<ScheduledGame> Schedule();
  std::vector<GameRow> Games();
  /// Games still to play: no result, or a `failed` one.
  std::vector<ScheduledGame> ToPlay();
  StoreCounts Counts();
  /// Writes one result in its own transaction (replacing a `failed` row, never another).
  void WriteResult(const GameResult& result);
  /// Writes many results in one transaction (all or none).
  void WriteResults(const std::vector<GameResult>& results);

  /// Slurm tasks: record submissions; those of games still without a result; forget the tasks
  /// of a game (cancelled) that has no result.
  void AddSlurmTasks(const std::vector<SlurmTaskRow>& tasks);
  std::vector<SlurmTaskRow> OpenSlurmTasks();
  void DropSlurmTasks(std::int64_t game_id);
  bool HasSlurmTable();

  const std::string& path() const { return db_.path(); }
  core::Database& database() { return db_; }

 private:
  explicit LeagueStore(core::Database db) : db_(std::move(db)) {}
  void InsertResult(const GameResult& result);  ///< inside the caller's transaction
  core::Database db_;
};

/// "2026-12-13T10:02:03Z" for now.
std::string UtcNow();

}  // namespace league
