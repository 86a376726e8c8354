#pragma once
// Directional-speed campaigns in a store (DESIGN 6.2, 7; the paper's Table 2): `holowalk speed
// ... --db FILE` stores every trial as a row, planned before play, so running the same command
// again plays only the trials still missing, and a Ctrl-C (or a SIGKILL) loses nothing that was
// finished: each result is written in its own transaction as soon as its trial ends.
//
// A campaign is one Table 2 row: one walk (a parameter set or an agent, by its resolved name) on
// one physics profile. Its settings (the walk's content hash, --seed, --seconds,
// --stand-seconds) are fixed when it is created; a later command for the same walk and profile
// with other settings is refused with an error that names the flag, its value and the stored
// one (rerun with the stored value, or use another --db). Directions and trials may be added
// later: --trials N plans trial indices 0..N-1 of each requested direction, keeping any already
// planned. Several walks share one store, one campaign each.
//
// Tables (they may share a file with a league or a learning store, which own PRAGMA
// user_version; so the speed schema keeps its version in its own table speed_schema):
//   speed_campaign  walk, walk_kind (set|agent), walk_hash, walk_source (--walk as given),
//                   switching (an agent's rule; empty for a set), profile, seed, seconds,
//                   stand_seconds, build (the one that created it), created_utc;
//                   UNIQUE (walk, profile)
//   speed_trial     the plan: campaign, direction (name), direction_deg, turn, trial_index,
//                   seed (the trial's: DeriveSeed(campaign seed, trial_index)), set_name and
//                   set_hash (the parameter set that walks; an agent's rule picks it);
//                   UNIQUE (campaign, direction, trial_index)
//   speed_result    at most one row per trial: status ok|aborted (aborted = a physics failure
//                   ended it: final, reported apart), build, every field of
//                   protocols::SpeedTrialResult, finished_utc
//   speed_rows      a view with one row per trial as a user reads it: walk, hashes, build,
//                   profile, seeds, direction, trial index, seconds, distance, speed, drift,
//                   fell, status (pending when not played), wall_s

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/sqlite.h"
#include "protocols/speed_run.h"

namespace league {

inline constexpr const char* kSpeedStatusOk = "ok";
inline constexpr const char* kSpeedStatusAborted = "aborted";  ///< physics failure: final

/// What identifies a campaign (walk, profile) and the settings fixed at its creation.
struct SpeedCampaignConfig {
  std::string walk;         ///< resolved name: the set's meta.name or the agent's name
  std::string walk_kind;    ///< "set" or "agent"
  std::string walk_hash;    ///< the set's content hash or the agent's hash
  std::string walk_source;  ///< --walk as given (a name or a path)
  std::string switching;  ///< an agent's switching rule ("single", "sprint", "final"); "" for a set
  std::string profile;    ///< "fast" or "faithful"
  std::uint64_t seed = 1;
  double seconds = 10.0;
  double stand_seconds = 1.0;
};

struct SpeedCampaign {
  std::int64_t id = 0;
  SpeedCampaignConfig config;
  std::string build;
  std::string created_utc;
};

/// One planned trial.
struct SpeedTrialPlan {
  std::string direction;  ///< "forward", "backward", "left", "right", "30 deg", or "turn"
  double direction_deg = 0.0;
  bool turn = false;
  int trial_index = 0;
  std::uint64_t seed = 0;  ///< the trial's own seed
  std::string set_name;    ///< the parameter set that walks
  std::string set_hash;
  bool operator==(const SpeedTrialPlan&) const = default;
};

struct SpeedTrial {
  std::int64_t id = 0;
  std::int64_t campaign_id = 0;
  SpeedTrialPlan plan;
};

struct SpeedTrialRecord {
  std::string status;  ///< kSpeedStatusOk or kSpeedStatusAborted
  std::string build;
  protocols::SpeedTrialResult result;
  std::string finished_utc;
};

struct SpeedTrialRow {
  SpeedTrial trial;
  std::optional<SpeedTrialRecord> record;
};

/// The trial seed of trial `trial_index` of a campaign seeded `campaign_seed`: trial t of every
/// direction shares it, so the directions see the same start poses (as `holowalk speed` always
/// did).
std::uint64_t SpeedTrialSeed(std::uint64_t campaign_seed, int trial_index);

class SpeedStore {
 public:
  /// Opens the file for `speed --db`, creating it (and the speed tables) if needed.
  static SpeedStore OpenForWriting(const std::string& path);
  /// Opens for reports; the file must exist and hold at least one speed campaign (a usage error
  /// names the file and says what it holds instead).
  static SpeedStore OpenForReading(const std::string& path);

