#include "params/learn_store.h"

#include <filesystem>
#include <utility>

#include <fmt/format.h>

#include "core/error.h"
#include "core/text.h"
#include "params/learn_hashes.h"

namespace params {
namespace {

constexpr std::string_view kSchemaV1 = R"sql(
CREATE TABLE learn_run (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  task TEXT NOT NULL, task_origin TEXT NOT NULL, task_hash TEXT NOT NULL, task_text TEXT NOT NULL,
  course TEXT, course_hash TEXT, scenario TEXT NOT NULL, reward TEXT NOT NULL,
  weighting TEXT NOT NULL, policy TEXT NOT NULL, role TEXT NOT NULL,
  start_set TEXT NOT NULL, start_hash TEXT NOT NULL, keys TEXT NOT NULL,
  population INTEGER NOT NULL, generations INTEGER NOT NULL, trials INTEGER NOT NULL,
  seed INTEGER NOT NULL, profile TEXT NOT NULL, build TEXT NOT NULL,
  ground_truth INTEGER NOT NULL, created_at TEXT NOT NULL);
CREATE TABLE learn_generation (
  generation INTEGER PRIMARY KEY, cmaes_state TEXT NOT NULL,
  weights_fw REAL NOT NULL, weights_bw REAL NOT NULL, weights_sw REAL NOT NULL,
  next_fw REAL NOT NULL, next_bw REAL NOT NULL, next_sw REAL NOT NULL,
  recorded_fw REAL, recorded_bw REAL, recorded_sw REAL,
  best_fitness REAL NOT NULL, mean_fitness REAL NOT NULL,
  best_so_far_fitness REAL NOT NULL, best_so_far_generation INTEGER NOT NULL,
  best_so_far_values TEXT NOT NULL, sigma REAL NOT NULL, evaluations INTEGER NOT NULL,
  failed INTEGER NOT NULL, invalid INTEGER NOT NULL, physics INTEGER NOT NULL,
  wall_s REAL NOT NULL, committed_at TEXT NOT NULL);
CREATE TABLE learn_candidate (
  generation INTEGER NOT NULL REFERENCES learn_generation(generation), idx INTEGER NOT NULL,
  seed INTEGER NOT NULL, status TEXT NOT NULL, fitness REAL NOT NULL, record_fitness REAL NOT NULL,
  forward_m REAL NOT NULL, backward_m REAL NOT NULL, sideways_m REAL NOT NULL,
  negative REAL NOT NULL, falls INTEGER NOT NULL, physics_failures INTEGER NOT NULL,
  attempts INTEGER NOT NULL, values_json TEXT NOT NULL, record TEXT NOT NULL,
  PRIMARY KEY (generation, idx));
)sql";

// Version 2: the sets a task keeps fixed (Final's other roles), by content hash, so that a run
// cannot resume (or be re-evaluated) against a fixed set that changed under it.
constexpr std::string_view kSchemaV2 = R"sql(
CREATE TABLE learn_fixed_set (
  role TEXT PRIMARY KEY, set_name TEXT NOT NULL, set_hash TEXT NOT NULL);
)sql";

constexpr core::Migration kMigrations[] = {{1, kSchemaV1}, {2, kSchemaV2}};

bool HasTable(core::Database& db, const char* name) {
  return db.QueryInt64("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?", name)
             .value_or(0) > 0;
}

std::string WhatItHolds(core::Database& db) {
  std::vector<std::string> found;
  if (HasTable(db, "league")) found.push_back("a league (read it with `holowalk report cross`)");
  if (HasTable(db, "speed_campaign"))
    found.push_back("speed campaigns (read them with `holowalk report speeds`)");
  if (found.empty()) return "no holowalk tables";
  return core::Join(found, " and ");
}

std::optional<RewardWeights> Weights(const core::Statement& q, int first) {
  if (q.IsNull(first) || q.IsNull(first + 1) || q.IsNull(first + 2)) return std::nullopt;
  return RewardWeights{q.ColumnDouble(first), q.ColumnDouble(first + 1),
                       q.ColumnDouble(first + 2)};
}

