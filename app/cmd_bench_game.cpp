// `holowalk bench game`: a fixed-seed 9 vs 9 game of 60 simulated seconds (two halves of 30 s)
// in both physics profiles in the same run (faithful is the baseline, DESIGN 9), printing the
// real-time factors, the share of time in physics, agents and rules, and a result hash
// (World::StateHash at the end, the game state and the score).

#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/flag_ranges.h"
#include "core/error.h"
#include "params/agent_def.h"
#include "referee/game.h"
#include "referee/physics_profile.h"

namespace app {
namespace {

struct BenchGameOptions {
  std::string left = "Initial";
  std::string right = "Initial";
  uint64_t seed = 1;
  double seconds = 60.0;
  std::string profile = "both";
};

void RunBenchGame(const BenchGameOptions& o) {
  if (!(o.seconds > 0)) throw core::UsageError("--seconds {} must be positive", o.seconds);
  if (o.profile != "both") referee::ProfileByName(o.profile);
  const auto left = params::LoadAgentDefinition(o.left);
  const auto right = params::LoadAgentDefinition(o.right);
  fmt::print("# bench game: {} vs {}, 9 vs 9, 2 x {:g} s game time, seed {}\n", left.name,
             right.name, o.seconds / 2, o.seed);
  fmt::print("# RTF = simulated s / wall s; shares of the cycle loop's wall time; physics "
             "includes percept building\n");
  fmt::print("{:<9} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>18} {}\n", "profile", "RTF", "wall s",
             "physics", "agents", "rules", "score", "result hash", "status");
  double faithful_rtf = 0;
  for (const auto kind : {referee::PhysicsProfileKind::kFaithful, referee::PhysicsProfileKind::kFast}) {
    if (o.profile != "both" && referee::ProfileByName(o.profile) != kind) continue;
    referee::GameConfig config;
    config.profile = kind;
    config.seed = o.seed;
    config.half_seconds = o.seconds / 2;
    const auto r = referee::RunGame(config, params::TeamFor(left, left.name + "-L"),
                                    params::TeamFor(right, right.name + "-R"));
    const double rtf = r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0;
    const auto& t = r.telemetry;
    const double loop = t.loop_s > 0 ? t.loop_s : 1.0;
    fmt::print("{:<9} {:>8.2f} {:>8.1f} {:>7.0f}% {:>7.0f}% {:>7.1f}% {:>3}:{:<3} {:>18} {}", referee::ProfileName(kind),
               rtf, r.wall_s, 100 * t.physics_s / loop, 100 * t.agents_s / loop,
               100 * t.rules_s / loop, r.score_left, r.score_right,
               fmt::format("{:016x}", r.result_hash), r.aborted ? "ABORTED: " + r.error : "ok");
    if (kind == referee::PhysicsProfileKind::kFaithful) faithful_rtf = rtf;
    if (kind == referee::PhysicsProfileKind::kFast && faithful_rtf > 0)
      fmt::print("  ({:.2f}x faithful)", rtf / faithful_rtf);
    fmt::print("\n");
    std::fflush(stdout);
  }
}

void AddBenchGame(CLI::App& root) {
  CLI::App* bench = root.get_subcommand("bench");
  static BenchGameOptions options;
  auto* cmd = bench->add_subcommand(
      "game", "A fixed-seed 9 vs 9 game of 60 simulated seconds, faithful and fast in the same run");
  cmd->add_option("--left", options.left, "Left agent")->capture_default_str();
  cmd->add_option("--right", options.right, "Right agent")->capture_default_str();
  cmd->add_option("--seed", options.seed, "Run seed")->capture_default_str();
  cmd->add_option("--seconds", options.seconds, "Simulated game seconds (two halves)")
      ->capture_default_str()
      ->check(InRange(0.04, 7200, "s", "two halves of game time"));
  cmd->add_option("--profile", options.profile, "both, fast or faithful")->capture_default_str();
  cmd->callback([] { RunBenchGame(options); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/61, AddBenchGame);

}  // namespace app
