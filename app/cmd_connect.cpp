// holowalk connect: holowalk agents play in a SimSpark server (rcssserver3d, or holowalk serve)
// over its agent port, one thread per player. Prints one JSON object (format
// holowalk-connect/1) on stdout when every player has finished, progress on stderr.
//
//   holowalk connect --server localhost:3100 --agent Final --team Final --team-size 9 --sync

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "agent/fall.h"
#include "app/commands.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "core/random.h"
#include "params/agent_def.h"
#include "simspark/agent_client.h"
#include "simspark/sexp.h"

namespace app {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

struct ConnectOptions {
  std::string server = "localhost:3100";
  std::string agent;
  std::string team;
  int unum = 1;
  int team_size = 1;
  bool sync = false;
  int robot_type = -1;
  uint64_t seed = 1;
  double max_seconds = 0.0;
  double silence_s = 60.0;
};

const char* SideName(agent::Side side) { return side == agent::Side::kLeft ? "left" : "right"; }

// One player's run: the client result, its falls (upright -> fallen transitions of agent/fall.h's
// detector on the percepts, outside BeforeKickOff) and an error, if it ended with one.
struct PlayerRun {
  int unum = 0;
  simspark::ClientResult result;
  int falls = 0;
  double wall_s = 0.0;
  std::string error;
};

void Validate(const ConnectOptions& o) {
  if (o.team.empty() || !simspark::IsBareAtom(o.team))
    throw core::UsageError("--team `{}` must be one word (no spaces or parentheses)", o.team);
  if (o.team_size < 1 || o.team_size > 11)
    throw core::UsageError("--team-size {} is outside 1..11", o.team_size);
  if (o.unum < 0 || o.unum + o.team_size - 1 > 11)
    throw core::UsageError("--unum {} with --team-size {} gives uniform numbers outside 1..11 (0: "
                           "the server assigns one, only with --team-size 1)",
                           o.unum, o.team_size);
  if (o.unum == 0 && o.team_size > 1)
    throw core::UsageError("--unum 0 (server assigns) works only with --team-size 1");
  if (o.robot_type < -1 || o.robot_type > 4)
    throw core::UsageError("--robot-type {} is outside 0..4", o.robot_type);
  if (!(o.max_seconds >= 0)) throw core::UsageError("--max-seconds {} is negative", o.max_seconds);
  if (!(o.silence_s > 0)) throw core::UsageError("--silence-timeout {} must be positive", o.silence_s);
}

PlayerRun RunPlayer(const simspark::ClientConfig& config, const referee::TeamSetup& team,
                    uint64_t seed, std::atomic<int>& joined) {
  PlayerRun run;
  run.unum = config.unum;
  const auto start = Clock::now();
  agent::FallDetector fall;
  const agent::FallParams fall_params;
  try {
    run.result = simspark::RunClient(
        config,
        [&](agent::Side side, int unum) {
          fmt::print(stderr, "connect: {} #{} plays {} on {}\n", config.team, unum, SideName(side),
                     config.server.str());
          ++joined;
          return team.make_agent(side, unum,
                                 core::DeriveSeed(seed, fmt::format("agent/{}/{}", SideName(side), unum)));
        },
        [&](const agent::Percept& percept, const agent::Action&) {
          // Progress so far, kept when the run ends with an error.
          ++run.result.cycles;
          run.result.side = percept.side;
          run.result.unum = percept.unum;
          run.result.time_s = percept.time_s;
          run.result.game_time_s = percept.game_time_s;
          run.result.play_mode = percept.play_mode;
          const bool was_up = fall.state == agent::FallState::kUpright;
          fall = agent::UpdateFallDetector(fall_params, fall, percept);
          // Robots land from their init placement in BeforeKickOff: falls count once play began.
          if (was_up && fall.state != agent::FallState::kUpright &&
              percept.play_mode != agent::PlayMode::kBeforeKickOff)
            ++run.falls;
        },
        &ScopedStopSignals::flag());
  } catch (const core::Error& e) {
    run.error = e.what();
  }
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

Json PlayerJson(const PlayerRun& r) {
  return Json{{"unum", r.result.unum ? r.result.unum : r.unum},
              {"cycles", r.result.cycles},
              {"game_time_s", r.result.game_time_s},
              {"play_mode", std::string(agent::PlayModeName(r.result.play_mode))},
              {"falls", r.falls},
              {"skipped_messages", r.result.skipped_messages},
              {"end", r.error.empty() ? Json(r.result.end) : Json("error")},
              {"error", r.error.empty() ? Json(nullptr) : Json(r.error)}};
}

void RunConnect(const ConnectOptions& o) {
  Validate(o);
  const simspark::Endpoint server = simspark::ParseEndpoint(o.server, 3100, "--server");
  const params::AgentDefinition def = params::LoadAgentDefinition(o.agent);
  const referee::TeamSetup team = params::TeamFor(def, o.team, std::max(o.team_size, 9));
  ScopedStopSignals signals;

  std::vector<PlayerRun> runs(static_cast<size_t>(o.team_size));
  std::vector<std::thread> threads;
  std::atomic<int> joined{0};
  std::vector<std::atomic<bool>> finished(static_cast<size_t>(o.team_size));
  const auto start = Clock::now();
  for (int i = 0; i < o.team_size; ++i) {
    simspark::ClientConfig config;
    config.server = server;
    config.team = o.team;
    config.unum = o.unum == 0 ? 0 : o.unum + i;
    config.sync = o.sync;
    if (o.robot_type >= 0) config.scene = {std::string(simspark::kHeteroScenePath), o.robot_type};
    config.silence_timeout_s = o.silence_s;
    config.max_cycles = o.max_seconds > 0 ? static_cast<int64_t>(o.max_seconds / 0.02) : 0;
    threads.emplace_back([&runs, &team, &joined, config, i, seed = o.seed, &done = finished[static_cast<size_t>(i)]] {
      runs[static_cast<size_t>(i)] = RunPlayer(config, team, seed, joined);
      done.store(true);
    });
    // One player at a time: SimSpark builds a robot for each connection at one default place
    // and moves it to its init placement only after init, so robots built in the same cycle
    // start inside each other (a real server then takes seconds per step). The next player
    // connects once this one knows its side (or after 30 s, or when it failed).
    const auto wait_start = Clock::now();
    while (joined.load() < i + 1 && !finished[static_cast<size_t>(i)].load() &&
           !ScopedStopSignals::flag().load() &&
           std::chrono::duration<double>(Clock::now() - wait_start).count() < 30.0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  for (auto& t : threads) t.join();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();

  Json players = Json::array();
  int falls = 0;
  int failed = 0;
  const simspark::ClientResult* last = nullptr;
  for (const PlayerRun& r : runs) {
    players.push_back(PlayerJson(r));
    falls += r.falls;
    if (!r.error.empty()) {
      ++failed;
      fmt::print(stderr, "connect: {} #{}: {}\n", o.team, r.unum, r.error);
    }
    // The furthest player tells where the game got to (a failed one too: its progress is kept).
    if (r.result.cycles > 0 && (!last || r.result.cycles > last->cycles)) last = &r.result;
  }
  Json out;
  out["format"] = "holowalk-connect/1";
  out["server"] = server.str();
  out["agent"] = Json{{"name", def.name}, {"agent_hash", def.agent_hash}};
  out["team"] = o.team;
  out["seed"] = o.seed;
  out["sync"] = o.sync;
  out["build"] = VersionString();
  out["side"] = last ? Json(SideName(last->side)) : Json(nullptr);
  out["score"] = last && last->scores_known
                     ? Json{{"left", last->score_left}, {"right", last->score_right}}
                     : Json(nullptr);
  out["game_time_s"] = last ? last->game_time_s : 0.0;
  out["play_mode"] = last ? std::string(agent::PlayModeName(last->play_mode)) : "";
  out["falls"] = falls;
  out["wall_s"] = wall_s;
  out["failed_players"] = failed;
  out["players"] = players;
  fmt::print("{}\n", out.dump());
  std::fflush(stdout);
  fmt::print(stderr, "connect: {} ({} x {}) on {}: {} in {:.1f} s wall, game time {:.1f} s, {}{}\n",
             o.team, o.team_size, def.name, server.str(),
             failed ? fmt::format("{} players failed", failed) : std::string("ok"), wall_s,
             last ? last->game_time_s : 0.0,
             last && last->scores_known ? fmt::format("score {}:{}", last->score_left, last->score_right)
                                        : std::string("score not sent by the server"),
             fmt::format(", {} falls", falls));
  if (failed == o.team_size) throw core::RuntimeError("every player of {} failed: {}", o.team, runs.front().error);
}

void AddConnect(CLI::App& root) {
  static ConnectOptions options;
  auto* cmd = root.add_subcommand(
      "connect", "Play holowalk agents in a SimSpark server (rcssserver3d or holowalk serve)");
  cmd->add_option("--server", options.server, "Agent port of the server: HOST[:PORT] (port 3100 by default)")
      ->capture_default_str();
  cmd->add_option("--agent", options.agent, "Agent: a name (params/agents/NAME.toml) or a path")->required();
  cmd->add_option("--team", options.team, "Team name sent in init (one word)")->required();
  cmd->add_option("--unum", options.unum,
                  "Uniform number of the (first) player; 0 lets the server choose")
      ->capture_default_str();
  cmd->add_option("--team-size", options.team_size, "Players to connect (1..11), one thread each")
      ->capture_default_str();
  cmd->add_flag("--sync", options.sync, "Send (syn) every cycle (server in sync mode)");
  cmd->add_option("--robot-type", options.robot_type,
                  "Heterogeneous Nao type (scene nao_hetero.rsg TYPE); default: nao.rsg");
  cmd->add_option("--seed", options.seed, "Run seed (agents' own streams)")->capture_default_str();
  cmd->add_option("--max-seconds", options.max_seconds,
                  "Stop after this much server time (0: at GameOver)")
      ->capture_default_str();
  cmd->add_option("--silence-timeout", options.silence_s,
                  "Seconds without a message before the server counts as gone")
      ->capture_default_str();
  cmd->callback([] { RunConnect(options); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/60, AddConnect);

}  // namespace app
