#include "league/speed_store.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "core/error.h"
#include "exec/progress.h"
#include "core/random.h"
#include "core/text.h"
#include "league/store.h"

namespace league {
namespace {

// The speed schema's own versions (see the header: user_version belongs to the league and
// learning stores that may share the file).
constexpr const char* kSpeedSchemaV1 = R"sql(
CREATE TABLE speed_campaign (
  id INTEGER PRIMARY KEY,
  walk TEXT NOT NULL,
  walk_kind TEXT NOT NULL CHECK (walk_kind IN ('set', 'agent')),
  walk_hash TEXT NOT NULL,
  walk_source TEXT NOT NULL,
  switching TEXT NOT NULL,
  profile TEXT NOT NULL,
  seed INTEGER NOT NULL,
  seconds REAL NOT NULL,
  stand_seconds REAL NOT NULL,
  build TEXT NOT NULL,
  created_utc TEXT NOT NULL,
  UNIQUE (walk, profile)
);
CREATE TABLE speed_trial (
  id INTEGER PRIMARY KEY,
  campaign_id INTEGER NOT NULL REFERENCES speed_campaign (id),
  direction TEXT NOT NULL,
  direction_deg REAL NOT NULL,
  turn INTEGER NOT NULL CHECK (turn IN (0, 1)),
  trial_index INTEGER NOT NULL CHECK (trial_index >= 0),
  seed INTEGER NOT NULL,
  set_name TEXT NOT NULL,
  set_hash TEXT NOT NULL,
  UNIQUE (campaign_id, direction, trial_index)
);
CREATE TABLE speed_result (
  trial_id INTEGER PRIMARY KEY REFERENCES speed_trial (id),
  status TEXT NOT NULL CHECK (status IN ('ok', 'aborted')),
  build TEXT NOT NULL,
  distance_m REAL,
  drift_m REAL,
  speed_m_s REAL,
  turned_deg REAL,
  turn_rate_deg_s REAL,
  falls INTEGER NOT NULL,
  time_fallen_s REAL,
  fell INTEGER NOT NULL CHECK (fell IN (0, 1)),
  error TEXT NOT NULL,
  simulated_s REAL,
  wall_s REAL,
  finished_utc TEXT NOT NULL
);
CREATE VIEW speed_rows AS
SELECT c.walk, c.walk_kind, c.walk_hash, t.set_name, t.set_hash, r.build, c.profile,
       c.seed AS campaign_seed, t.seed AS trial_seed, t.direction, t.direction_deg, t.turn,
       t.trial_index, c.seconds, r.distance_m, r.speed_m_s, r.drift_m, r.turn_rate_deg_s,
       r.fell, r.falls, COALESCE(r.status, 'pending') AS status, r.wall_s
FROM speed_trial t JOIN speed_campaign c ON c.id = t.campaign_id
LEFT JOIN speed_result r ON r.trial_id = t.id;
)sql";

struct SpeedMigration {
  int version;
  const char* sql;
};
constexpr SpeedMigration kSpeedMigrations[] = {{1, kSpeedSchemaV1}};
constexpr int kSpeedSchemaVersion = 1;

bool HasTable(core::Database& db, const char* name) {
  return db.QueryInt64("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?", name)
             .value_or(0) > 0;
}

int SpeedSchemaVersion(core::Database& db) {
  if (!HasTable(db, "speed_schema")) return 0;
  return static_cast<int>(
      db.QueryInt64("SELECT version FROM speed_schema WHERE id = 1").value_or(0));
}

void MigrateSpeedSchema(core::Database& db) {
  const int version = SpeedSchemaVersion(db);
  if (version > kSpeedSchemaVersion) {
    throw core::RuntimeError(
        "`{}` has speed schema version {}; this holowalk reads up to {}: use a "
        "newer holowalk",
        db.path(), version, kSpeedSchemaVersion);
  }
  for (const auto& m : kSpeedMigrations) {
    if (m.version <= version) continue;
    core::Transaction tx(db);
    db.Execute(
        "CREATE TABLE IF NOT EXISTS speed_schema (id INTEGER PRIMARY KEY CHECK (id = 1), "
        "version INTEGER NOT NULL)");
    db.Execute(m.sql);
    db.Run(
        "INSERT INTO speed_schema (id, version) VALUES (1, ?) ON CONFLICT (id) DO UPDATE SET "
        "version = excluded.version",
        m.version);
    tx.Commit();
  }
}

// What the file holds instead of speeds, for error messages.
std::string WhatItHolds(core::Database& db) {
  std::vector<std::string> found;
  if (HasTable(db, "league")) found.push_back("a league (read it with `holowalk report cross`)");
  if (HasTable(db, "learn_run"))
    found.push_back("a learning run (read it with `holowalk report learning`)");
  if (HasTable(db, "speed_campaign")) found.push_back("speed tables without any campaign");
  if (found.empty()) return "no holowalk tables";
  return core::Join(found, " and ");
}

double OptionalDouble(const core::Statement& q, int column) {
  return q.ColumnOptional<double>(column).value_or(std::numeric_limits<double>::quiet_NaN());
}

std::optional<double> Stored(double value) {
  return std::isnan(value) ? std::nullopt : std::optional<double>(value);
}

constexpr const char* kCampaignColumns =
    "id, walk, walk_kind, walk_hash, walk_source, switching, profile, seed, seconds, "
    "stand_seconds, build, created_utc";

SpeedCampaign ReadCampaign(const core::Statement& q) {
  SpeedCampaign c;
  c.id = q.ColumnInt64(0);
  c.config.walk = q.ColumnText(1);
  c.config.walk_kind = q.ColumnText(2);
  c.config.walk_hash = q.ColumnText(3);
  c.config.walk_source = q.ColumnText(4);
  c.config.switching = q.ColumnText(5);
  c.config.profile = q.ColumnText(6);
  c.config.seed = q.ColumnUint64(7);
  c.config.seconds = q.ColumnDouble(8);
  c.config.stand_seconds = q.ColumnDouble(9);
  c.build = q.ColumnText(10);
  c.created_utc = q.ColumnText(11);
  return c;
}

constexpr const char* kTrialColumns =
    "t.id, t.campaign_id, t.direction, t.direction_deg, t.turn, t.trial_index, t.seed, "
    "t.set_name, t.set_hash";

SpeedTrial ReadTrial(const core::Statement& q) {
  SpeedTrial t;
  t.id = q.ColumnInt64(0);
  t.campaign_id = q.ColumnInt64(1);
  t.plan.direction = q.ColumnText(2);
  t.plan.direction_deg = q.ColumnDouble(3);
  t.plan.turn = q.ColumnInt64(4) != 0;
  t.plan.trial_index = static_cast<int>(q.ColumnInt64(5));
  t.plan.seed = q.ColumnUint64(6);
  t.plan.set_name = q.ColumnText(7);
  t.plan.set_hash = q.ColumnText(8);
  return t;
}

constexpr const char* kResultColumns =
    "r.status, r.build, r.distance_m, r.drift_m, r.speed_m_s, r.turned_deg, r.turn_rate_deg_s, "
    "r.falls, r.time_fallen_s, r.error, r.simulated_s, r.wall_s, r.finished_utc";

// Reads the result columns starting at `c`; the trial's seed and direction come from its plan.
SpeedTrialRecord ReadRecord(const core::Statement& q, int c, const SpeedTrialPlan& plan) {
  SpeedTrialRecord r;
  r.status = q.ColumnText(c);
  r.build = q.ColumnText(c + 1);
  r.result.seed = plan.seed;
  r.result.direction_deg = plan.direction_deg;
  r.result.distance_m = OptionalDouble(q, c + 2);
  r.result.drift_m = OptionalDouble(q, c + 3);
  r.result.speed_m_s = OptionalDouble(q, c + 4);
  r.result.turned_deg = OptionalDouble(q, c + 5);
  r.result.turn_rate_deg_s = OptionalDouble(q, c + 6);
  r.result.falls = static_cast<int>(q.ColumnInt64(c + 7));
  r.result.time_fallen_s = OptionalDouble(q, c + 8);
  r.result.error = q.ColumnText(c + 9);
  r.result.physics_failure = r.status == kSpeedStatusAborted;
  r.result.simulated_s = OptionalDouble(q, c + 10);
  r.result.wall_s = OptionalDouble(q, c + 11);
  r.finished_utc = q.ColumnText(c + 12);
  return r;
}

std::string CampaignLabel(const SpeedCampaignConfig& c) {
  return fmt::format("walk `{}` ({} profile)", c.walk, c.profile);
}

}  // namespace