std::optional<double> Part(const std::optional<RewardWeights>& w, double RewardWeights::*part) {
  return w ? std::optional<double>((*w).*part) : std::nullopt;
}

}  // namespace

void CreateLearnSchema(core::Database& db) { core::Migrate(db, kMigrations); }

LearnStore LearnStore::OpenForWriting(const std::string& path) {
  core::Database db(path);
  CreateLearnSchema(db);
  return LearnStore(std::move(db));
}

LearnStore LearnStore::OpenForReading(const std::string& path, const std::string& what_reads) {
  if (!std::filesystem::exists(path))
    throw core::UsageError("--db `{}`: no such file; {}", path, what_reads);
  core::DatabaseOptions options;
  options.read_only = true;
  options.create = false;
  core::Database db(path, options);
  if (!HasTable(db, "learn_run") || !HasTable(db, "learn_generation"))
    throw core::UsageError("--db `{}` holds no learning run (no learn_run table; it holds {}); {}",
                           path, WhatItHolds(db), what_reads);
  LearnStore store(std::move(db));
  if (!store.Run())
    throw core::UsageError("--db `{}` holds no learning run (its learn_run table is empty); {}",
                           path, what_reads);
  return store;
}

std::optional<LearnRunRecord> LearnStore::Run() {
  auto q = db_.Prepare(
      "SELECT task, task_origin, task_hash, task_text, course, course_hash, scenario, reward, "
      "weighting, policy, role, start_set, start_hash, keys, population, generations, trials, "
      "seed, profile, build, created_at FROM learn_run WHERE id = 1");
  if (!q.Step()) return std::nullopt;
  LearnRunRecord r;
  r.task = q.ColumnText(0);
  r.task_origin = q.ColumnText(1);
  r.task_hash = q.ColumnText(2);
  r.task_text = q.ColumnText(3);
  if (!q.IsNull(4)) r.course = q.ColumnText(4);
  if (!q.IsNull(5)) r.course_hash = q.ColumnText(5);
  r.scenario = q.ColumnText(6);
  r.reward = q.ColumnText(7);
  r.weighting = q.ColumnText(8);
  r.policy = q.ColumnText(9);
  r.role = q.ColumnText(10);
  r.start_set = q.ColumnText(11);
  r.start_hash = q.ColumnText(12);
  r.keys = q.ColumnText(13);
  r.population = static_cast<int>(q.ColumnInt64(14));
  r.generations = static_cast<int>(q.ColumnInt64(15));
  r.trials = static_cast<int>(q.ColumnInt64(16));
  r.seed = q.ColumnUint64(17);
  r.profile = q.ColumnText(18);
  r.build = q.ColumnText(19);
  r.created_at = q.ColumnText(20);
  return r;
}

FixedSets LearnStore::ReadFixedSets() {
  FixedSets fixed;
  if (!HasTable(db_, "learn_fixed_set")) return fixed;
  auto q = db_.Prepare("SELECT role, set_name, set_hash FROM learn_fixed_set");
  while (q.Step()) fixed[q.ColumnText(0)] = {q.ColumnText(1), q.ColumnText(2)};
  return fixed;
}

bool LearnStore::LacksFixedSets(const FixedSets& fixed_now) {
  return ReadFixedSets().empty() && !fixed_now.empty();
}

