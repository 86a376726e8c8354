// `holowalk bench physics|game|learn`: timing benches that print ratios against a baseline run
// in the same invocation (DESIGN 9). This file creates the `bench` command (registrar order 60)
// and its `physics` sub-subcommand. `game` and `learn` are added from their owners' own files
// with a registrar of a later order (61, 62) that finds the command on the root:
//   auto* bench = root.get_subcommand("bench");
//   auto* game = bench->add_subcommand("game", "...");

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/flag_ranges.h"
#include "core/error.h"
#include "referee/physics_bench.h"
#include "referee/physics_profile.h"

namespace app {

namespace {

struct PhysicsBenchOptions {
  double seconds = 5.0;
  int repeats = 3;
  std::vector<std::string> scenarios = {"S1W", "S18W", "PILEC"};
  std::string profile = "both";
  uint64_t seed = 1;
  bool show_profile = false;
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Summary {
  double rtf = 0;      ///< median over repeats, wall clock
  double cpu_rtf = 0;  ///< median over repeats, process CPU time
  int standing = 0;
  int robots = 0;
  bool failed = false;
  std::string failure;
};

Summary RunRepeats(referee::bench::Scenario scenario, referee::PhysicsProfileKind profile,
                   const PhysicsBenchOptions& o) {
  std::vector<double> rtfs, cpu_rtfs;
  Summary s;
  for (int r = 0; r < o.repeats; ++r) {
    const auto result = referee::bench::RunScenario(scenario, profile, o.seconds, o.seed);
    rtfs.push_back(result.rtf());
    cpu_rtfs.push_back(result.cpu_rtf());
    s.standing = result.standing;
    s.robots = result.robots;
    if (result.failed) {
      s.failed = true;
      s.failure = result.failure;
    }
  }
  s.rtf = Median(rtfs);
  s.cpu_rtf = Median(cpu_rtfs);
  return s;
}

void RunPhysicsBench(const PhysicsBenchOptions& o) {
  if (o.seconds <= 0) throw core::UsageError("--seconds {} must be positive", o.seconds);
  if (o.repeats < 1) throw core::UsageError("--repeats {} must be at least 1", o.repeats);
  if (o.profile != "both") referee::ProfileByName(o.profile);  // validates
  std::vector<referee::bench::Scenario> scenarios;
  for (const auto& name : o.scenarios) scenarios.push_back(referee::bench::ScenarioByName(name));

  if (o.show_profile) {
    fmt::print("# physics profiles (faithful = SimSpark 2011; fast = default)\n");
    for (const auto& e : referee::ProfileTable()) {
      fmt::print("{:<34} faithful: {}\n{:<34} fast:     {}\n{:<34} reason:   {}\n", e.key,
                 e.faithful, "", e.fast, "", e.reason);
    }
    fmt::print("\n");
  }
  fmt::print("# bench physics: {} s simulated per run, median of {} runs, seed {}\n", o.seconds,
             o.repeats, o.seed);
  fmt::print(
      "# RTF = simulated s / wall s (cpu: / process CPU s, robust on a loaded machine);\n"
      "# standing = torso upright (z axis > 0.8) at 0.30-0.45 m, at the end of the run\n");
  fmt::print("{:<8} {:>13} {:>9} {:>10} {:>13} {:>9} {:>10} {:>17} {:>13}\n", "scenario",
             "faithful RTF", "fast RTF", "fast/faith", "faithful cpu", "fast cpu", "fast/faith",
             "faithful standing", "fast standing");
  for (const auto scenario : scenarios) {
    Summary faithful, fast;
    const bool run_faithful = o.profile != "fast", run_fast = o.profile != "faithful";
    if (run_faithful) faithful = RunRepeats(scenario, referee::PhysicsProfileKind::kFaithful, o);
    if (run_fast) fast = RunRepeats(scenario, referee::PhysicsProfileKind::kFast, o);
    auto rtf = [](bool ran, double value) {
      return ran ? fmt::format("{:.2f}", value) : std::string("-");
    };
    auto standing = [](bool ran, const Summary& s) {
      return ran ? fmt::format("{}/{}{}", s.standing, s.robots, s.failed ? " FAILED" : "")
                 : std::string("-");
    };
    auto ratio = [&](double fast_value, double faithful_value) {
      return run_faithful && run_fast && faithful_value > 0
                 ? fmt::format("{:.2f}x", fast_value / faithful_value)
                 : std::string("-");
    };
    fmt::print("{:<8} {:>13} {:>9} {:>10} {:>13} {:>9} {:>10} {:>17} {:>13}\n",
               referee::bench::ScenarioName(scenario), rtf(run_faithful, faithful.rtf),
               rtf(run_fast, fast.rtf), ratio(fast.rtf, faithful.rtf),
               rtf(run_faithful, faithful.cpu_rtf), rtf(run_fast, fast.cpu_rtf),
               ratio(fast.cpu_rtf, faithful.cpu_rtf), standing(run_faithful, faithful),
               standing(run_fast, fast));
    for (const Summary* s : {&faithful, &fast}) {
      if (s->failed) fmt::print(stderr, "  {}\n", s->failure);
    }
    std::fflush(stdout);
  }
}

void AddBench(CLI::App& root) {
  auto* bench = root.add_subcommand("bench", "Timing benches: physics, game, learn (ratios against the faithful profile in the same run)");
  bench->require_subcommand(1);

  static PhysicsBenchOptions options;
  auto* physics = bench->add_subcommand(
      "physics",
      "Real-time factor of the physics profiles on S1W, S18W and PILEC, fast vs "
      "faithful in the same run");
  physics->add_option("--seconds", options.seconds, "Simulated seconds per run")
      ->capture_default_str()
      ->check(InRange(0.02, 3600, "s", "simulated time per run"));
  physics->add_option("--repeats", options.repeats, "Runs per scenario and profile (median)")
      ->capture_default_str()
      ->check(InRange(1, 1000, "", "runs per scenario and profile"));
  physics->add_option("--scenario", options.scenarios, "Scenarios: S1W, S18W, PILEC")
      ->capture_default_str();
  physics->add_option("--profile", options.profile, "both, fast or faithful")
      ->capture_default_str();
  physics->add_option("--seed", options.seed, "Run seed")->capture_default_str();
  physics->add_flag("--show-profile", options.show_profile,
                    "Print the pinned profile values and their reasons first");
  physics->callback([] { RunPhysicsBench(options); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/60, AddBench);

}  // namespace app