std::uint64_t SpeedTrialSeed(std::uint64_t campaign_seed, int trial_index) {
  return core::DeriveSeed(campaign_seed, static_cast<std::uint64_t>(trial_index));
}

bool HoldsSpeedCampaign(core::Database& db) {
  return HasTable(db, "speed_campaign") &&
         db.QueryInt64("SELECT COUNT(*) FROM speed_campaign").value_or(0) > 0;
}

SpeedStore SpeedStore::OpenForWriting(const std::string& path) {
  core::Database db(path);
  MigrateSpeedSchema(db);
  return SpeedStore(std::move(db));
}

SpeedStore SpeedStore::OpenForReading(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    throw core::UsageError(
        "--db `{}`: no such file; `report speeds` reads a store written by `holowalk speed "
        "--walk W --db {}`",
        path, path);
  }
  core::DatabaseOptions options;
  options.read_only = true;
  options.create = false;
  core::Database db(path, options);
  if (!HoldsSpeedCampaign(db)) {
    throw core::UsageError(
        "--db `{}` holds no speed campaign ({}); `report speeds` reads a store written by "
        "`holowalk speed --walk W --db {}`",
        path, WhatItHolds(db), path);
  }
  const int version = SpeedSchemaVersion(db);
  if (version > kSpeedSchemaVersion) {
    throw core::RuntimeError(
        "`{}` has speed schema version {}; this holowalk reads up to {}: use a "
        "newer holowalk",
        path, version, kSpeedSchemaVersion);
  }
  return SpeedStore(std::move(db));
}

