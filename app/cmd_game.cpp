// holowalk game: one 9 vs 9 game between two agents (DESIGN 6.5, 9). Prints exactly one JSON
// object (the game record, format holowalk-game/1: league/game_record.h) on stdout and a
// one-line summary on stderr; exit 0 also when a physics failure aborted the game
// ("status":"aborted").

#include <algorithm>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/replay_support.h"
#include "app/flag_ranges.h"
#include "referee/limits.h"
#include "core/error.h"
#include "league/game_record.h"
#include "params/agent_def.h"
#include "referee/game.h"
#include "referee/physics_profile.h"

namespace app {
namespace {

struct GameOptions {
  std::string left;
  std::string right;
  uint64_t seed = 1;
  double half_seconds = 300.0;
  std::string profile = "fast";
  ReplayOutput replay;
};

void RunGameCommand(const GameOptions& o) {
  if (!(o.half_seconds > 0))
    throw core::UsageError("--half-seconds {} must be positive", o.half_seconds);
  CheckReplayOutput(o.replay);
  const auto profile = referee::ProfileByName(o.profile);
  const params::AgentDefinition left = params::LoadAgentDefinition(o.left);
  const params::AgentDefinition right = params::LoadAgentDefinition(o.right);

  referee::GameConfig config;
  config.profile = profile;
  config.seed = o.seed;
  config.half_seconds = o.half_seconds;
  const RecordedGame game =
      PlayGame(left, right, config, o.replay.path.empty() ? 0.0 : o.replay.hz);
  const referee::GameResult& r = game.result;

  const league::GameRecord record = league::MakeGameRecord(
      r, left, right,
      league::GameAsked{o.seed, o.half_seconds, std::string(referee::ProfileName(profile)),
                        VersionString()});
  fmt::print("{}\n", league::FormatGameRecord(record));
  std::fflush(stdout);
  fmt::print(stderr, "game: {} {} - {} {} (seed {}, {}, 2 x {:g} s) {} in {:.1f} s, RTF {:.1f}{}\n",
             left.name, r.score_left, r.score_right, right.name, o.seed,
             referee::ProfileName(profile), o.half_seconds, r.aborted ? "ABORTED" : "ok", r.wall_s,
             r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0, r.aborted ? ": " + r.error : "");
  if (o.replay.path.empty()) return;
  const double write_cpu_s = WriteReplayOutput(o.replay, game.replay);
  fmt::print(stderr,
             "replay: recording {:.3f} s in the game loop + {:.3f} s writing = {:.2f}% of the game's "
             "{:.1f} s processor time ({:.1f} s wall)\n",
             game.recording_cpu_s, write_cpu_s,
             100.0 * (game.recording_cpu_s + write_cpu_s) / std::max(1e-9, game.game_cpu_s),
             game.game_cpu_s, r.wall_s);
}

void AddGame(CLI::App& root) {
  static GameOptions options;
  auto* cmd = root.add_subcommand("game", "Play one 9 vs 9 game and print its record as JSON");
  cmd->add_option("--left", options.left, "Left agent: a name (params/agents/NAME.toml) or a path")
      ->required();
  cmd->add_option("--right", options.right, "Right agent: a name or a path")->required();
  cmd->add_option("--seed", options.seed, "Run seed")->capture_default_str();
  cmd->add_option("--half-seconds", options.half_seconds, "Length of one half (game time)")
      ->capture_default_str()
      ->check(RangeCheck(referee::kHalfSecondsRange, "length of one half"));
  cmd->add_option("--profile", options.profile, "Physics profile: fast or faithful")
      ->capture_default_str();
  cmd->add_option("--replay", options.replay.path,
                  "Also record a replay of the game to this file (holowalk view FILE draws it)");
  AddReplayFlags(cmd, options.replay, /*formats=*/true);
  cmd->callback([] { RunGameCommand(options); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/10, AddGame);

}  // namespace app
