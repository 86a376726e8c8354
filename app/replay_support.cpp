#include "app/replay_support.h"

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "agent/behavior/set_switching.h"
#include "app/commands.h"
#include "core/error.h"
#include "referee/replay_recorder.h"

namespace app {

namespace {

using Json = nlohmann::ordered_json;

const char* SideName(agent::Side side) { return side == agent::Side::kLeft ? "left" : "right"; }

}  // namespace

void AddReplayFlags(CLI::App* cmd, ReplayOutput& out, bool formats) {
  cmd->add_option("--replay-hz", out.hz,
                  fmt::format("Replay frames per simulated second ({:g}..{:g})",
                              referee::kReplayMinHz, referee::kReplayMaxHz))
      ->capture_default_str();
  if (formats)
    cmd->add_option("--format", out.format,
                    "Replay format: holowalk (docs/replay-format.md) or roboviz (SimSpark monitor "
                    "log for RoboViz's log mode)")
        ->capture_default_str();
}

void CheckReplayOutput(const ReplayOutput& out) {
  if (!(out.hz >= referee::kReplayMinHz && out.hz <= referee::kReplayMaxHz))
    throw core::UsageError("--replay-hz {} is outside {:g}..{:g} (frames per simulated second)",
                           out.hz, referee::kReplayMinHz, referee::kReplayMaxHz);
  if (out.format != "holowalk" && out.format != "roboviz")
    throw core::UsageError("--format `{}` is not a replay format; use holowalk or roboviz",
                           out.format);
  if (out.path.empty()) return;
  const auto parent = std::filesystem::path(out.path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw core::UsageError("replay output {}: folder {} does not exist", out.path, parent.string());
}

void WriteReplayOutput(const ReplayOutput& out, const referee::Replay& replay) {
  if (out.format == "roboviz")
    throw core::UsageError("--format roboviz: the SimSpark monitor log writer is not in this build");
  referee::WriteReplayFile(out.path, replay);
  fmt::print(stderr, "replay: {} ({} frames at {:g} Hz, {} events, {:.2f} MB)\n", out.path,
             replay.frames.size(), replay.hz, replay.events.size(),
             static_cast<double>(std::filesystem::file_size(out.path)) / 1e6);
}

Json AgentInfo(const params::AgentDefinition& def) {
  Json sets = Json::object();
  Json set_hashes = Json::object();
  for (const auto& s : def.sets) {
    const std::string role(agent::behavior::SetRoleName(s.role));
    sets[role] = s.set.meta.name;
    set_hashes[role] = s.set.content_hash;
  }
  return Json{{"agent", def.name}, {"agent_hash", def.agent_hash}, {"sets", sets},
              {"set_hashes", set_hashes}};
}

RecordedGame PlayGame(const params::AgentDefinition& left, const params::AgentDefinition& right,
                      referee::GameConfig config, double hz) {
  std::optional<referee::ReplayRecorder> recorder;
  if (hz > 0) {
    recorder.emplace(hz, "game");
    config.observer = [&](const referee::Simulation& sim, const referee::RulesAdapter& rules) {
      recorder->Observe(sim, &rules);
      if (rules.state().play_mode == agent::PlayMode::kGameOver) recorder->TakeFrame(sim, &rules);
    };
  }
  RecordedGame out;
  // Team names must differ for vision; the side keeps them apart in self-play.
  out.result = referee::RunGame(config, params::TeamFor(left, left.name + "-L", config.team_size),
                                params::TeamFor(right, right.name + "-R", config.team_size));
  if (!recorder) return out;
  out.recording_wall_s = recorder->wall_s();
  out.replay = recorder->Take();
  referee::Replay& r = out.replay;
  for (auto& robot : r.robots) robot.agent = robot.side == agent::Side::kLeft ? left.name : right.name;
  const referee::GameResult& g = out.result;
  r.title = fmt::format("{} {} - {} {} (seed {})", left.name, g.score_left, g.score_right,
                        right.name, config.seed);
  r.info = Json{{"seed", config.seed},
                {"half_seconds", config.half_seconds},
                {"profile", std::string(referee::ProfileName(config.profile))},
                {"build", VersionString()},
                {"teams", {{SideName(agent::Side::kLeft), AgentInfo(left)},
                           {SideName(agent::Side::kRight), AgentInfo(right)}}},
                {"result",
                 {{"status", g.aborted ? "aborted" : "ok"},
                  {"score", {{"left", g.score_left}, {"right", g.score_right}}},
                  {"world_hash", fmt::format("{:016x}", g.world_hash)},
                  {"result_hash", fmt::format("{:016x}", g.result_hash)},
                  {"simulated_s", g.simulated_s},
                  {"wall_s", g.wall_s}}}};
  if (g.aborted) r.info["result"]["error"] = g.error;
  return out;
}

}  // namespace app