SpeedCampaign SpeedStore::FindOrCreateCampaign(const SpeedCampaignConfig& config,
                                               const std::string& build) {
  {
    auto q = db_.Prepare(fmt::format("SELECT {} FROM speed_campaign WHERE walk = ? AND profile = ?",
                                     kCampaignColumns));
    q.BindAll(config.walk, config.profile);
    if (q.Step()) {
      const SpeedCampaign stored = ReadCampaign(q);
      const SpeedCampaignConfig& s = stored.config;
      std::vector<std::string> differ;
      if (s.walk_kind != config.walk_kind || s.walk_hash != config.walk_hash) {
        differ.push_back(fmt::format(
            "--walk `{}` is {} `{}` with hash {}, but the campaign was played with {} `{}` of "
            "hash {} (from `{}`): the walk changed since",
            config.walk_source, config.walk_kind, config.walk, config.walk_hash, s.walk_kind,
            s.walk, s.walk_hash, s.walk_source));
      }
      if (s.seed != config.seed)
        differ.push_back(
            fmt::format("--seed {} differs from the stored seed {}", config.seed, s.seed));
      if (s.seconds != config.seconds) {
        differ.push_back(
            fmt::format("--seconds {:g} differs from the stored {:g}", config.seconds, s.seconds));
      }
      if (s.stand_seconds != config.stand_seconds) {
        differ.push_back(fmt::format("--stand-seconds {:g} differs from the stored {:g}",
                                     config.stand_seconds, s.stand_seconds));
      }
      if (!differ.empty()) {
        throw core::UsageError(
            "`{}` already holds a speed campaign for {} with other settings: {}. A campaign "
            "(one Table 2 row) keeps the settings it was created with, so its trials are "
            "comparable: rerun with the stored values to resume or extend it, or give another "
            "--db",
            db_.path(), CampaignLabel(config), core::Join(differ, "; "));
      }
      return stored;
    }
  }
  core::Transaction tx(db_);
  db_.Run(
      "INSERT INTO speed_campaign (walk, walk_kind, walk_hash, walk_source, switching, "
      "profile, seed, seconds, stand_seconds, build, created_utc) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
      config.walk, config.walk_kind, config.walk_hash, config.walk_source, config.switching,
      config.profile, config.seed, config.seconds, config.stand_seconds, build, UtcNow());
  SpeedCampaign created;
  created.id = db_.LastInsertRowId();
  tx.Commit();
  auto q = db_.Prepare(fmt::format("SELECT {} FROM speed_campaign WHERE id = ?", kCampaignColumns));
  q.Bind(1, created.id);
  HOLOWALK_CHECK(q.Step(), "speed campaign {} just created", created.id);
  return ReadCampaign(q);
}

