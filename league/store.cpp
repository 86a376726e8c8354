#include "league/store.h"

#include <ctime>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "core/hash.h"

namespace league {
namespace {

constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE league (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL,
  config_toml TEXT NOT NULL,
  config_hash TEXT NOT NULL,
  seed INTEGER NOT NULL,
  build TEXT NOT NULL,
  created_utc TEXT NOT NULL
);
CREATE TABLE schedule (
  game_id INTEGER PRIMARY KEY,
  pairing INTEGER NOT NULL,
  pair_index INTEGER NOT NULL,
  game_in_pair INTEGER NOT NULL CHECK (game_in_pair IN (0, 1)),
  left_agent TEXT NOT NULL,
  right_agent TEXT NOT NULL,
  seed INTEGER NOT NULL,
  UNIQUE (pairing, pair_index, game_in_pair)
);
CREATE TABLE result (
  game_id INTEGER PRIMARY KEY REFERENCES schedule (game_id),
  status TEXT NOT NULL CHECK (status IN ('ok', 'aborted', 'failed')),
  score_left INTEGER,
  score_right INTEGER,
  left_hash TEXT NOT NULL,
  right_hash TEXT NOT NULL,
  left_set_hashes TEXT NOT NULL,
  right_set_hashes TEXT NOT NULL,
  build TEXT NOT NULL,
  telemetry TEXT NOT NULL,
  wall_s REAL NOT NULL,
  simulated_s REAL NOT NULL,
  real_time_factor REAL NOT NULL,
  attempts INTEGER NOT NULL,
  error TEXT NOT NULL,
  record TEXT NOT NULL,
  finished_utc TEXT NOT NULL
);
)sql";

// Version 2: the Slurm back-end's submitted tasks (one row per array task, i.e. per attempt),
// so a resume finds the games still queued or running on the cluster.
constexpr const char* kSchemaV2 = R"sql(
CREATE TABLE slurm_task (
  job_id TEXT PRIMARY KEY,
  game_id INTEGER NOT NULL REFERENCES schedule (game_id),
  attempt INTEGER NOT NULL,
  submitted_utc TEXT NOT NULL
);
CREATE INDEX slurm_task_game ON slurm_task (game_id);
)sql";

// Version 3: the sequential test of each pairing of a league with [sprt] (league/sprt.h), as of
// its last counted pair: kept current as results arrive, so `league status` and reports show a
// decision without recomputing it, and a resume checks its recomputation against it.
constexpr const char* kSchemaV3 = R"sql(
CREATE TABLE sprt (
  pairing INTEGER PRIMARY KEY,
  agent_a TEXT NOT NULL,
  agent_b TEXT NOT NULL,
  outcome TEXT NOT NULL CHECK (outcome IN ('running', 'H0', 'H1', 'cap')),
  pairs_counted INTEGER NOT NULL,
  pairs_aborted INTEGER NOT NULL,
  pairs_scheduled INTEGER NOT NULL,
  llr REAL NOT NULL,
  lower_bound REAL NOT NULL,
  upper_bound REAL NOT NULL,
  mean REAL NOT NULL,
  variance REAL NOT NULL,
  updated_utc TEXT NOT NULL
);
)sql";

constexpr core::Migration kMigrations[] = {{1, kSchemaV1}, {2, kSchemaV2}, {3, kSchemaV3}};
constexpr int kSchemaVersion = 3;

bool HasLeague(core::Database& db) {
  return db.QueryInt64("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'league'")
             .value_or(0) > 0 &&
         db.QueryInt64("SELECT COUNT(*) FROM league").value_or(0) > 0;
}

ScheduledGame ReadGame(const core::Statement& q, int first) {
  ScheduledGame g;
  g.game_id = q.ColumnInt64(first);
  g.pairing = static_cast<int>(q.ColumnInt64(first + 1));
  g.pair_index = static_cast<int>(q.ColumnInt64(first + 2));
  g.game_in_pair = static_cast<int>(q.ColumnInt64(first + 3));
  g.left = q.ColumnText(first + 4);
  g.right = q.ColumnText(first + 5);
  g.seed = q.ColumnUint64(first + 6);
  return g;
}

constexpr const char* kGameColumns =
    "s.game_id, s.pairing, s.pair_index, s.game_in_pair, s.left_agent, s.right_agent, s.seed";
constexpr const char* kResultColumns =
    "r.status, r.score_left, r.score_right, r.left_hash, r.right_hash, r.left_set_hashes, "
    "r.right_set_hashes, r.build, r.telemetry, r.wall_s, r.simulated_s, r.real_time_factor, "
    "r.attempts, r.error, r.record, r.finished_utc";