std::vector<std::string> LearnStore::ResumeConflicts(const LearnRunRecord& wanted,
                                                     const FixedSets& fixed_now) {
  const auto run = Run();
  if (!run) return {};
  std::vector<std::string> differ;
  auto check = [&](const std::string& what, const auto& stored, const auto& now) {
    if (stored != now) differ.push_back(fmt::format("{}: stored {}, now {}", what, stored, now));
  };
  check("task hash", run->task_hash, wanted.task_hash);
  check("reward weighting", run->weighting, wanted.weighting);
  check("profile", run->profile, wanted.profile);
  check("optimised keys", run->keys, wanted.keys);
  check("start set hash", run->start_hash, wanted.start_hash);
  check("course hash", run->course_hash.value_or(""), wanted.course_hash.value_or(""));
  check("population", run->population, wanted.population);
  check("trials", run->trials, wanted.trials);
  check("seed", run->seed, wanted.seed);
  const FixedSets stored = ReadFixedSets();
  if (stored.empty()) return differ;  // a legacy store: it records today's sets from here on
  for (const auto& [role, set] : fixed_now) {
    const auto it = stored.find(role);
    check(fmt::format("fixed {} set `{}` hash", role, set.name),
          it == stored.end() ? std::string("(none)") : it->second.hash, set.hash);
  }
  for (const auto& [role, set] : stored)
    if (!fixed_now.contains(role))
      check(fmt::format("fixed {} set", role), set.name, std::string("(none)"));
  return differ;
}

void LearnStore::RecordFixedSets(const FixedSets& fixed) {
  core::Transaction tx(db_);
  for (const auto& [role, set] : fixed)
    db_.Run("INSERT INTO learn_fixed_set (role, set_name, set_hash) VALUES (?, ?, ?)", role,
            set.name, set.hash);
  tx.Commit();
}

void LearnStore::CreateRun(const LearnRunRecord& r, const FixedSets& fixed) {
  core::Transaction tx(db_);
  db_.Run(
      "INSERT INTO learn_run (id, task, task_origin, task_hash, task_text, course, course_hash, "
      "scenario, reward, weighting, policy, role, start_set, start_hash, keys, population, "
      "generations, trials, seed, profile, build, ground_truth, created_at) VALUES (1, ?, ?, "
      "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 1, ?)",
      r.task, r.task_origin, r.task_hash, r.task_text, r.course, r.course_hash, r.scenario,
      r.reward, r.weighting, r.policy, r.role, r.start_set, r.start_hash, r.keys, r.population,
      r.generations, r.trials, r.seed, r.profile, r.build, r.created_at);
  for (const auto& [role, set] : fixed)
    db_.Run("INSERT INTO learn_fixed_set (role, set_name, set_hash) VALUES (?, ?, ?)", role,
            set.name, set.hash);
  tx.Commit();
}

void LearnStore::SetPlannedGenerations(int generations) {
  db_.Run("UPDATE learn_run SET generations = ? WHERE id = 1", generations);
}

std::optional<LearnCheckpoint> LearnStore::LastCheckpoint() {
  auto q = db_.Prepare(
      "SELECT generation, cmaes_state, next_fw, next_bw, next_sw FROM learn_generation ORDER BY "
      "generation DESC LIMIT 1");
  if (!q.Step()) return std::nullopt;
  return LearnCheckpoint{static_cast<int>(q.ColumnInt64(0)) + 1, q.ColumnText(1),
                         RewardWeights{q.ColumnDouble(2), q.ColumnDouble(3), q.ColumnDouble(4)}};
}

std::vector<GenerationRecord> LearnStore::Generations() {
  auto q = db_.Prepare(
      "SELECT generation, cmaes_state, weights_fw, weights_bw, weights_sw, next_fw, next_bw, "
      "next_sw, recorded_fw, recorded_bw, recorded_sw, best_fitness, mean_fitness, "
      "best_so_far_fitness, best_so_far_generation, best_so_far_values, sigma, evaluations, "
      "failed, invalid, physics, wall_s, committed_at FROM learn_generation ORDER BY generation");
  std::vector<GenerationRecord> out;
  while (q.Step()) {
    GenerationRecord g;
    g.generation = static_cast<int>(q.ColumnInt64(0));
    g.cmaes_state = q.ColumnText(1);
    g.used = RewardWeights{q.ColumnDouble(2), q.ColumnDouble(3), q.ColumnDouble(4)};
    g.next = RewardWeights{q.ColumnDouble(5), q.ColumnDouble(6), q.ColumnDouble(7)};
    g.recorded = Weights(q, 8);
    g.best_fitness = q.ColumnDouble(11);
    g.mean_fitness = q.ColumnDouble(12);
    g.best_so_far_fitness = q.ColumnDouble(13);
    g.best_so_far_generation = static_cast<int>(q.ColumnInt64(14));
    g.best_so_far_values = q.ColumnText(15);
    g.sigma = q.ColumnDouble(16);
    g.evaluations = q.ColumnInt64(17);
    g.failed = static_cast<int>(q.ColumnInt64(18));
    g.invalid = static_cast<int>(q.ColumnInt64(19));
    g.physics = static_cast<int>(q.ColumnInt64(20));
    g.wall_s = q.ColumnDouble(21);
    g.committed_at = q.ColumnText(22);
    out.push_back(std::move(g));
  }
  return out;
}