int SpeedStore::MigrateHashes(const std::string& walk, const HashMigration& migrate) {
  int changed = 0;
  core::Transaction tx(db_);
  std::vector<std::pair<std::int64_t, std::string>> campaigns, trials;  // id, new hash
  {
    auto q = db_.Prepare("SELECT id, walk_hash FROM speed_campaign WHERE walk = ?");
    q.BindAll(walk);
    while (q.Step()) campaigns.emplace_back(q.ColumnInt64(0), q.ColumnText(1));
    auto t = db_.Prepare(
        "SELECT t.id, t.set_name, t.set_hash FROM speed_trial t JOIN speed_campaign c ON c.id = "
        "t.campaign_id WHERE c.walk = ?");
    t.BindAll(walk);
    while (t.Step()) {
      const std::string migrated = migrate("set", t.ColumnText(1), t.ColumnText(2));
      if (migrated != t.ColumnText(2)) trials.emplace_back(t.ColumnInt64(0), migrated);
    }
  }
  for (const auto& [id, recorded] : campaigns) {
    const std::string migrated = migrate("walk", walk, recorded);
    if (migrated == recorded) continue;
    db_.Run("UPDATE speed_campaign SET walk_hash = ? WHERE id = ?", migrated, id);
    ++changed;
  }
  for (const auto& [id, migrated] : trials) {
    db_.Run("UPDATE speed_trial SET set_hash = ? WHERE id = ?", migrated, id);
    ++changed;
  }
  tx.Commit();
  return changed;
}

std::vector<SpeedTrial> SpeedStore::PlanTrials(std::int64_t campaign_id,
                                               const std::vector<SpeedTrialPlan>& plan) {
  std::vector<SpeedTrial> out;
  core::Transaction tx(db_);
  auto find = db_.Prepare(
      fmt::format("SELECT {} FROM speed_trial t WHERE t.campaign_id = ? AND t.direction = ? AND "
                  "t.trial_index = ?",
                  kTrialColumns));
  auto insert = db_.Prepare(
      "INSERT INTO speed_trial (campaign_id, direction, direction_deg, turn, trial_index, seed, "
      "set_name, set_hash) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  for (const auto& p : plan) {
    find.BindAll(campaign_id, p.direction, p.trial_index);
    if (find.Step()) {
      SpeedTrial stored = ReadTrial(find);
      if (!(stored.plan == p)) {
        throw core::RuntimeError(
            "`{}`: stored trial {} of direction {} ({:g} deg, seed {}, set `{}` {}) disagrees "
            "with the plan ({:g} deg, seed {}, set `{}` {}); the store was changed by hand or by "
            "another holowalk",
            db_.path(), p.trial_index, p.direction, stored.plan.direction_deg, stored.plan.seed,
            stored.plan.set_name, stored.plan.set_hash, p.direction_deg, p.seed, p.set_name,
            p.set_hash);
      }
      out.push_back(std::move(stored));
    } else {
      insert.BindAll(campaign_id, p.direction, p.direction_deg, p.turn ? 1 : 0, p.trial_index,
                     p.seed, p.set_name, p.set_hash);
      insert.Run();
      insert.Reset();
      out.push_back(SpeedTrial{db_.LastInsertRowId(), campaign_id, p});
    }
    find.Reset();
  }
  tx.Commit();
  return out;
}

std::vector<SpeedCampaign> SpeedStore::Campaigns() {
  auto q = db_.Prepare(fmt::format("SELECT {} FROM speed_campaign ORDER BY id", kCampaignColumns));
  std::vector<SpeedCampaign> out;
  while (q.Step()) out.push_back(ReadCampaign(q));
  return out;
}

