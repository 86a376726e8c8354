#include "app/replay_support.h"

#include <time.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "agent/behavior/set_switching.h"
#include "agent/body_pose.h"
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

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double WriteReplayOutput(const ReplayOutput& out, const referee::Replay& replay) {
  const double start = ProcessCpuSeconds();
  if (out.format == "roboviz") {
    const std::string log = simspark::WriteMonitorLog(MonitorLogFromReplay(replay));
    const std::string tmp = out.path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw core::UsageError("replay output {}: cannot be written", out.path);
    const bool ok = std::fwrite(log.data(), 1, log.size(), f) == log.size();
    if (std::fclose(f) != 0 || !ok) throw core::RuntimeError("replay output {}: writing failed", out.path);
    std::filesystem::rename(tmp, out.path);
    fmt::print(stderr, "replay: {} ({} frames, SimSpark monitor log for RoboViz, {:.2f} MB)\n",
               out.path, replay.frames.size(), static_cast<double>(log.size()) / 1e6);
    return ProcessCpuSeconds() - start;
  }
  referee::WriteReplayFile(out.path, replay);
  fmt::print(stderr, "replay: {} ({} frames at {:g} Hz, {} events, {:.2f} MB)\n", out.path,
             replay.frames.size(), replay.hz, replay.events.size(),
             static_cast<double>(std::filesystem::file_size(out.path)) / 1e6);
  return ProcessCpuSeconds() - start;
}

simspark::MonitorLog MonitorLogFromReplay(const referee::Replay& replay) {
  simspark::MonitorLog log;
  log.field = replay.field;
  log.ball_radius_m = replay.ball_radius_m;
  log.half_time_s = replay.info.value("half_seconds", 300.0);
  for (const auto& r : replay.robots)
    (r.side == agent::Side::kLeft ? log.team_left : log.team_right) = r.team;
  size_t e = 0;
  int half = 1;
  for (const referee::ReplayFrame& f : replay.frames) {
    for (; e < replay.events.size() && replay.events[e].time_s <= f.time_s + 1e-9; ++e)
      if (replay.events[e].kind == "half_time") half = 2;
    simspark::MonitorFrame m;
    m.time_s = f.time_s;
    m.game_time_s = f.game_time_s;
    m.play_mode = f.play_mode;
    m.half = half;
    m.score_left = f.score_left;
    m.score_right = f.score_right;
    m.ball_m = f.ball_m;
    for (size_t i = 0; i < f.robots.size(); ++i)
      m.robots.push_back({replay.robots[i].side, replay.robots[i].unum,
                          agent::BodyPoses(f.robots[i].TorsoPose(), f.robots[i].joint_rad)});
    log.frames.push_back(std::move(m));
  }
  return log;
}

std::function<void(const referee::Simulation&)> RecordRunTo(ReplayOutput out, std::string kind,
                                                            int64_t total_cycles, std::string agent,
                                                            Json info, std::string title) {
  auto recorder = std::make_shared<referee::ReplayRecorder>(out.hz, std::move(kind));
  return [=, info = std::move(info)](const referee::Simulation& sim) {
    recorder->Observe(sim, nullptr);
    if (sim.cycle() != total_cycles) return;
    recorder->TakeFrame(sim, nullptr);
    referee::Replay r = recorder->Take();
    for (auto& robot : r.robots) robot.agent = agent;
    r.title = title;
    r.info = info;
    r.info["build"] = VersionString();
    WriteReplayOutput(out, r);
  };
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
  const double cpu_start = ProcessCpuSeconds();
  // Team names must differ for vision; the side keeps them apart in self-play.
  out.result = referee::RunGame(config, params::TeamFor(left, left.name + "-L", config.team_size),
                                params::TeamFor(right, right.name + "-R", config.team_size));
  out.game_cpu_s = ProcessCpuSeconds() - cpu_start;
  if (!recorder) return out;
  out.recording_cpu_s = recorder->cost_s();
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