  /// The campaign of (config.walk, config.profile): created if absent; a stored one whose
  /// settings differ is refused (core::UsageError naming the flag, the value and the stored one).
  SpeedCampaign FindOrCreateCampaign(const SpeedCampaignConfig& config, const std::string& build);
  /// Stores the trials of `plan` that are not planned yet (one transaction, before any play) and
  /// returns every trial of `plan` with its id, in plan order. A stored trial that disagrees with
  /// the plan (seed, set) is an error.
  std::vector<SpeedTrial> PlanTrials(std::int64_t campaign_id,
                                     const std::vector<SpeedTrialPlan>& plan);

  /// Maps a stored hash to the one it stands for now: (kind "walk" or "set", the walk's or the
  /// set's name, the recorded hash) -> hash (the recorded one when it does not migrate).
  using HashMigration =
      std::function<std::string(std::string_view kind, const std::string& name, const std::string& recorded)>;
  /// Rewrites the hashes stored for `walk`'s campaigns and their trials through `migrate` (one
  /// transaction; params/content_hash.h says why); returns how many it changed.
  int MigrateHashes(const std::string& walk, const HashMigration& migrate);

  std::vector<SpeedCampaign> Campaigns();
  /// Every planned trial of a campaign with its result, if any, by direction then trial index.
  std::vector<SpeedTrialRow> Trials(std::int64_t campaign_id);
  /// The stored result of one trial.
  std::optional<SpeedTrialRecord> Result(std::int64_t trial_id);
  /// Writes one result in its own transaction; a trial that has one already is an error.
  void WriteResult(std::int64_t trial_id, const SpeedTrialRecord& record);

  const std::string& path() const { return db_.path(); }
  core::Database& database() { return db_; }

 private:
  explicit SpeedStore(core::Database db) : db_(std::move(db)) {}
  core::Database db_;
};

/// True if the file has the speed tables with at least one campaign (used to tell stores apart).
bool HoldsSpeedCampaign(core::Database& db);

/// Plays one trial (the real one is protocols::RunSpeedTrial with the trial's set and seed).
using SpeedTrialRunner = std::function<protocols::SpeedTrialResult(const SpeedTrial&)>;

struct SpeedPlayOptions {
  std::string build;                        ///< written with every result
  const std::atomic<bool>* stop = nullptr;  ///< checked between trials
  double progress_interval_s = 5.0;
};

struct SpeedPlaySummary {
  std::size_t planned = 0;       ///< trials of this command's plan
  std::size_t already_done = 0;  ///< of them, stored before this session
  std::size_t played = 0;        ///< played and stored in this session
  bool interrupted = false;      ///< the stop flag ended the session early
};

/// Plays the trials of `trials` that have no result yet, in order, writing each result as it
/// ends; a progress line with an ETA goes to `log` (exec::ProgressPrinter, unit "trials").
SpeedPlaySummary PlayMissingSpeedTrials(SpeedStore& store, const std::vector<SpeedTrial>& trials,
                                        const SpeedTrialRunner& run,
                                        const SpeedPlayOptions& options, std::ostream& log);

}  // namespace league