std::vector<SpeedTrialRow> SpeedStore::Trials(std::int64_t campaign_id) {
  auto q = db_.Prepare(fmt::format(
      "SELECT {}, r.trial_id IS NOT NULL, {} FROM speed_trial t LEFT JOIN speed_result r ON "
      "r.trial_id = t.id WHERE t.campaign_id = ? ORDER BY t.id",
      kTrialColumns, kResultColumns));
  q.Bind(1, campaign_id);
  std::vector<SpeedTrialRow> out;
  while (q.Step()) {
    SpeedTrialRow row;
    row.trial = ReadTrial(q);
    if (q.ColumnInt64(9) != 0) row.record = ReadRecord(q, 10, row.trial.plan);
    out.push_back(std::move(row));
  }
  return out;
}

std::optional<SpeedTrialRecord> SpeedStore::Result(std::int64_t trial_id) {
  auto q = db_.Prepare(fmt::format(
      "SELECT {}, {} FROM speed_trial t JOIN speed_result r ON r.trial_id = t.id WHERE t.id = ?",
      kTrialColumns, kResultColumns));
  q.Bind(1, trial_id);
  if (!q.Step()) return std::nullopt;
  const SpeedTrial trial = ReadTrial(q);
  return ReadRecord(q, 9, trial.plan);
}

void SpeedStore::WriteResult(std::int64_t trial_id, const SpeedTrialRecord& record) {
  HOLOWALK_CHECK(record.status == kSpeedStatusOk || record.status == kSpeedStatusAborted,
                 "speed result status `{}`", record.status);
  const auto& r = record.result;
  core::Transaction tx(db_);
  if (db_.QueryInt64("SELECT COUNT(*) FROM speed_result WHERE trial_id = ?", trial_id).value_or(0) >
      0) {
    throw core::RuntimeError("`{}`: speed trial {} already has a result; not overwritten",
                             db_.path(), trial_id);
  }
  db_.Run(
      "INSERT INTO speed_result (trial_id, status, build, distance_m, drift_m, speed_m_s, "
      "turned_deg, turn_rate_deg_s, falls, time_fallen_s, fell, error, simulated_s, wall_s, "
      "finished_utc) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
      trial_id, record.status, record.build, Stored(r.distance_m), Stored(r.drift_m),
      Stored(r.speed_m_s), Stored(r.turned_deg), Stored(r.turn_rate_deg_s), r.falls,
      Stored(r.time_fallen_s), r.fell() ? 1 : 0, r.error, Stored(r.simulated_s), Stored(r.wall_s),
      record.finished_utc.empty() ? UtcNow() : record.finished_utc);
  tx.Commit();
}

SpeedPlaySummary PlayMissingSpeedTrials(SpeedStore& store, const std::vector<SpeedTrial>& trials,
                                        const SpeedTrialRunner& run,
                                        const SpeedPlayOptions& options, std::ostream& log) {
  SpeedPlaySummary summary;
  std::vector<const SpeedTrial*> todo;
  std::set<std::int64_t> seen;  // a direction given twice plans the same trials twice
  for (const auto& t : trials) {
    if (!seen.insert(t.id).second) continue;
    ++summary.planned;
    if (store.Result(t.id)) {
      ++summary.already_done;
    } else {
      todo.push_back(&t);
    }
  }
  exec::ProgressConfig progress_config;
  progress_config.unit = "trials";
  const auto clock = exec::ProgressPrinter::SteadyClock();
  exec::ProgressPrinter progress(
      log, exec::Progress(summary.planned, summary.already_done, clock(), progress_config), clock,
      options.progress_interval_s);
  for (const SpeedTrial* t : todo) {
    if (options.stop && options.stop->load()) {
      summary.interrupted = true;
      break;
    }
    SpeedTrialRecord record;
    record.result = run(*t);
    record.status = record.result.physics_failure ? kSpeedStatusAborted : kSpeedStatusOk;
    record.build = options.build;
    store.WriteResult(t->id, record);
    ++summary.played;
    progress.Add();
  }
  return summary;
}

}  // namespace league
