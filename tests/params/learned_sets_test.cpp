// The checks on the committed learned parameter sets (params/sets/*.toml whose source is a
// `holowalk learn` store under runs/learn/):
// - each set is exactly the best candidate its store recorded, written into the task's start set;
// - re-evaluating that candidate on its task (the task text stored with the run, so a later edit
//   of params/tasks cannot change the check) with its recorded seed, trials and reward weights
//   reproduces its recorded fitness bit for bit;
// - the fidelity suite's walk-speed part for every learned set: the fast profile walks as far as
//   the faithful one in each of the four directions (Table 2's), where neither falls.
//   build/tests/params_learned_sets_test "[.slow]"   (10 trials per direction instead of 2)

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/sqlite.h"
#include "params/content_hash.h"
#include "params/evaluation.h"
#include "params/parameter_set.h"
#include "params/task.h"
#include "protocols/speed_run.h"

namespace fs = std::filesystem;

namespace {

const fs::path kRepo = fs::path(HOLOWALK_SOURCE_DIR);
constexpr std::string_view kLearnSource = "holowalk learn, store ";

struct LearnedSet {
  params::ParameterSet set;
  fs::path store;
};

// Every shipped set written by `holowalk learn`, with the store its [meta] source names. (The
// superseded course v1 Section 6 sets in runs/learn/course-v1 re-evaluated bit for bit up to
// commit c4c9a64; the holonomic heading hold of 4aa33f9 changes their evaluations.)
std::vector<LearnedSet> LearnedSets() {
  std::vector<LearnedSet> out;
  for (const auto& entry : fs::directory_iterator(kRepo / "params" / "sets")) {
    if (entry.path().extension() != ".toml") continue;
    auto set = params::LoadParameterSetFile(entry.path());
    if (set.meta.source.rfind(kLearnSource, 0) != 0) continue;
    fs::path store = set.meta.source.substr(kLearnSource.size());
    if (store.is_relative()) store = kRepo / store;
    out.push_back({std::move(set), store});
  }
  std::sort(out.begin(), out.end(),
            [](const LearnedSet& a, const LearnedSet& b) { return a.set.meta.name < b.set.meta.name; });
  return out;
}

// The canonical text of `set` with its walk replaced (every key, exact doubles).
std::string WithWalk(params::ParameterSet set, const agent::walk::WalkParams& walk) {
  set.walk = walk;
  return params::SaveParameterSet(set);
}

}  // namespace

TEST_CASE("every learned set is its store's best candidate and re-evaluates to its fitness",
          "[params][learn][learned]") {
  const auto sets = LearnedSets();
  // The shipped sets of the paper's agents come from committed stores.
  REQUIRE(!sets.empty());
  for (const auto& learned : sets) {
    CAPTURE(learned.set.meta.name, learned.store.string());
    REQUIRE(fs::exists(learned.store));
    core::DatabaseOptions options;
    options.read_only = true;
    core::Database db(learned.store.string(), options);
    auto run = db.Prepare(
        "SELECT task_text, task_origin, start_set, start_hash FROM learn_run WHERE id = 1");
    REQUIRE(run.Step());
    const params::Task task = params::ParseTask(run.ColumnText(0), run.ColumnText(1));
    const std::string start_set = run.ColumnText(2);
    // The sets the run started from and kept fixed are still the shipped ones (a changed one,
    // e.g. sprint relearned under positioning, means the dependent set must be relearned).
    INFO("start set " << start_set << " changed since the run: relearn this set");
    // Stores recorded legacy hashes before 2026-12-17: the recorded hash must denote the set as
    // it is now (params/content_hash.h), canonical or legacy.
    const auto denotes_now = [](const std::string& set_name, const std::string& recorded) {
      const auto now = params::LoadParameterSet(set_name);
      return params::MigratedHash(params::HashedKind::kSet, recorded,
                                  {now.content_hash, now.legacy_hash})
          .has_value();
    };
    CHECK(denotes_now(start_set, run.ColumnText(3)));
    auto has_fixed = db.Prepare(
        "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'learn_fixed_set'");
    REQUIRE(has_fixed.Step());
    if (has_fixed.ColumnInt64(0) > 0) {
      auto fixed = db.Prepare("SELECT role, set_name, set_hash FROM learn_fixed_set");
      while (fixed.Step()) {
        INFO("fixed " << fixed.ColumnText(0) << " set " << fixed.ColumnText(1)
                      << " changed since the run: relearn this set");
        CHECK(denotes_now(fixed.ColumnText(1), fixed.ColumnText(2)));
      }
    }
    auto last = db.Prepare(
        "SELECT best_so_far_generation, best_so_far_fitness, best_so_far_values FROM "
        "learn_generation ORDER BY generation DESC LIMIT 1");
    REQUIRE(last.Step());
    const int64_t best_generation = last.ColumnInt64(0);
    const double best_fitness = last.ColumnDouble(1);
    const auto best_values = nlohmann::json::parse(last.ColumnText(2));

    // The candidate that scored the best fitness, with its seed and its generation's weights.
    auto candidate = db.Prepare(
        "SELECT c.seed, c.values_json, c.fitness, g.weights_fw, g.weights_bw, g.weights_sw FROM "
        "learn_candidate c JOIN learn_generation g USING (generation) WHERE c.generation = ? "
        "ORDER BY c.fitness DESC LIMIT 1");
    candidate.BindAll(best_generation);
    REQUIRE(candidate.Step());
    const auto values = nlohmann::json::parse(candidate.ColumnText(1));
    CHECK(candidate.ColumnDouble(2) == best_fitness);
    CHECK(values == best_values);

    // The file holds exactly that candidate in the start set.
    std::vector<double> vector;
    for (const auto& key : task.Keys()) vector.push_back(values.at(key).get<double>());
    const auto expected =
        params::ApplyCandidate(task, params::LoadParameterSet(start_set).walk, vector);
    CHECK(params::SaveParameterSet(learned.set) == WithWalk(learned.set, expected));

    params::EvaluationJob job;
    job.task = task.name;
    job.seed = candidate.ColumnUint64(0);
    job.trials = task.trials;
    job.values.emplace();
    for (const auto& [key, value] : values.items()) (*job.values)[key] = value.get<double>();
    job.weights = params::RewardWeights{candidate.ColumnDouble(3), candidate.ColumnDouble(4),
                                        candidate.ColumnDouble(5)};
    const auto record = params::Evaluate(task, job);
    CHECK(record.status == "ok");
    CHECK(record.fitness == best_fitness);
  }
}