void LearnStore::AppendGeneration(const GenerationRecord& g,
                                  const std::vector<CandidateRecord>& candidates) {
  core::Transaction tx(db_);
  db_.Run(
      "INSERT INTO learn_generation (generation, cmaes_state, weights_fw, weights_bw, "
      "weights_sw, next_fw, next_bw, next_sw, recorded_fw, recorded_bw, recorded_sw, "
      "best_fitness, mean_fitness, best_so_far_fitness, best_so_far_generation, "
      "best_so_far_values, sigma, evaluations, failed, invalid, physics, wall_s, "
      "committed_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
      "?, ?)",
      g.generation, g.cmaes_state, g.used.forward, g.used.backward, g.used.sideways,
      g.next.forward, g.next.backward, g.next.sideways, Part(g.recorded, &RewardWeights::forward),
      Part(g.recorded, &RewardWeights::backward), Part(g.recorded, &RewardWeights::sideways),
      g.best_fitness, g.mean_fitness, g.best_so_far_fitness, g.best_so_far_generation,
      g.best_so_far_values, g.sigma, g.evaluations, g.failed, g.invalid, g.physics, g.wall_s,
      g.committed_at);
  auto insert = db_.Prepare(
      "INSERT INTO learn_candidate (generation, idx, seed, status, fitness, record_fitness, "
      "forward_m, backward_m, sideways_m, negative, falls, physics_failures, attempts, "
      "values_json, record) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const auto& c : candidates) {
    insert.BindAll(g.generation, static_cast<std::int64_t>(c.index), c.seed, c.status, c.fitness,
                   c.record_fitness, c.forward_m, c.backward_m, c.sideways_m, c.negative, c.falls,
                   c.physics_failures, c.attempts, c.values_json, c.record);
    insert.Run();
    insert.Reset();
  }
  tx.Commit();
}

std::string LearnStore::Provenance() {
  const auto run = Run();
  if (!run) throw core::RuntimeError("{}: no learning run stored", path());
  const auto checkpoint = Generations();
  if (checkpoint.empty()) throw core::RuntimeError("{}: no generation committed yet", path());
  const GenerationRecord& g = checkpoint.back();
  return fmt::format(
      "Learned by holowalk learn: task {} (hash {}), course {}, seed {}, population {}, "
      "generations {} of {}, trials {} per candidate, evaluations {}, final fitness {:.6g} "
      "(best so far, generation {}), reward weighting {}, policy {}, start set {}, profile {}, "
      "build {}. The agent was given ground truth (its true pose and the ball's) during the "
      "task, as UT Austin Villa's optimisation did (DESIGN 6.3).",
      run->task, run->task_hash, run->course.value_or("none"), run->seed, run->population,
      g.generation + 1, run->generations, run->trials, g.evaluations, g.best_so_far_fitness,
      g.best_so_far_generation + 1, run->weighting, run->policy, run->start_set, run->profile,
      run->build);
}

std::vector<std::string> LearnStore::MigrateHashes(const Task& task, const ParameterSet& start) {
  return MigrateLearnHashes(db_, task, start);
}

}  // namespace params
