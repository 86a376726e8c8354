// holowalk bench learn: learning evaluations per core-minute, faithful (the baseline) and fast
// in the same invocation (DESIGN 9). Each evaluation is one in-process run of the task (by
// default goToTarget on course v1 with the task's start set, one trial), one at a time on one
// core, so the figure is per core: a pool of N workers does about N times as many.

#include <fmt/format.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/flag_ranges.h"
#include "core/error.h"
#include "core/random.h"
#include "params/evaluation.h"
#include "params/parameter_set.h"
#include "params/task.h"
#include "referee/physics_profile.h"

namespace app {
namespace {

struct BenchLearnOptions {
  std::string task = "goToTarget";
  int evaluations = 2;
  uint64_t seed = 1;
  std::string profile = "both";
};

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct ProfileTiming {
  double wall_s = 0;
  double cpu_s = 0;
  double simulated_s = 0;
  double mean_fitness = 0;
  int falls = 0;
  int physics_failures = 0;
};

ProfileTiming TimeProfile(const params::Task& task, referee::PhysicsProfileKind profile,
                          const BenchLearnOptions& o) {
  const auto start = params::LoadParameterSet(task.start_set);
  ProfileTiming timing;
  for (int i = 0; i < o.evaluations; ++i) {
    params::EvaluationJob job;
    job.task = task.origin;
    job.values = params::NamedValues(task, params::CandidateVector(task, start.walk));
    job.seed = core::DeriveSeed(o.seed, static_cast<uint64_t>(i));
    job.trials = 1;
    job.profile = profile;
    job.index = i;
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = ThreadCpuSeconds();
    const auto record = params::Evaluate(task, job);
    timing.cpu_s += ThreadCpuSeconds() - cpu0;
    timing.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    timing.simulated_s += record.simulated_s;
    timing.mean_fitness += record.fitness / o.evaluations;
    timing.falls += record.falls;
    timing.physics_failures += record.physics_failures;
  }
  return timing;
}

void RunBenchLearn(const BenchLearnOptions& o) {
  if (o.evaluations < 1)
    throw core::UsageError("--evaluations {} must be at least 1", o.evaluations);
  if (o.profile != "both") referee::ProfileByName(o.profile);
  const auto task = params::LoadTask(o.task);
  fmt::print(
      "# bench learn: task {} ({}), start set {}, {} evaluation{} of 1 trial per profile, "
      "one core, seed {}\n",
      task.name,
      task.course ? task.course->label : std::string(params::TaskScenarioName(task.scenario)),
      task.start_set, o.evaluations, o.evaluations == 1 ? "" : "s", o.seed);
  fmt::print(
      "# evals/core-min = 60 / (CPU s per evaluation on this thread); wall time shown too\n");
  fmt::print("{:<9} {:>11} {:>12} {:>14} {:>9} {:>12} {:>7} {:>9}\n", "profile", "cpu s/eval",
             "wall s/eval", "evals/core-min", "CPU RTF", "mean fitness", "falls", "physics");
  std::fflush(stdout);
  double faithful_rate = 0;
  for (const auto kind :
       {referee::PhysicsProfileKind::kFaithful, referee::PhysicsProfileKind::kFast}) {
    if (o.profile != "both" && referee::ProfileByName(o.profile) != kind) continue;
    const auto t = TimeProfile(task, kind, o);
    const double per_eval = t.cpu_s / o.evaluations;
    const double rate = 60.0 / per_eval;
    if (kind == referee::PhysicsProfileKind::kFaithful) faithful_rate = rate;
    fmt::print("{:<9} {:>11.2f} {:>12.2f} {:>14.2f} {:>9.1f} {:>12.4g} {:>7} {:>9}{}\n",
               referee::ProfileName(kind), per_eval, t.wall_s / o.evaluations, rate,
               t.simulated_s / t.cpu_s, t.mean_fitness, t.falls, t.physics_failures,
               kind == referee::PhysicsProfileKind::kFast && faithful_rate > 0
                   ? fmt::format("   fast/faithful {:.2f}x", rate / faithful_rate)
                   : std::string());
    std::fflush(stdout);
  }
}

void AddBenchLearn(CLI::App& root) {
  auto* bench = root.get_subcommand("bench");
  static BenchLearnOptions o;
  auto* cmd = bench->add_subcommand(
      "learn", "Learning evaluations per core-minute (goToTarget), faithful and fast in one run");
  cmd->add_option("--task", o.task, "Task to evaluate")->capture_default_str();
  cmd->add_option("--evaluations", o.evaluations, "Evaluations per profile")->capture_default_str()
      ->check(InRange(1, 10000, "", "evaluations per profile"));
  cmd->add_option("--seed", o.seed, "Seed")->capture_default_str();
  cmd->add_option("--profile", o.profile, "both, fast or faithful")->capture_default_str();
  cmd->callback([] { RunBenchLearn(o); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/62, AddBenchLearn);

}  // namespace app