GameResult ReadResult(const core::Statement& q, std::int64_t game_id, int c) {
  GameResult r;
  r.game_id = game_id;
  r.status = q.ColumnText(c);
  r.score_left = q.ColumnOptional<int>(c + 1);
  r.score_right = q.ColumnOptional<int>(c + 2);
  r.left_hash = q.ColumnText(c + 3);
  r.right_hash = q.ColumnText(c + 4);
  r.left_set_hashes = q.ColumnText(c + 5);
  r.right_set_hashes = q.ColumnText(c + 6);
  r.build = q.ColumnText(c + 7);
  r.telemetry = q.ColumnText(c + 8);
  r.wall_s = q.ColumnDouble(c + 9);
  r.simulated_s = q.ColumnDouble(c + 10);
  r.real_time_factor = q.ColumnDouble(c + 11);
  r.attempts = static_cast<int>(q.ColumnInt64(c + 12));
  r.error = q.ColumnText(c + 13);
  r.record = q.ColumnText(c + 14);
  r.finished_utc = q.ColumnText(c + 15);
  return r;
}

}  // namespace

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

LeagueStore LeagueStore::Create(const std::string& path, const LeagueConfig& config,
                                const std::string& build) {
  if (path != ":memory:" && std::filesystem::exists(path)) {
    core::Database existing(path, core::DatabaseOptions{.read_only = true, .create = false,
                                                        .wal = false, .busy_timeout_ms = 10000});
    if (HasLeague(existing)) {
      throw core::UsageError(
          "`{}` already holds a league; continue it with `holowalk league resume --db {}`, or "
          "give another --db",
          path, path);
    }
  }
  core::Database db(path);
  core::Migrate(db, kMigrations);
  const std::string toml = SaveLeagueConfig(config);
  const std::vector<ScheduledGame> schedule = MakeSchedule(config);
  core::Transaction tx(db);
  db.Run("INSERT INTO league (id, name, config_toml, config_hash, seed, build, created_utc) "
         "VALUES (1, ?, ?, ?, ?, ?, ?)",
         config.name, toml, core::ContentHash(toml), static_cast<std::int64_t>(config.seed), build,
         UtcNow());
  auto insert = db.Prepare(
      "INSERT INTO schedule (game_id, pairing, pair_index, game_in_pair, left_agent, "
      "right_agent, seed) VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const auto& g : schedule) {
    insert.BindAll(g.game_id, g.pairing, g.pair_index, g.game_in_pair, g.left, g.right, g.seed);
    insert.Run();
    insert.Reset();
  }
  tx.Commit();
  return LeagueStore(std::move(db));
}

LeagueStore LeagueStore::Open(const std::string& path, bool read_only) {
  if (!std::filesystem::exists(path)) {
    throw core::UsageError("`{}`: no such league store; create one with `holowalk league run "
                           "CONFIG --db {}`",
                           path, path);
  }
  core::DatabaseOptions options;
  options.read_only = read_only;
  options.create = false;
  core::Database db(path, options);
  if (!HasLeague(db)) {
    throw core::UsageError("`{}` holds no league (no `league` table or row); it was not made by "
                           "`holowalk league run`",
                           path);
  }
  const int version = db.UserVersion();
  if (version > kSchemaVersion) {
    throw core::RuntimeError("`{}` has league schema version {}; this holowalk reads up to {}: "
                             "use a newer holowalk",
                             path, version, kSchemaVersion);
  }
  if (!read_only) core::Migrate(db, kMigrations);
  return LeagueStore(std::move(db));
}

LeagueInfo LeagueStore::Info() {
  auto q = db_.Prepare("SELECT config_toml, config_hash, build, created_utc FROM league WHERE id = 1");
  if (!q.Step()) throw core::RuntimeError("`{}`: the league row is missing", db_.path());
  LeagueInfo info;
  info.config_toml = q.ColumnText(0);
  info.config_hash = q.ColumnText(1);
  info.build = q.ColumnText(2);
  info.created_utc = q.ColumnText(3);
  info.config = LoadLeagueConfig(
      core::Document::ParseToml(info.config_toml, db_.path() + ":league.config_toml"));
  return info;
}

std::vector<ScheduledGame> LeagueStore::Schedule() {
  auto q = db_.Prepare(fmt::format("SELECT {} FROM schedule s ORDER BY s.game_id", kGameColumns));
  std::vector<ScheduledGame> out;
  while (q.Step()) out.push_back(ReadGame(q, 0));
  return out;
}

