#include "params/learn.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/random.h"
#include "core/text.h"
#include "exec/backend.h"
#include "exec/progress.h"
#include "params/evaluation.h"
#include "params/learn_store.h"
#include "params/lookup.h"
#include "params/parameter_set.h"

namespace params {

namespace {

using nlohmann::json;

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

namespace {

// Everything a run needs that the flags and files decide; built, and so checked, before the
// store is opened.
struct LearnPlan {
  Task task;
  ParameterSet start;
  CmaesConfig cmaes;
  FixedSets fixed;
  std::string task_ref;   ///< the task as workers are given it
  double sim_s = 0;       ///< simulated seconds of one evaluation
  double deadline_s = 0;  ///< per evaluation attempt
  LearnRunRecord run;     ///< the learn_run row of this run
};

// The --out file is written at the end: its folder must exist now.
void CheckOutPath(const std::string& out_path) {
  if (out_path.empty()) return;
  const auto dir = std::filesystem::absolute(out_path).parent_path();
  if (!std::filesystem::is_directory(dir))
    throw core::UsageError("--out `{}`: the folder {} does not exist", out_path, dir.string());
}

LearnRunRecord RunRecord(const LearnConfig& config, const Task& task, const ParameterSet& start) {
  LearnRunRecord r;
  r.task = task.name;
  r.task_origin = task.origin;
  r.task_hash = task.content_hash;
  r.task_text = ReadFile(task.origin);
  if (task.course) r.course = task.course->label;
  if (task.course) r.course_hash = task.course->content_hash;
  r.scenario = std::string(TaskScenarioName(task.scenario));
  r.reward = std::string(RewardRuleName(task.reward));
  r.weighting = std::string(RewardWeightingName(task.weighting));
  r.policy = std::string(agent::behavior::TaskPolicyName(task.policy));
  r.role = std::string(RoleName(task.role));
  r.start_set = task.start_set;
  r.start_hash = start.content_hash;
  r.keys = core::Join(task.Keys(), ",");
  r.population = task.population;
  r.generations = task.generations;
  r.trials = task.trials;
  r.seed = task.seed;
  r.profile = std::string(referee::ProfileName(config.profile));
  r.build = config.build;
  r.created_at = NowUtc();
  return r;
}

LearnPlan PlanRun(const LearnConfig& config) {
  if (config.worker_argv.empty()) throw core::RuntimeError("learn: no worker command configured");
  exec::CheckBackendOptions(config.backend);
  CheckOutPath(config.out_path);
  LearnPlan plan{ResolveTask(config), {}, {}, {}, config.task, 0, 0, {}};
  plan.start = LoadParameterSet(plan.task.start_set);
  plan.cmaes = CmaesConfigFor(plan.task, plan.start.walk);
  TaskSets(plan.task, plan.start.walk);  // the fixed sets must load here, not fail in every worker
  for (const auto& [role, name] : plan.task.fixed)
    plan.fixed[role] = {name, LoadParameterSet(name).content_hash};
  // The worker gets the task by absolute path when it is a file, so it finds the same one.
  if (LooksLikePath(plan.task_ref))
    plan.task_ref = std::filesystem::absolute(plan.task_ref).string();
  plan.sim_s = SimulatedSecondsPerTrial(plan.task) * plan.task.trials;
  plan.deadline_s = config.deadline_s > 0 ? config.deadline_s : 60.0 + 4.0 * plan.sim_s;
  plan.run = RunRecord(config, plan.task, plan.start);
  return plan;
}

// A new store gets the run; a store holding one resumes it if it is the same run.
void OpenRun(LearnStore& store, const LearnPlan& plan, std::ostream& log) {
  for (const auto& line : store.MigrateHashes(plan.task, plan.start))
    log << fmt::format("learn: {}: migrated the recorded {} (canonical content hashes)\n",
                       store.path(), line);
  const auto stored = store.Run();
  if (!stored) return store.CreateRun(plan.run, plan.fixed);
  const auto differ = store.ResumeConflicts(plan.run, plan.fixed);
  if (!differ.empty())
    throw core::UsageError(
        "{} holds a different learning run ({}); resume it with its own settings or use "
        "another --db",
        store.path(), core::Join(differ, "; "));
  if (store.LacksFixedSets(plan.fixed)) {
    std::vector<std::string> names;
    for (const auto& [role, set] : plan.fixed) names.push_back(role + " = " + set.name);
    log << fmt::format(
        "learn: {} started before holowalk recorded the fixed sets; recording today's ({})\n",
        store.path(), core::Join(names, ", "));
    store.RecordFixedSets(plan.fixed);
  }
  if (stored->generations != plan.task.generations)
    store.SetPlannedGenerations(plan.task.generations);
}

// The optimiser and reward weights after the last committed generation (or at the start).
struct LearnState {
  Cmaes cmaes;
  RewardWeights weights = InitialRewardWeights();
  int done = 0;
};

LearnState Restore(LearnStore& store, const LearnPlan& plan) {
  LearnState state{Cmaes(plan.cmaes)};
  const auto checkpoint = store.LastCheckpoint();
  if (!checkpoint) return state;
  state.done = checkpoint->generations_done;
  state.cmaes = Cmaes::Deserialize(checkpoint->cmaes_state);
  state.weights = checkpoint->next;
  if (state.cmaes.generation() != state.done)
    throw core::RuntimeError("{}: the optimiser state of generation {} says {} generations",
                             store.path(), state.done, state.cmaes.generation());
  return state;
}

void FillBest(LearnSummary& summary, const Cmaes& cmaes) {
  summary.generations_done = cmaes.generation();
  summary.evaluations = cmaes.evaluations();
  summary.best_fitness = cmaes.best_fitness();
  summary.best_generation = cmaes.best_generation();
  summary.best_values = cmaes.best_candidate();
}

void LogStart(std::ostream& log, const LearnPlan& plan, const LearnConfig& config, int done) {
  const Task& task = plan.task;
  log << fmt::format(
      "learn: task {} ({}{}), reward {}{}, policy {}, learning the {} set from {}; {} keys; "
      "population {}, generations {}, trials {}, seed {}, profile {}; ground truth given to the "
      "agent; {} simulated s per evaluation, deadline {:.0f} s; store {}\n",
      task.name, TaskScenarioName(task.scenario),
      task.course ? ", " + task.course->label : std::string(), RewardRuleName(task.reward),
      task.reward == RewardRule::kModified ? " (" + plan.run.weighting + " weights)"
                                           : std::string(),
      agent::behavior::TaskPolicyName(task.policy), RoleName(task.role), plan.start.meta.name,
      task.parameters.size(), task.population, task.generations, task.trials, task.seed,
      plan.run.profile, plan.sim_s, plan.deadline_s, config.db_path);
  if (done > 0) log << fmt::format("learn: resuming after generation {}\n", done);
  if (config.backend.backend == exec::Backend::kSlurm)
    log << fmt::format("learn: evaluations run on Slurm, one array job per generation{}; "
                       "results in {}\n",
                       config.backend.slurm.max_running > 0
                           ? fmt::format(" (at most {} running)", config.backend.slurm.max_running)
                           : std::string(),
                       exec::ResultsDir(config.backend, config.db_path));
}

// A record that does not parse or answers another candidate is an infrastructure failure (the
// back-end retries it).
std::string RecordProblem(const exec::WorkerJob& job, std::string_view record) {
  try {
    const auto r = RecordFromJson(json::parse(record));
    if (r.index != static_cast<int>(job.tag))
      return fmt::format("record answers candidate {}, not {}", r.index, job.tag);
    return std::string();
  } catch (const std::exception& e) {
    return fmt::format("unusable record: {}", e.what());
  }
}

// What every generation asks of the back-end.
exec::RunnerConfig RunnerConfigFor(const LearnConfig& config, const LearnPlan& plan,
                                   std::ostream& log) {
  exec::RunnerConfig c;
  c.jobs = config.jobs;
  c.default_deadline_s = plan.deadline_s;
  c.max_attempts = config.max_attempts;
  c.record_problem = RecordProblem;
  c.stop = config.stop;
  c.job_name = "holowalk-learn";
  c.results_dir = exec::ResultsDir(config.backend, config.db_path);
  c.ledger = true;  // Slurm: a resume waits for the evaluations still queued or running
  c.status = [&log](const std::string& line) { log << line << "\n"; };
  return c;
}

// One generation's evaluation jobs: each candidate's values, seed and the weights in use.
struct GenerationJobs {
  std::vector<EvaluationJob> jobs;
  std::vector<exec::WorkerJob> worker_jobs;
};

GenerationJobs MakeJobs(const LearnPlan& plan, const LearnConfig& config,
                        const std::vector<std::vector<double>>& candidates, int g,
                        const RewardWeights& weights) {
  GenerationJobs out;
  for (size_t i = 0; i < candidates.size(); ++i) {
    EvaluationJob job;
    job.task = plan.task_ref;
    job.task_hash = plan.task.content_hash;
    job.values = NamedValues(plan.task, candidates[i]);
    job.seed = CandidateSeed(plan.task.seed, g, static_cast<int>(i));
    job.trials = plan.task.trials;
    job.profile = config.profile;
    job.weights = weights;
    job.generation = g;
    job.index = static_cast<int>(i);
    out.jobs.push_back(job);
    out.worker_jobs.push_back(
        exec::WorkerJob{config.worker_argv, JobToJson(job, plan.task).dump(), 0.0, i});
  }
  return out;
}

// The records of one generation's evaluations; a candidate whose evaluation failed for
// infrastructure reasons scores as falling on every segment (DESIGN 6.4).
struct Evaluated {
  std::vector<EvaluationRecord> records;
  std::vector<int> attempts;
  int failed = 0;
  bool stopped = false;  ///< the stop flag ended the generation
};

Evaluated Evaluate(const GenerationJobs& jobs, const LearnPlan& plan, const LearnConfig& config,
                   exec::RunnerConfig runner, int g, exec::ProgressPrinter& progress,
                   std::ostream& log) {
  Evaluated out{std::vector<EvaluationRecord>(jobs.jobs.size()),
                std::vector<int>(jobs.jobs.size(), 0), 0, false};
  const auto on_result = [&](const exec::JobResult& result) {
    out.attempts[result.index] = result.attempts;
    if (result.status == exec::JobStatus::kOk) {
      out.records[result.index] = RecordFromJson(json::parse(result.record));
    } else if (result.status == exec::JobStatus::kFailed && result.exit_code == 2) {
      // A usage error in a worker is the run's configuration, not this candidate: stop.
      throw core::UsageError("learn: the worker refused candidate {} of generation {}: {}",
                             result.index, g + 1, result.stderr_tail);
    } else if (result.status != exec::JobStatus::kCancelled) {
      ++out.failed;
      const std::string why = result.failures.empty()
                                  ? std::string(exec::JobStatusName(result.status))
                                  : core::Join(result.failures, "; ");
      log << fmt::format(
          "learn: generation {} candidate {} failed ({}); scored as falling on every segment\n",
          g + 1, result.index, why);
      if (!result.stderr_tail.empty()) log << "  worker stderr: " << result.stderr_tail << "\n";
      out.records[result.index] = AllFallenRecord(plan.task, jobs.jobs[result.index], "failed", why);
    }
    progress.Add();
  };
  runner.key_prefix = fmt::format("gen-{}-cand-", g);
  out.stopped = exec::MakeRunner(config.backend, runner)->Run(jobs.worker_jobs, on_result).stopped;
  return out;
}

// Fitness of every candidate and, for the modified task, the next reward weights.
struct Scored {
  std::vector<double> fitnesses;
  std::optional<RewardWeightUpdate> update;
};

Scored Score(const Task& task, const RewardWeights& weights,
             const std::vector<EvaluationRecord>& records) {
  Scored out;
  if (task.reward != RewardRule::kModified) {
    for (const auto& r : records) out.fitnesses.push_back(r.fitness);
    return out;
  }
  std::vector<CandidateRewards> rewards;
  for (const auto& r : records) rewards.push_back(r.rewards);
  auto scored = ScoreGeneration(task.weighting, weights, rewards);
  out.fitnesses = scored.fitnesses;
  out.update = scored.update;
  return out;
}

GenerationRecord GenerationRow(const LearnPlan& plan, const Cmaes& cmaes, int g,
                               const RewardWeights& weights, const Scored& scored,
                               const Evaluated& evaluated, double wall_s) {
  GenerationRecord r;
  r.generation = g;
  r.cmaes_state = cmaes.Serialize();
  r.used = weights;
  r.next = scored.update ? scored.update->next : weights;
  if (scored.update) r.recorded = scored.update->recorded;
  r.best_fitness = -std::numeric_limits<double>::infinity();
  const auto& records = evaluated.records;
  for (size_t i = 0; i < records.size(); ++i) {
    r.best_fitness = std::max(r.best_fitness, scored.fitnesses[i]);
    r.mean_fitness += scored.fitnesses[i] / static_cast<double>(records.size());
    r.invalid += records[i].status == "invalid" ? 1 : 0;
    r.physics += records[i].physics_failures > 0 ? 1 : 0;
  }
  r.best_so_far_fitness = cmaes.best_fitness();
  r.best_so_far_generation = cmaes.best_generation();
  r.best_so_far_values = json(NamedValues(plan.task, cmaes.best_candidate())).dump();
  r.sigma = cmaes.sigma();
  r.evaluations = cmaes.evaluations();
  r.failed = evaluated.failed;
  r.wall_s = wall_s;
  r.committed_at = NowUtc();
  return r;
}

std::vector<CandidateRecord> CandidateRows(const GenerationJobs& jobs, const Scored& scored,
                                           const Evaluated& evaluated) {
  std::vector<CandidateRecord> out;
  for (size_t i = 0; i < evaluated.records.size(); ++i) {
    const auto& r = evaluated.records[i];
    const auto& d = r.rewards.directional;
    out.push_back(CandidateRecord{static_cast<int>(i), jobs.jobs[i].seed, r.status,
                                  scored.fitnesses[i], r.fitness, d.forward_m, d.backward_m,
                                  d.sideways_m, r.rewards.negative, r.falls, r.physics_failures,
                                  evaluated.attempts[i], json(*jobs.jobs[i].values).dump(),
                                  RecordToJson(r).dump()});
  }
  return out;
}

void LogGeneration(std::ostream& log, const GenerationRecord& r, int generations,
                   const Scored& scored) {
  log << fmt::format(
      "learn: generation {}/{}: best {:.4g}, mean {:.4g}, best so far {:.4g} (generation {}), "
      "sigma {:.3g}{}{}{}, {:.1f} s\n",
      r.generation + 1, generations, r.best_fitness, r.mean_fitness, r.best_so_far_fitness,
      r.best_so_far_generation + 1, r.sigma,
      scored.update ? fmt::format(", next weights {}", scored.update->next) : std::string(),
      r.failed ? fmt::format(", {} failed", r.failed) : std::string(),
      r.invalid ? fmt::format(", {} invalid", r.invalid) : std::string(), r.wall_s);
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The generation loop: ask, evaluate, score, tell, commit; until the budget is spent, CMA-ES
// cannot usefully go on, or the stop flag is set.
void RunGenerations(LearnStore& store, LearnState& state, const LearnPlan& plan,
                    const LearnConfig& config, LearnSummary& summary, std::ostream& log) {
  const Task& task = plan.task;
  const exec::RunnerConfig runner = RunnerConfigFor(config, plan, log);
  exec::ProgressConfig progress_config;
  progress_config.unit = "evaluations";
  exec::ProgressPrinter progress(
      log,
      exec::Progress(static_cast<size_t>(task.generations) * task.population,
                     static_cast<size_t>(state.done) * task.population,
                     exec::ProgressPrinter::SteadyClock()(), progress_config),
      exec::ProgressPrinter::SteadyClock(), config.progress_interval_s);
  for (int g = state.done; g < task.generations; ++g) {
    const auto wall_start = std::chrono::steady_clock::now();
    const GenerationJobs jobs = MakeJobs(plan, config, state.cmaes.Ask(), g, state.weights);
    const Evaluated evaluated = Evaluate(jobs, plan, config, runner, g, progress, log);
    if (evaluated.stopped) {
      summary.interrupted = true;
      log << fmt::format(
          "learn: interrupted in generation {}; its evaluations are dropped. Run the same "
          "command to resume from generation {}\n",
          g + 1, g + 1);
      return;
    }
    const Scored scored = Score(task, state.weights, evaluated.records);
    state.cmaes.Tell(scored.fitnesses);
    const GenerationRecord row = GenerationRow(plan, state.cmaes, g, state.weights, scored,
                                               evaluated, SecondsSince(wall_start));
    store.AppendGeneration(row, CandidateRows(jobs, scored, evaluated));
    state.weights = row.next;
    LogGeneration(log, row, task.generations, scored);
    if (const auto reason = state.cmaes.StopReason(); !reason.empty()) {
      log << fmt::format("learn: CMA-ES cannot usefully go on ({}); stopping after generation {}\n",
                         reason, g + 1);
      store.SetPlannedGenerations(g + 1);
      return;
    }
  }
}

}  // namespace

LearnSummary RunLearn(const LearnConfig& config, std::ostream& log) {
  const LearnPlan plan = PlanRun(config);
  LearnStore store = LearnStore::OpenForWriting(config.db_path);
  OpenRun(store, plan, log);
  LearnState state = Restore(store, plan);
  LearnSummary summary;
  summary.generations_total = plan.task.generations;
  summary.resumed_from = state.done;
  FillBest(summary, state.cmaes);
  if (state.done >= plan.task.generations) {
    summary.already_finished = true;
    log << fmt::format(
        "learn: the run in {} is finished: {} of {} generations, {} evaluations, best fitness "
        "{:.6g} (generation {}); nothing to do\n",
        config.db_path, state.done, plan.task.generations, state.cmaes.evaluations(),
        state.cmaes.best_fitness(), state.cmaes.best_generation() + 1);
    if (!config.out_path.empty()) WriteBestSet(config.db_path, config.out_path);
    return summary;
  }
  LogStart(log, plan, config, state.done);
  RunGenerations(store, state, plan, config, summary, log);
  FillBest(summary, state.cmaes);
  if (summary.interrupted) return summary;
  log << fmt::format(
      "learn: done: {} generations, {} evaluations, best fitness {:.6g} (generation {})\n",
      state.cmaes.generation(), state.cmaes.evaluations(), state.cmaes.best_fitness(),
      state.cmaes.best_generation() + 1);
  if (!config.out_path.empty()) WriteBestSet(config.db_path, config.out_path);
  return summary;
}

void WriteBestSet(const std::string& db_path, const std::string& out_path) {
  LearnStore store = LearnStore::OpenForReading(db_path, "--out reads the store `holowalk learn` wrote");
  const LearnRunRecord run = *store.Run();
  const auto generations = store.Generations();
  if (generations.empty()) throw core::RuntimeError("{}: no generation committed yet", db_path);
  const Task task = ParseTask(run.task_text, run.task_origin);
  const auto values_json = json::parse(generations.back().best_so_far_values);
  std::vector<double> values;
  for (const auto& key : task.Keys()) values.push_back(values_json.at(key).get<double>());
  ParameterSet set;
  set.walk = ApplyCandidate(task, LoadParameterSet(run.start_set).walk, values);
  set.meta.name = std::filesystem::path(out_path).stem().string();
  set.meta.description = fmt::format("Learned on task {} (holowalk learn)", task.name);
  set.meta.source = fmt::format("holowalk learn, store {}", db_path);
  set.meta.provenance = store.Provenance();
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
