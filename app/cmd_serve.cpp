// holowalk serve: holowalk's world (referee/) as a SimSpark server on an agent port, so any
// agent that speaks SimSpark plays in it (serve/server.h). One session after another: a lobby
// until --agents agents have sent init, then the world until GameOver or every agent left.
// Each session's result is one JSON line (format holowalk-serve/1) on stdout.
//
//   holowalk serve --profile faithful --port 3100 --agents 18

#include <atomic>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "serve/monitor_port.h"
#include "serve/server.h"

namespace app {
namespace {

using Json = nlohmann::ordered_json;

struct ServeOptions {
  std::string profile = "faithful";
  int port = 3100;
  int monitor_port = 3200;
  int agents = 1;
  double lobby_timeout_s = 0.0;
  bool real_time = false;
  double half_seconds = 300.0;
  uint64_t seed = 1;
  int sessions = 0;
  bool no_rules = false;
  double max_seconds = 0.0;
  bool ground_truth = false;
  std::string field = "2011";
};

serve::Server* g_server = nullptr;
void StopServer() {
  if (g_server) g_server->Stop();
}

void CheckPort(int port, const char* flag, bool zero_ok) {
  if (port < (zero_ok ? 0 : 1) || port > 65535)
    throw core::UsageError("{} {} is outside {}..65535", flag, port, zero_ok ? 0 : 1);
}

void RunServe(const ServeOptions& o) {
  CheckPort(o.port, "--port", true);
  CheckPort(o.monitor_port, "--monitor-port", true);
  if (o.agents < 1 || o.agents > 22) throw core::UsageError("--agents {} is outside 1..22", o.agents);
  if (!(o.half_seconds > 0)) throw core::UsageError("--half-seconds {} must be positive", o.half_seconds);
  if (!(o.lobby_timeout_s >= 0)) throw core::UsageError("--lobby-timeout {} is negative", o.lobby_timeout_s);
  if (o.sessions < 0) throw core::UsageError("--sessions {} is negative", o.sessions);
  if (!(o.max_seconds >= 0)) throw core::UsageError("--max-seconds {} is negative", o.max_seconds);
  serve::ServeConfig config;
  config.profile = referee::ProfileByName(o.profile);
  config.agent_port = static_cast<uint16_t>(o.port);
  config.monitor_port = static_cast<uint16_t>(o.monitor_port);
  config.agents = o.agents;
  config.lobby_timeout_s = o.lobby_timeout_s;
  config.sync = !o.real_time;
  config.half_seconds = o.half_seconds;
  config.seed = o.seed;
  config.use_rules = !o.no_rules;
  if (o.no_rules) config.initial_play_mode = agent::PlayMode::kPlayOn;
  config.ground_truth = o.ground_truth;
  config.field = referee::FieldByName(o.field);
  config.max_cycles = o.max_seconds > 0 ? static_cast<int64_t>(o.max_seconds / 0.02) : 0;
  serve::Server server(config);
  // The monitor port binds before the first session: trainers connect at start-up.
  std::unique_ptr<serve::MonitorPort> monitor;
  if (o.monitor_port > 0) {
    monitor = std::make_unique<serve::MonitorPort>(static_cast<uint16_t>(o.monitor_port),
                                                   config.bind_host);
    server.SetMonitorHook(monitor.get());
  }
  g_server = &server;
  ScopedStopSignals signals({}, StopServer);
  fmt::print(stderr, "serve: agent port {} ({} profile, {} mode, {} agent{} a session); {}\n",
             server.agent_port(), o.profile, config.sync ? "sync" : "real-time", o.agents,
             o.agents == 1 ? "" : "s",
             monitor ? fmt::format("monitor/trainer port {}", monitor->port())
                     : std::string("no monitor port"));
  for (int n = 1; o.sessions == 0 || n <= o.sessions; ++n) {
    const serve::SessionResult r = server.RunSession();
    if (r.agents > 0) {
      Json out{{"format", "holowalk-serve/1"},
               {"session", n},
               {"profile", o.profile},
               {"sync", config.sync},
               {"seed", o.seed},
               {"build", VersionString()},
               {"agents", r.agents},
               {"cycles", r.cycles},
               {"simulated_s", r.simulated_s},
               {"wall_s", r.wall_s},
               {"real_time_factor", r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0},
               {"score", {{"left", r.score_left}, {"right", r.score_right}}},
               {"play_mode", std::string(agent::PlayModeName(r.play_mode))},
               {"end", r.end}};
      fmt::print("{}\n", out.dump());
      std::fflush(stdout);
      fmt::print(stderr, "serve: session {} ended ({}): {} robots, {:.1f} s simulated in {:.1f} s wall\n",
                 n, r.end, r.agents, r.simulated_s, r.wall_s);
    }
    if (ScopedStopSignals::flag().load()) break;
  }
  g_server = nullptr;
}

void AddServe(CLI::App& root) {
  static ServeOptions options;
  auto* cmd = root.add_subcommand("serve", "Run holowalk's world as a SimSpark server (agent port)");
  cmd->add_option("--profile", options.profile, "Physics profile: faithful or fast")->capture_default_str();
  cmd->add_option("--port", options.port, "Agent port (0: any free port)")->capture_default_str();
  cmd->add_option("--monitor-port", options.monitor_port,
                  "Monitor/trainer port (trainer commands in, the monitor stream out; 0: none)")
      ->capture_default_str();
  cmd->add_option("--agents", options.agents, "Agents a session waits for before the world starts (1..22)")
      ->capture_default_str();
  cmd->add_option("--lobby-timeout", options.lobby_timeout_s,
                  "Start with the agents there after this many seconds (0: wait for --agents)")
      ->capture_default_str();
  cmd->add_flag("--real-time", options.real_time, "Real-time mode (20 ms a cycle) instead of sync mode");
  cmd->add_option("--half-seconds", options.half_seconds, "Length of one half (game time)")
      ->capture_default_str();
  cmd->add_option("--seed", options.seed, "Run seed (vision noise, referee)")->capture_default_str();
  cmd->add_option("--sessions", options.sessions, "Sessions to serve (0: until interrupted)")
      ->capture_default_str();
  cmd->add_flag("--no-rules", options.no_rules, "No referee: PlayOn, the clock runs (walk tests)");
  cmd->add_option("--max-seconds", options.max_seconds, "End a session after this much simulated time (0: no limit)")
      ->capture_default_str();
  cmd->add_option("--field", options.field,
                  "Field: 2011 (21 x 14 m) or 2012 (30 x 20 m, rcssserver3d 0.6.6 on)")
      ->capture_default_str();
  cmd->add_flag("--ground-truth", options.ground_truth,
                "Ground truth in vision ((mypos) (myorien) (ballpos), as rcssserver3d with "
                "setSenseMyPos/MyOrien/BallPos on: UT Austin Villa's optimisation set-up)");
  cmd->callback([] { RunServe(options); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/61, AddServe);

}  // namespace app
