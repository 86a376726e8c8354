#include "params/learn.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "exec/progress.h"
#include "core/random.h"
#include "core/sqlite.h"
#include "core/text.h"
#include "exec/backend.h"
#include "params/evaluation.h"
#include "params/lookup.h"
#include "params/learn_hashes.h"
#include "params/parameter_set.h"

namespace params {

namespace {

using nlohmann::json;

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

std::string NowUtc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Simulated seconds of one evaluation (for the default deadline and the bench).
double SimulatedSecondsPerTrial(const Task& task) {
  switch (task.scenario) {
    case TaskScenario::kCourse:
      return 1.0 + task.course->ActiveSeconds() + task.course->StopSeconds();
    case TaskScenario::kSprint:
      return 1.0 + task.seconds;
    case TaskScenario::kDriveBall:
      return task.seconds * task.poses;
  }
  return 0;
}

struct RunRow {
  std::string task_hash, weighting, profile, keys, start_hash, course_hash;
  int population = 0, generations = 0, trials = 0;
  uint64_t seed = 0;
};

std::optional<RunRow> ReadRun(core::Database& db) {
  auto q = db.Prepare(
      "SELECT task_hash, weighting, profile, keys, start_hash, COALESCE(course_hash, ''), "
      "population, generations, trials, seed FROM learn_run WHERE id = 1");
  if (!q.Step()) return std::nullopt;
  RunRow r;
  r.task_hash = q.ColumnText(0);
  r.weighting = q.ColumnText(1);
  r.profile = q.ColumnText(2);
  r.keys = q.ColumnText(3);
  r.start_hash = q.ColumnText(4);
  r.course_hash = q.ColumnText(5);
  r.population = static_cast<int>(q.ColumnInt64(6));
  r.generations = static_cast<int>(q.ColumnInt64(7));
  r.trials = static_cast<int>(q.ColumnInt64(8));
  r.seed = q.ColumnUint64(9);
  return r;
}

std::string Provenance(core::Database& db) {
  auto q = db.Prepare(
      "SELECT task, COALESCE(course, ''), seed, population, generations, trials, build, profile, "
      "weighting, policy, start_set, task_hash FROM learn_run WHERE id = 1");
  if (!q.Step()) throw core::RuntimeError("{}: no learning run stored", db.path());
  auto g = db.Prepare(
      "SELECT generation, evaluations, best_so_far_fitness, best_so_far_generation FROM "
      "learn_generation ORDER BY generation DESC LIMIT 1");
  if (!g.Step()) throw core::RuntimeError("{}: no generation committed yet", db.path());
  return fmt::format(
      "Learned by holowalk learn: task {} (hash {}), course {}, seed {}, population {}, "
      "generations {} of {}, trials {} per candidate, evaluations {}, final fitness {:.6g} "
      "(best so far, generation {}), reward weighting {}, policy {}, start set {}, profile {}, "
      "build {}. The agent was given ground truth (its true pose and the ball's) during the "
      "task, as UT Austin Villa's optimisation did (DESIGN 6.3).",
      q.ColumnText(0), q.ColumnText(11), q.ColumnText(1).empty() ? "none" : q.ColumnText(1),
      q.ColumnUint64(2), q.ColumnInt64(3), g.ColumnInt64(0) + 1, q.ColumnInt64(4), q.ColumnInt64(5),
      g.ColumnInt64(1), g.ColumnDouble(2), g.ColumnInt64(3) + 1, q.ColumnText(8), q.ColumnText(9),
      q.ColumnText(10), q.ColumnText(7), q.ColumnText(6));
}

}  // namespace

Task ResolveTask(const LearnConfig& config) {
  Task task = LoadTask(config.task);
  if (config.weighting) {
    if (task.reward != RewardRule::kModified)
      throw core::UsageError(
          "--rewards applies to the modified goToTarget task (reward = \"modified\"); task {} "
          "uses reward {}",
          task.name, RewardRuleName(task.reward));
    task.weighting = *config.weighting;
  }
  if (config.population) {
    if (*config.population < 2)
      throw core::UsageError("--population {} must be at least 2", *config.population);
    task.population = *config.population;
  }
  if (config.generations) {
    if (*config.generations < 1)
      throw core::UsageError("--generations {} must be at least 1", *config.generations);
    task.generations = *config.generations;
  }
  if (config.trials) {
    if (*config.trials < 1)
      throw core::UsageError("--trials {} must be at least 1", *config.trials);
    task.trials = *config.trials;
  }
  if (config.seed) task.seed = *config.seed;
  if (config.start) task.start_set = *config.start;
  return task;
}

CmaesConfig CmaesConfigFor(const Task& task, const agent::walk::WalkParams& start) {
  CmaesConfig c;
  c.initial_mean = CandidateVector(task, start);
  c.initial_sigma = 1.0;
  std::vector<std::string> problems;
  for (size_t i = 0; i < task.parameters.size(); ++i) {
    const auto& p = task.parameters[i];
    c.initial_stds.push_back(p.step);
    c.lower_bounds.push_back(p.lo);
    c.upper_bounds.push_back(p.hi);
    if (c.initial_mean[i] < p.lo || c.initial_mean[i] > p.hi)
      problems.push_back(
          fmt::format("`{}` = {} in the start set {} is outside the task's bounds "
                      "[{}, {}]",
                      p.key, c.initial_mean[i], task.start_set, p.lo, p.hi));
  }
  if (!problems.empty())
    throw core::UsageError("task {}: {}", task.origin, core::Join(problems, "; "));
  c.population_size = task.population;
  c.seed = task.seed;
  return c;
}

uint64_t CandidateSeed(uint64_t run_seed, int generation, int index) {
  return core::DeriveSeed(core::DeriveSeed(core::DeriveSeed(run_seed, "learn/candidates"),
                                           static_cast<uint64_t>(generation)),
                          static_cast<uint64_t>(index));
}

void CreateLearnSchema(core::Database& db) { core::Migrate(db, kMigrations); }

LearnSummary RunLearn(const LearnConfig& config, std::ostream& log) {
  if (config.worker_argv.empty()) throw core::RuntimeError("learn: no worker command configured");
  exec::CheckBackendOptions(config.backend);
  const Task task = ResolveTask(config);
  const ParameterSet start = LoadParameterSet(task.start_set);
  const CmaesConfig cmaes_config = CmaesConfigFor(task, start.walk);
  TaskSets(task, start.walk);  // the fixed sets must load here, not fail in every worker
  const std::string keys_text = core::Join(task.Keys(), ",");
  const std::string profile_name(referee::ProfileName(config.profile));
  const std::string weighting_name(RewardWeightingName(task.weighting));
  // The worker gets the task by absolute path when it is a file, so it finds the same one.
  std::string task_ref = config.task;
  if (LooksLikePath(task_ref)) task_ref = std::filesystem::absolute(task_ref).string();

  core::Database db(config.db_path);
  CreateLearnSchema(db);
  for (const auto& line : MigrateLearnHashes(db, task, start))
    log << fmt::format("learn: {}: migrated the recorded {} (canonical content hashes)\n",
                       config.db_path, line);
  LearnSummary summary;
  summary.generations_total = task.generations;
  struct FixedSet {
    std::string name, hash;
  };
  std::map<std::string, FixedSet> fixed_now;  // by role
  for (const auto& [role, name] : task.fixed)
    fixed_now[role] = {name, LoadParameterSet(name).content_hash};
  auto record_fixed = [&] {
    for (const auto& [role, set] : fixed_now)
      db.Run("INSERT INTO learn_fixed_set (role, set_name, set_hash) VALUES (?, ?, ?)", role,
             set.name, set.hash);
  };

  // New run, or resume a matching one.
  if (const auto run = ReadRun(db)) {
    std::vector<std::string> differ;
    auto check = [&](const char* what, const auto& stored, const auto& now) {
      if (stored != now) differ.push_back(fmt::format("{}: stored {}, now {}", what, stored, now));
    };
    check("task hash", run->task_hash, task.content_hash);
    check("reward weighting", run->weighting, weighting_name);
    check("profile", run->profile, profile_name);
    check("optimised keys", run->keys, keys_text);
    check("start set hash", run->start_hash, start.content_hash);
    check("course hash", run->course_hash, task.course ? task.course->content_hash : std::string());
    check("population", run->population, task.population);
    check("trials", run->trials, task.trials);
    check("seed", run->seed, task.seed);
    std::map<std::string, FixedSet> fixed_stored;
    {
      auto q = db.Prepare("SELECT role, set_name, set_hash FROM learn_fixed_set");
      while (q.Step()) fixed_stored[q.ColumnText(0)] = {q.ColumnText(1), q.ColumnText(2)};
    }
    // A store from before version 2 recorded no fixed sets: it records today's from here on.
    const bool record_legacy = fixed_stored.empty() && !fixed_now.empty();
    if (!record_legacy) {
      for (const auto& [role, set] : fixed_now) {
        const auto it = fixed_stored.find(role);
        check(fmt::format("fixed {} set `{}` hash", role, set.name).c_str(),
              it == fixed_stored.end() ? std::string("(none)") : it->second.hash, set.hash);
      }
      for (const auto& [role, set] : fixed_stored)
        if (!fixed_now.contains(role))
          check(fmt::format("fixed {} set", role).c_str(), set.name, std::string("(none)"));
    }
    if (!differ.empty())
      throw core::UsageError(
          "{} holds a different learning run ({}); resume it with its own settings or use "
          "another --db",
          config.db_path, core::Join(differ, "; "));
    if (record_legacy) {
      std::vector<std::string> names;
      for (const auto& [role, set] : fixed_now) names.push_back(role + " = " + set.name);
      log << fmt::format(
          "learn: {} started before holowalk recorded the fixed sets; recording today's ({})\n",
          config.db_path, core::Join(names, ", "));
      core::Transaction tx(db);
      record_fixed();
      tx.Commit();
    }
    if (run->generations != task.generations)
      db.Run("UPDATE learn_run SET generations = ? WHERE id = 1", task.generations);
  } else {
    core::Transaction tx(db);
    db.Run(
        "INSERT INTO learn_run (id, task, task_origin, task_hash, task_text, course, course_hash, "
        "scenario, reward, weighting, policy, role, start_set, start_hash, keys, population, "
        "generations, trials, seed, profile, build, ground_truth, created_at) VALUES (1, ?, ?, "
        "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 1, ?)",
        task.name, task.origin, task.content_hash, ReadFile(task.origin),
        task.course ? std::optional<std::string>(task.course->label) : std::nullopt,
        task.course ? std::optional<std::string>(task.course->content_hash) : std::nullopt,
        std::string(TaskScenarioName(task.scenario)), std::string(RewardRuleName(task.reward)),
        weighting_name, std::string(agent::behavior::TaskPolicyName(task.policy)),
        std::string(RoleName(task.role)), task.start_set, start.content_hash, keys_text,
        task.population, task.generations, task.trials, task.seed, profile_name, config.build,
        NowUtc());
    record_fixed();
    tx.Commit();
  }

  // Restore the last checkpoint.
  Cmaes cmaes(cmaes_config);
  RewardWeights weights = InitialRewardWeights();
  int done = 0;
  {
    auto q = db.Prepare(
        "SELECT generation, cmaes_state, next_fw, next_bw, next_sw FROM learn_generation ORDER BY "
        "generation DESC LIMIT 1");
    if (q.Step()) {
      done = static_cast<int>(q.ColumnInt64(0)) + 1;
      cmaes = Cmaes::Deserialize(q.ColumnText(1));
      weights = RewardWeights{q.ColumnDouble(2), q.ColumnDouble(3), q.ColumnDouble(4)};
      if (cmaes.generation() != done)
        throw core::RuntimeError("{}: the optimiser state of generation {} says {} generations",
                                 config.db_path, done, cmaes.generation());
    }
  }
  summary.resumed_from = done;
  auto fill_best = [&] {
    summary.generations_done = cmaes.generation();
    summary.evaluations = cmaes.evaluations();
    summary.best_fitness = cmaes.best_fitness();
    summary.best_generation = cmaes.best_generation();
    summary.best_values = cmaes.best_candidate();
  };
  fill_best();
  if (done >= task.generations) {
    summary.already_finished = true;
    log << fmt::format(
        "learn: the run in {} is finished: {} of {} generations, {} evaluations, best fitness "
        "{:.6g} (generation {}); nothing to do\n",
        config.db_path, done, task.generations, cmaes.evaluations(), cmaes.best_fitness(),
        cmaes.best_generation() + 1);
    if (!config.out_path.empty()) WriteBestSet(config.db_path, config.out_path);
    return summary;
  }

  const double sim_s = SimulatedSecondsPerTrial(task) * task.trials;
  const double deadline = config.deadline_s > 0 ? config.deadline_s : 60.0 + 4.0 * sim_s;
  log << fmt::format(
      "learn: task {} ({}{}), reward {}{}, policy {}, learning the {} set from {}; {} keys; "
      "population {}, generations {}, trials {}, seed {}, profile {}; ground truth given to the "
      "agent; {} simulated s per evaluation, deadline {:.0f} s; store {}\n",
      task.name, TaskScenarioName(task.scenario),
      task.course ? ", " + task.course->label : std::string(), RewardRuleName(task.reward),
      task.reward == RewardRule::kModified ? " (" + weighting_name + " weights)" : std::string(),
      agent::behavior::TaskPolicyName(task.policy), RoleName(task.role), start.meta.name,
      task.parameters.size(), task.population, task.generations, task.trials, task.seed,
      profile_name, sim_s, deadline, config.db_path);
  if (done > 0) log << fmt::format("learn: resuming after generation {}\n", done);

  exec::RunnerConfig runner_config;
  runner_config.jobs = config.jobs;
  runner_config.default_deadline_s = deadline;
  runner_config.max_attempts = config.max_attempts;
  runner_config.stop = config.stop;
  runner_config.record_problem = [](const exec::WorkerJob& job, std::string_view record) {
    try {
      const auto r = RecordFromJson(json::parse(record));
      if (r.index != static_cast<int>(job.tag))
        return fmt::format("record answers candidate {}, not {}", r.index, job.tag);
      return std::string();
    } catch (const std::exception& e) {
      return fmt::format("unusable record: {}", e.what());
    }
  };
  runner_config.job_name = "holowalk-learn";
  runner_config.results_dir = exec::ResultsDir(config.backend, config.db_path);
  runner_config.ledger = true;  // Slurm: a resume waits for the evaluations still queued or running
  runner_config.status = [&log](const std::string& line) { log << line << "\n"; };
  if (config.backend.backend == exec::Backend::kSlurm)
    log << fmt::format("learn: evaluations run on Slurm, one array job per generation{}; "
                       "results in {}\n",
                       config.backend.slurm.max_running > 0
                           ? fmt::format(" (at most {} running)", config.backend.slurm.max_running)
                           : std::string(),
                       runner_config.results_dir);

  exec::ProgressConfig progress_config;
  progress_config.unit = "evaluations";
  exec::ProgressPrinter progress(
      log,
      exec::Progress(static_cast<size_t>(task.generations) * task.population,
                     static_cast<size_t>(done) * task.population,
                     exec::ProgressPrinter::SteadyClock()(), progress_config),
      exec::ProgressPrinter::SteadyClock(), config.progress_interval_s);

  for (int g = done; g < task.generations; ++g) {
    const auto wall_start = std::chrono::steady_clock::now();
    const auto candidates = cmaes.Ask();
    std::vector<EvaluationJob> jobs;
    std::vector<exec::WorkerJob> worker_jobs;
    for (size_t i = 0; i < candidates.size(); ++i) {
      EvaluationJob job;
      job.task = task_ref;
      job.task_hash = task.content_hash;
      job.values = NamedValues(task, candidates[i]);
      job.seed = CandidateSeed(task.seed, g, static_cast<int>(i));
      job.trials = task.trials;
      job.profile = config.profile;
      job.weights = weights;
      job.generation = g;
      job.index = static_cast<int>(i);
      jobs.push_back(job);
      std::string stdin_text = JobToJson(job, task).dump();
      // Flag overrides the worker must apply too: the start set.
      worker_jobs.push_back(exec::WorkerJob{config.worker_argv, std::move(stdin_text), 0.0, i});
    }
    std::vector<EvaluationRecord> records(candidates.size());
    std::vector<int> attempts(candidates.size(), 0);
    int failed = 0;
    const auto on_result = [&](const exec::JobResult& result) {
      attempts[result.index] = result.attempts;
      const auto& job = jobs[result.index];
      if (result.status == exec::JobStatus::kOk) {
        records[result.index] = RecordFromJson(json::parse(result.record));
      } else if (result.status == exec::JobStatus::kFailed && result.exit_code == 2) {
        // A usage error in a worker is the run's configuration, not this candidate: stop.
        throw core::UsageError("learn: the worker refused candidate {} of generation {}: {}",
                               result.index, g + 1, result.stderr_tail);
      } else if (result.status != exec::JobStatus::kCancelled) {
        ++failed;
        const std::string why = result.failures.empty()
                                    ? std::string(exec::JobStatusName(result.status))
                                    : core::Join(result.failures, "; ");
        log << fmt::format(
            "learn: generation {} candidate {} failed ({}); scored as falling on "
            "every segment\n",
            g + 1, result.index, why);
        if (!result.stderr_tail.empty()) log << "  worker stderr: " << result.stderr_tail << "\n";
        records[result.index] = AllFallenRecord(task, job, "failed", why);
      }
      progress.Add();
    };
    exec::RunnerConfig generation_config = runner_config;
    generation_config.key_prefix = fmt::format("gen-{}-cand-", g);
    const exec::PoolSummary pool_summary =
        exec::MakeRunner(config.backend, generation_config)->Run(worker_jobs, on_result);
    if (pool_summary.stopped) {
      summary.interrupted = true;
      log << fmt::format(
          "learn: interrupted in generation {}; its evaluations are dropped. Run the same "
          "command to resume from generation {}\n",
          g + 1, g + 1);
      fill_best();
      return summary;
    }

    // Fitness and next reward weights.
    std::vector<double> fitnesses;
    std::optional<RewardWeightUpdate> update;
    if (task.reward == RewardRule::kModified) {
      std::vector<CandidateRewards> rewards;
      for (const auto& r : records) rewards.push_back(r.rewards);
      auto scored = ScoreGeneration(task.weighting, weights, rewards);
      fitnesses = scored.fitnesses;
      update = scored.update;
    } else {
      for (const auto& r : records) fitnesses.push_back(r.fitness);
    }
    cmaes.Tell(fitnesses);
    const RewardWeights next = update ? update->next : weights;

    double best = -std::numeric_limits<double>::infinity(), mean = 0;
    int invalid = 0, physics = 0;
    for (size_t i = 0; i < records.size(); ++i) {
      best = std::max(best, fitnesses[i]);
      mean += fitnesses[i] / static_cast<double>(records.size());
      invalid += records[i].status == "invalid" ? 1 : 0;
      physics += records[i].physics_failures > 0 ? 1 : 0;
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

    {
      core::Transaction tx(db);
      db.Run(
          "INSERT INTO learn_generation (generation, cmaes_state, weights_fw, weights_bw, "
          "weights_sw, next_fw, next_bw, next_sw, recorded_fw, recorded_bw, recorded_sw, "
          "best_fitness, mean_fitness, best_so_far_fitness, best_so_far_generation, "
          "best_so_far_values, sigma, evaluations, failed, invalid, physics, wall_s, "
          "committed_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
          "?, ?)",
          g, cmaes.Serialize(), weights.forward, weights.backward, weights.sideways, next.forward,
          next.backward, next.sideways,
          update ? std::optional<double>(update->recorded.forward) : std::nullopt,
          update ? std::optional<double>(update->recorded.backward) : std::nullopt,
          update ? std::optional<double>(update->recorded.sideways) : std::nullopt, best, mean,
          cmaes.best_fitness(), cmaes.best_generation(),
          json(NamedValues(task, cmaes.best_candidate())).dump(), cmaes.sigma(),
          cmaes.evaluations(), failed, invalid, physics, wall_s, NowUtc());
      auto insert = db.Prepare(
          "INSERT INTO learn_candidate (generation, idx, seed, status, fitness, record_fitness, "
          "forward_m, backward_m, sideways_m, negative, falls, physics_failures, attempts, "
          "values_json, record) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
      for (size_t i = 0; i < records.size(); ++i) {
        const auto& r = records[i];
        insert.BindAll(g, static_cast<int64_t>(i), jobs[i].seed, r.status, fitnesses[i], r.fitness,
                       r.rewards.directional.forward_m, r.rewards.directional.backward_m,
                       r.rewards.directional.sideways_m, r.rewards.negative, r.falls,
                       r.physics_failures, attempts[i], json(*jobs[i].values).dump(),
                       RecordToJson(r).dump());
        insert.Run();
        insert.Reset();
      }
      tx.Commit();
    }
    weights = next;
    log << fmt::format(
        "learn: generation {}/{}: best {:.4g}, mean {:.4g}, best so far {:.4g} (generation {}), "
        "sigma {:.3g}{}{}{}, {:.1f} s\n",
        g + 1, task.generations, best, mean, cmaes.best_fitness(), cmaes.best_generation() + 1,
        cmaes.sigma(), update ? fmt::format(", next weights {}", update->next) : std::string(),
        failed ? fmt::format(", {} failed", failed) : std::string(),
        invalid ? fmt::format(", {} invalid", invalid) : std::string(), wall_s);
    if (config.kill_after_generations && g + 1 == *config.kill_after_generations) {
      log.flush();
      std::raise(SIGKILL);  // testing hook: an interruption between generations
    }
    if (const auto reason = cmaes.StopReason(); !reason.empty()) {
      log << fmt::format("learn: CMA-ES cannot usefully go on ({}); stopping after generation {}\n",
                         reason, g + 1);
      db.Run("UPDATE learn_run SET generations = ? WHERE id = 1", g + 1);
      break;
    }
  }
  fill_best();
  log << fmt::format(
      "learn: done: {} generations, {} evaluations, best fitness {:.6g} "
      "(generation {})\n",
      cmaes.generation(), cmaes.evaluations(), cmaes.best_fitness(), cmaes.best_generation() + 1);
  if (!config.out_path.empty()) WriteBestSet(config.db_path, config.out_path);
  return summary;
}

void WriteBestSet(const std::string& db_path, const std::string& out_path) {
  core::DatabaseOptions options;
  options.read_only = true;
  core::Database db(db_path, options);
  auto q = db.Prepare("SELECT task_text, task_origin, start_set, task FROM learn_run WHERE id = 1");
  if (!q.Step()) throw core::RuntimeError("{}: no learning run stored", db_path);
  const Task task = ParseTask(q.ColumnText(0), q.ColumnText(1));
  const std::string start_name = q.ColumnText(2);
  auto g = db.Prepare(
      "SELECT best_so_far_values FROM learn_generation ORDER BY generation DESC LIMIT 1");
  if (!g.Step()) throw core::RuntimeError("{}: no generation committed yet", db_path);
  const auto values_json = json::parse(g.ColumnText(0));
  std::vector<double> values;
  for (const auto& key : task.Keys()) values.push_back(values_json.at(key).get<double>());
  ParameterSet set;
  set.walk = ApplyCandidate(task, LoadParameterSet(start_name).walk, values);
  set.meta.name = std::filesystem::path(out_path).stem().string();
  set.meta.description = fmt::format("Learned on task {} (holowalk learn)", task.name);
  set.meta.source = fmt::format("holowalk learn, store {}", db_path);
  set.meta.provenance = Provenance(db);
  const std::string text = SaveParameterSet(set);
  const std::string tmp = out_path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw core::UsageError("cannot write --out file `{}`", out_path);
    out << text;
  }
  std::filesystem::rename(tmp, out_path);
}

}  // namespace params
