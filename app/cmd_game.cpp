// holowalk game: one 9 vs 9 game between two agents (DESIGN 6.5, 9). Prints exactly one JSON
// object (format holowalk-game/1, which the league relies on) on stdout and a one-line summary
// on stderr; exit 0 also when a physics failure aborted the game ("status":"aborted").

#include <algorithm>
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/replay_support.h"
#include "app/flag_ranges.h"
#include "referee/limits.h"
#include "core/error.h"
#include "params/agent_def.h"
#include "referee/game.h"
#include "referee/physics_profile.h"

namespace app {
namespace {

using Json = nlohmann::ordered_json;

struct GameOptions {
  std::string left;
  std::string right;
  uint64_t seed = 1;
  double half_seconds = 300.0;
  std::string profile = "fast";
  ReplayOutput replay;
};

const char* SideName(agent::Side side) { return side == agent::Side::kLeft ? "left" : "right"; }

Json TeamJson(const params::AgentDefinition& def) {
  Json sets = Json::object();
  for (const auto& s : def.sets)
    sets[std::string(agent::behavior::SetRoleName(s.role))] = s.set.content_hash;
  return Json{{"agent", def.name}, {"agent_hash", def.agent_hash}, {"set_hashes", sets}};
}

Json CountsJson(const std::map<std::string, int>& counts) {
  Json out = Json::object();
  for (const auto& [k, v] : counts) out[k] = v;
  return out;
}

Json TelemetryJson(const referee::GameResult& r) {
  const referee::GameTelemetry& t = r.telemetry;
  const auto& L = t.teams[0];
  const auto& R = t.teams[1];
  const double possession = L.possession_s + R.possession_s;
  Json goals = Json::array();
  for (const auto& g : t.goals) {
    Json scorer = nullptr;
    bool own_goal = false;
    if (g.last_toucher) {
      scorer = g.last_toucher->unum;
      own_goal = g.last_toucher->side != g.side;
    }
    goals.push_back(Json{{"time_s", g.game_time_s}, {"side", SideName(g.side)},
                         {"scorer_unum", scorer}, {"own_goal", own_goal}});
  }
  const double loop = t.loop_s > 0 ? t.loop_s : 1.0;
  return Json{
      {"game_time_s", r.game_time_s},
      {"falls", {{"left", L.falls}, {"right", R.falls}}},
      {"falls_near_robot", {{"left", L.falls_near_robot}, {"right", R.falls_near_robot}}},
      {"falls_near_ball", {{"left", L.falls_near_ball}, {"right", R.falls_near_ball}}},
      {"time_fallen_s", {{"left", L.time_fallen_s}, {"right", R.time_fallen_s}}},
      {"possession_share",
       {{"left", possession > 0 ? L.possession_s / possession : 0.0},
        {"right", possession > 0 ? R.possession_s / possession : 0.0}}},
      {"restarts", CountsJson(t.rules.restarts)},
      {"goals", goals},
      {"referee_actions",
       {{"offences", CountsJson(t.rules.offences)},
        {"moves", CountsJson(t.rules.moves)},
        {"drop_balls", t.rules.drop_balls},
        {"ball_placements", t.rules.ball_placements}}},
      {"time_share",
       {{"physics", t.physics_s / loop}, {"agents", t.agents_s / loop}, {"rules", t.rules_s / loop}}},
      {"world_hash", fmt::format("{:016x}", r.world_hash)},
      {"result_hash", fmt::format("{:016x}", r.result_hash)},
  };
}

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

  Json out;
  out["format"] = "holowalk-game/1";
  out["status"] = r.aborted ? "aborted" : "ok";
  out["error"] = r.aborted ? Json(r.error) : Json(nullptr);
  out["left"] = TeamJson(left);
  out["right"] = TeamJson(right);
  out["seed"] = o.seed;
  out["half_seconds"] = o.half_seconds;
  out["profile"] = std::string(referee::ProfileName(profile));
  out["build"] = VersionString();
  out["score"] = {{"left", r.score_left}, {"right", r.score_right}};
  out["wall_s"] = r.wall_s;
  out["simulated_s"] = r.simulated_s;
  out["real_time_factor"] = r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0;
  out["telemetry"] = TelemetryJson(r);
  fmt::print("{}\n", out.dump());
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