namespace {

struct DirectionSpeeds {
  double speed_m_s = 0;
  int falls = 0;
};

DirectionSpeeds MeanSpeed(referee::PhysicsProfileKind profile, const agent::walk::WalkParams& walk,
                          double direction_deg, int trials) {
  DirectionSpeeds out;
  for (int t = 0; t < trials; ++t) {
    protocols::SpeedTrialConfig c;
    c.profile = profile;
    c.seed = 5000 + static_cast<uint64_t>(t);
    c.direction_deg = direction_deg;
    c.walk_s = 10.0;
    const auto r = protocols::RunSpeedTrial(c, walk);
    REQUIRE_FALSE(r.physics_failure);
    out.speed_m_s += r.speed_m_s / trials;
    out.falls += r.fell() ? 1 : 0;
  }
  return out;
}

void CheckLearnedSpeedFidelity(int trials) {
  const auto sets = LearnedSets();
  REQUIRE(!sets.empty());
  for (const auto& learned : sets) {
    for (const double direction : {0.0, 180.0, 90.0, -90.0}) {
      const auto fast =
          MeanSpeed(referee::PhysicsProfileKind::kFast, learned.set.walk, direction, trials);
      const auto faithful =
          MeanSpeed(referee::PhysicsProfileKind::kFaithful, learned.set.walk, direction, trials);
      CAPTURE(learned.set.meta.name, direction, fast.speed_m_s, faithful.speed_m_s, fast.falls,
              faithful.falls);
      WARN(learned.set.meta.name << " " << direction << " deg: fast " << fast.speed_m_s
                                 << " m/s (falls " << fast.falls << "), faithful "
                                 << faithful.speed_m_s << " m/s (falls " << faithful.falls << ")");
      if (fast.falls > 0 || faithful.falls > 0) continue;  // a fall ends a trial early
      // Within 15% or 0.02 m/s, whichever is larger (slow sideways walks).
      CHECK(std::abs(fast.speed_m_s - faithful.speed_m_s) <=
            std::max(0.15 * std::abs(faithful.speed_m_s), 0.02));
    }
  }
}

}  // namespace

TEST_CASE("fidelity: every learned set walks as fast in both profiles (CI: 2 x 10 s)",
          "[params][learned][fidelity]") {
  CheckLearnedSpeedFidelity(2);
}

TEST_CASE("fidelity: every learned set walks as fast in both profiles (10 x 10 s)",
          "[params][learned][fidelity][.slow]") {
  CheckLearnedSpeedFidelity(10);
}