std::vector<GameRow> LeagueStore::Games() {
  auto q = db_.Prepare(fmt::format(
      "SELECT {}, r.game_id IS NOT NULL, {} FROM schedule s LEFT JOIN result r ON r.game_id = "
      "s.game_id ORDER BY s.game_id",
      kGameColumns, kResultColumns));
  std::vector<GameRow> out;
  while (q.Step()) {
    GameRow row;
    row.game = ReadGame(q, 0);
    if (q.ColumnInt64(7) != 0) row.result = ReadResult(q, row.game.game_id, 8);
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<ScheduledGame> LeagueStore::ToPlay() {
  auto q = db_.Prepare(fmt::format(
      "SELECT {} FROM schedule s LEFT JOIN result r ON r.game_id = s.game_id "
      "WHERE r.game_id IS NULL OR r.status = 'failed' ORDER BY s.game_id",
      kGameColumns));
  std::vector<ScheduledGame> out;
  while (q.Step()) out.push_back(ReadGame(q, 0));
  return out;
}

StoreCounts LeagueStore::Counts() {
  StoreCounts c;
  c.scheduled = db_.QueryInt64("SELECT COUNT(*) FROM schedule").value_or(0);
  c.ok = db_.QueryInt64("SELECT COUNT(*) FROM result WHERE status = 'ok'").value_or(0);
  c.aborted = db_.QueryInt64("SELECT COUNT(*) FROM result WHERE status = 'aborted'").value_or(0);
  c.failed = db_.QueryInt64("SELECT COUNT(*) FROM result WHERE status = 'failed'").value_or(0);
  return c;
}

void LeagueStore::InsertResult(const GameResult& r) {
  HOLOWALK_CHECK(r.status == kStatusOk || r.status == kStatusAborted || r.status == kStatusFailed,
                 "result status `{}`", r.status);
  const auto existing =
      db_.QueryInt64("SELECT status = 'failed' FROM result WHERE game_id = ?", r.game_id);
  if (existing && *existing == 0) {
    throw core::RuntimeError("`{}`: game {} already has a final result; not overwritten",
                             db_.path(), r.game_id);
  }
  if (existing) db_.Run("DELETE FROM result WHERE game_id = ?", r.game_id);
  db_.Run("INSERT INTO result (game_id, status, score_left, score_right, left_hash, right_hash, "
          "left_set_hashes, right_set_hashes, build, telemetry, wall_s, simulated_s, "
          "real_time_factor, attempts, error, record, finished_utc) "
          "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
          r.game_id, r.status, r.score_left, r.score_right, r.left_hash, r.right_hash,
          r.left_set_hashes, r.right_set_hashes, r.build, r.telemetry, r.wall_s, r.simulated_s,
          r.real_time_factor, r.attempts, r.error, r.record,
          r.finished_utc.empty() ? UtcNow() : r.finished_utc);
}

void LeagueStore::WriteResult(const GameResult& r) {
  core::Transaction tx(db_);
  InsertResult(r);
  tx.Commit();
}

void LeagueStore::WriteResults(const std::vector<GameResult>& results) {
  core::Transaction tx(db_);
  for (const auto& r : results) InsertResult(r);
  tx.Commit();
}

bool LeagueStore::HasSlurmTable() {
  return db_.QueryInt64("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = "
                        "'slurm_task'")
             .value_or(0) > 0;
}

void LeagueStore::AddSlurmTasks(const std::vector<SlurmTaskRow>& tasks) {
  core::Transaction tx(db_);
  auto insert = db_.Prepare(
      "INSERT OR REPLACE INTO slurm_task (job_id, game_id, attempt, submitted_utc) VALUES (?, ?, "
      "?, ?)");
  const std::string now = UtcNow();
  for (const auto& t : tasks) {
    insert.BindAll(t.job_id, t.game_id, t.attempt, t.submitted_utc.empty() ? now : t.submitted_utc);
    insert.Run();
    insert.Reset();
  }
  tx.Commit();
}

std::vector<SlurmTaskRow> LeagueStore::OpenSlurmTasks() {
  std::vector<SlurmTaskRow> out;
  if (!HasSlurmTable()) return out;
  auto q = db_.Prepare(
      "SELECT t.job_id, t.game_id, t.attempt, t.submitted_utc FROM slurm_task t LEFT JOIN result "
      "r ON r.game_id = t.game_id WHERE r.game_id IS NULL ORDER BY t.game_id, t.attempt");
  while (q.Step()) {
    out.push_back(SlurmTaskRow{q.ColumnText(0), q.ColumnInt64(1),
                               static_cast<int>(q.ColumnInt64(2)), q.ColumnText(3)});
  }
  return out;
}

void LeagueStore::DropSlurmTasks(std::int64_t game_id) {
  db_.Run("DELETE FROM slurm_task WHERE game_id = ? AND game_id NOT IN (SELECT game_id FROM "
          "result)",
          game_id);
}

}  // namespace league