TEST_CASE("holding the heading keeps every learned set facing its start heading",
          "[params][learned][speed]") {
  // `holowalk speed --hold-heading`: the walk is steered every cycle (direction and heading),
  // so the heading stays within a few degrees and the walk stays on its line, where one fixed
  // command lets some sets turn by tens of degrees (DynamicRewards' sideways walk on course v2).
  for (const auto& learned : LearnedSets()) {
    for (const double direction : {0.0, 180.0, 90.0, -90.0}) {
      protocols::SpeedTrialConfig c;
      c.seed = 77;
      c.direction_deg = direction;
      c.walk_s = 10.0;
      c.hold_heading = true;
      const auto held = protocols::RunSpeedTrial(c, learned.set.walk);
      CAPTURE(learned.set.meta.name, direction, held.turned_deg, held.drift_m, held.speed_m_s);
      // Heading corrections can upset a walk learned without them (DynamicRewards forward and
      // FaceForward backward fall in some trials; runs/learn/README.md): a fallen trial says
      // nothing about the heading. The soccer agents' course v1 sets do not fall.
      const std::string name = learned.set.meta.name;
      if (name == "goToTarget" || name == "sprint" || name == "positioning") CHECK_FALSE(held.fell());
      if (held.fell()) {
        WARN(name << " " << direction << " deg fell with the heading held");
        continue;
      }
      CHECK(std::abs(held.turned_deg) < 12.0);
      CHECK(std::abs(held.drift_m) < 0.5);
      CHECK(held.speed_m_s > 0.1);
    }
  }
}

TEST_CASE("the shipped sets show the Table 2 patterns that hold here (fast: 4 x 10 s)",
          "[params][learned][speed]") {
  // The learned sets' acceptance checks, on fewer trials than runs/speeds/measure's 20 (the speeds' standard
  // errors there are at most 0.004 m/s). The dynamic-reward sets' balance (fastest / slowest
  // at most 1.3) does not hold in this world (runs/learn/analysis/README.md): reported, not
  // checked.
  constexpr int kTrials = 4;
  struct Table2Row {
    double forward = 0, backward = 0, sideways = 0;
    int falls = 0;
  };
  auto measure = [&](const agent::walk::WalkParams& walk) {
    Table2Row row;
    const auto fast = referee::PhysicsProfileKind::kFast;
    const auto f = MeanSpeed(fast, walk, 0.0, kTrials), b = MeanSpeed(fast, walk, 180.0, kTrials),
               l = MeanSpeed(fast, walk, 90.0, kTrials), r = MeanSpeed(fast, walk, -90.0, kTrials);
    row.forward = f.speed_m_s;
    row.backward = b.speed_m_s;
    row.sideways = 0.5 * (l.speed_m_s + r.speed_m_s);
    row.falls = f.falls + b.falls + l.falls + r.falls;
    return row;
  };
  const Table2Row initial = measure(params::LoadParameterSet("initial").walk);
  std::map<std::string, Table2Row> rows;
  for (const auto& learned : LearnedSets()) rows[learned.set.meta.name] = measure(learned.set.walk);
  for (const char* name : {"goToTarget", "sprint", "positioning", "faceForward", "staticRewards",
                           "dynamicRewards", "dynamicAvgRewards"})
    REQUIRE(rows.contains(name));
  for (const auto& [name, row] : rows) {
    CAPTURE(name, row.forward, row.backward, row.sideways, row.falls);
    WARN(name << ": forward " << row.forward << ", backward " << row.backward << ", sideways "
              << row.sideways << " m/s, " << row.falls << " falls in " << 4 * kTrials);
    CHECK(row.falls <= 1);  // "no set falls in more than 1 of 20 trials"
    CHECK(row.forward > initial.forward);
  }
  for (const char* name : {"faceForward", "staticRewards", "dynamicRewards", "dynamicAvgRewards"}) {
    const auto& row = rows.at(name);
    CAPTURE(name);
    CHECK(row.backward > initial.backward);
    if (std::string(name) != "faceForward") CHECK(row.sideways > initial.sideways);
  }
  CHECK(rows.at("staticRewards").forward >= 1.3 * rows.at("staticRewards").sideways);
  CHECK(rows.at("faceForward").sideways <= 0.3 * rows.at("faceForward").forward);
  for (const char* name : {"dynamicRewards", "dynamicAvgRewards"}) {
    const auto& row = rows.at(name);
    const double hi = std::max({row.forward, row.backward, row.sideways});
    const double lo = std::min({row.forward, row.backward, row.sideways});
    WARN(name << ": fastest / slowest " << hi / lo << " (paper: at most 1.3)");
  }
}
