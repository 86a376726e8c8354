// holowalk speed: directional walking speeds (DESIGN 6.2, 9; the paper's Table 2). Wiring only:
// the walk from params/walk_source.h, the campaign from league/speed_campaign.h, the table and
// JSON from reports/speed_run_report.h; in a SimSpark server, trials from app/server_speed.h;
// replays from app/replay_support.h.

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/flag_ranges.h"
#include "app/replay_support.h"
#include "app/server_speed.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "league/speed_campaign.h"
#include "params/walk_source.h"
#include "protocols/limits.h"
#include "reports/speed_run_report.h"
#include "simspark/net.h"

namespace app {
namespace {

struct SpeedOptions {
  std::string walk;
  std::vector<std::string> directions;
  std::string direction_range;
  bool turn = false;
  bool hold_heading = false;
  double seconds = 10.0;
  double stand_seconds = 1.0;
  int trials = 20;
  uint64_t seed = 1;
  std::string profile = "fast";
  bool json = false;
  std::string db;  ///< empty: no store
  std::string server;            ///< HOST[:PORT] of a SimSpark server's agent port; empty: the world
  uint16_t monitor_port = 3200;  ///< its monitor/trainer port (same host)
  std::string server_version;    ///< what the server is (the campaign's profile is "server VERSION")
  ReplayOutput replay;           ///< replay.path: a folder, one replay per trial
};

// A direction word or number of degrees.
double ParseDirection(const std::string& text) {
  static const std::map<std::string, double> kWords = {
      {"forward", 0.0}, {"left", 90.0}, {"backward", 180.0}, {"right", -90.0}};
  if (const auto it = kWords.find(text); it != kWords.end()) return it->second;
  try {
    size_t used = 0;
    const double deg = std::stod(text, &used);
    if (used == text.size() && std::isfinite(deg)) return deg;
  } catch (const std::exception&) {
  }
  throw core::UsageError(
      "--direction `{}` is not a direction; accepted: forward, backward, left, right or degrees "
      "(0 forward, 90 left, 180 backward, -90 right)",
      text);
}

std::vector<double> ParseRange(const std::string& text) {
  double a = 0, b = 0, step = 0;
  char c1 = 0, c2 = 0;
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c%lf%n", &a, &c1, &b, &c2, &step, &consumed) != 5 ||
      c1 != ':' || c2 != ':' || consumed != static_cast<int>(text.size()) || !(step > 0) ||
      b < a) {
    throw core::UsageError(
        "--directions `{}` is not a range; accepted: A:B:STEP in degrees with A <= B and STEP > 0 "
        "(e.g. 0:180:30)",
        text);
  }
  std::vector<double> out;
  for (double d = a; d <= b + 1e-9; d += step) out.push_back(d);
  return out;
}

std::vector<double> Directions(const SpeedOptions& o) {
  if (o.turn) {
    if (!o.directions.empty() || !o.direction_range.empty())
      throw core::UsageError("--turn turns in place; it takes no --direction or --directions");
    return {0.0};
  }
  std::vector<double> directions;
  for (const auto& d : o.directions) directions.push_back(ParseDirection(d));
  if (!o.direction_range.empty())
    for (double d : ParseRange(o.direction_range)) directions.push_back(d);
  if (directions.empty()) directions = {0.0, 180.0, 90.0, -90.0};  // Table 2's directions
  return directions;
}

// The profile a server's campaign is stored under: "server VERSION".
std::string ServerProfileLabel(const SpeedOptions& o) {
  if (o.server_version.empty() && !o.db.empty())
    throw core::UsageError(
        "--server with --db needs --server-version (e.g. rcssserver3d-0.7.0): the server does not "
        "say what it is, and its campaign is stored under `server VERSION`");
  if (o.profile != "fast")
    throw core::UsageError("--profile {} with --server: the server simulates with its own physics; "
                           "leave --profile out",
                           o.profile);
  const std::string version = o.server_version.empty() ? "unknown" : o.server_version;
  for (const char c : version)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_')
      throw core::UsageError("--server-version `{}` must be one word of letters, digits, '.', '-' "
                             "and '_' (e.g. rcssserver3d-0.7.0)",
                             version);
  return "server " + version;
}

// --replay FOLDER: each trial records WALK-DIRECTION-seedN.hwr there.
std::function<void(protocols::SpeedTrialConfig&, const params::ParameterSet&)> ReplayHook(
    const SpeedOptions& o, const params::WalkSource& walk, referee::PhysicsProfileKind profile) {
  CheckReplayOutput(o.replay);
  if (o.replay.path.empty()) return {};
  if (!std::filesystem::is_directory(o.replay.path))
    throw core::UsageError("--replay {}: not a folder (one replay per trial is written there)",
                           o.replay.path);
  return [&o, &walk, profile](protocols::SpeedTrialConfig& config, const params::ParameterSet& set) {
    const std::string label = league::DirectionLabel(config.direction_deg, config.turn);
    ReplayOutput out = o.replay;
    out.path = (std::filesystem::path(o.replay.path) /
                fmt::format("{}-{}-seed{}.hwr", set.meta.name, label, config.seed))
                   .string();
    const auto cycles = std::llround(config.stand_s / 0.02) + std::llround(config.walk_s / 0.02);
    config.observer = RecordRunTo(
        out, "speed", cycles, set.meta.name,
        {{"walk", walk.name}, {"set", set.meta.name}, {"set_hash", set.content_hash},
         {"direction", label}, {"direction_deg", config.direction_deg}, {"seed", config.seed},
         {"profile", std::string(referee::ProfileName(profile))}, {"stand_s", config.stand_s},
         {"walk_s", config.walk_s}},
        fmt::format("{} {} (seed {}, {:g} s)", set.meta.name, label, config.seed, config.walk_s));
  };
}

void RunSpeed(const SpeedOptions& o) {
  const auto profile = referee::ProfileByName(o.profile);
  // A SimSpark server plays by its own physics; its campaigns are marked with its version.
  const std::string profile_label =
      o.server.empty() ? std::string(referee::ProfileName(profile)) : ServerProfileLabel(o);
  const params::WalkSource walk = params::LoadWalkSource(o.walk);
  auto prepare_trial = ReplayHook(o, walk, profile);
  league::SpeedRunConfig config;
  config.walk_source = o.walk;
  config.directions_deg = Directions(o);
  config.turn = o.turn;
  config.hold_heading = o.hold_heading;
  config.seconds = o.seconds;
  config.stand_seconds = o.stand_seconds;
  config.trials = o.trials;
  config.seed = o.seed;
  config.profile = profile;
  config.db = o.db;
  config.build = VersionString();
  config.stop = &ScopedStopSignals::flag();
  config.profile_label = profile_label;
  config.prepare_trial = std::move(prepare_trial);
  fmt::print(stderr, "speed: `{}` ({}), {} profile, {} trial{} x {:g} s per direction, seed {}\n",
             walk.name, walk.hash, profile_label, o.trials, o.trials == 1 ? "" : "s", o.seconds,
             o.seed);
  std::unique_ptr<ServerSpeedSession> session;
  if (!o.server.empty()) {
    ServerSpeedConfig server_config;
    server_config.agent_port = simspark::ParseEndpoint(o.server, 3100, "--server");
    server_config.monitor_port = {server_config.agent_port.host, o.monitor_port};
    session = std::make_unique<ServerSpeedSession>(server_config);
    fmt::print(stderr, "speed: SimSpark server {}\n", session->ServerDescription());
    config.run_trial = [&session](const protocols::SpeedTrialConfig& c,
                                  const agent::walk::WalkParams& w) {
      return session->RunTrial(c, w);
    };
  }
  // While a stored campaign plays, SIGINT/SIGTERM ask it to stop after the trial in flight; the
  // second one ends the process at once (every finished trial is already committed).
  std::optional<ScopedStopSignals> signals;
  if (!o.db.empty())
    signals.emplace(
        "\nspeed: stopping after the trial in flight (finished trials are stored); Ctrl-C again "
        "quits at once\n");
  const auto directions = league::RunSpeedCampaign(config, walk, std::cerr);
  signals.reset();
  fmt::print("{}", o.json ? reports::RenderSpeedRunJson(config, walk, directions)
                          : reports::RenderSpeedRunTable(config, walk, directions));
}

void AddSpeed(CLI::App& root) {
  auto options = std::make_shared<SpeedOptions>();
  auto* cmd = root.add_subcommand(
      "speed", "Directional walking speeds: distance walked in N s from a complete stop (Table 2)");
  cmd->add_option("--walk", options->walk, "Parameter set name (params/sets) or file")->required();
  cmd->add_option("--direction", options->directions,
                  "forward|backward|left|right|DEG (repeatable; default: the four of Table 2)");
  cmd->add_option("--directions", options->direction_range,
                  "A:B:STEP in degrees, for a polar view of holonomy");
  cmd->add_flag("--turn", options->turn, "Turn in place at full turn instead of walking");
  cmd->add_flag("--hold-heading", options->hold_heading,
                "Hold the starting heading (direction and heading corrected every cycle, as an agent's holonomic policy walks) instead of one fixed command with no turn");
  cmd->add_option("--seconds", options->seconds, "Walking time per trial [s]")->capture_default_str()
      ->check(RangeCheck(protocols::kWalkSecondsRange, "walking time per trial"));
  cmd->add_option("--stand-seconds", options->stand_seconds, "Standing before the walk [s]")
      ->capture_default_str()
      ->check(RangeCheck(protocols::kStandSecondsRange, "standing before the walk"));
  cmd->add_option("--trials", options->trials, "Trials per direction")->capture_default_str()
      ->check(InRange(1, 10000, "", "trials per direction"));
  cmd->add_option("--seed", options->seed, "Seed of the start-pose jitter and all other draws")
      ->capture_default_str();
  cmd->add_option("--profile", options->profile, "Physics profile: fast|faithful")
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "One JSON line per direction instead of the table");
  cmd->add_option("--db", options->db,
                  "Store every trial in this SQLite file (planned before play; the same command "
                  "again plays only the missing trials; read it with `holowalk report speeds`)");
  cmd->add_option("--server", options->server,
                  "Run the trials in a SimSpark server (rcssserver3d in sync mode, or holowalk "
                  "serve): HOST[:PORT] of its agent port (default port 3100); the robot is placed "
                  "and its true pose read through the monitor port");
  cmd->add_option("--monitor-port", options->monitor_port,
                  "The server's monitor/trainer port, on the --server host")
      ->capture_default_str();
  cmd->add_option("--server-version", options->server_version,
                  "What the --server is, one word (e.g. rcssserver3d-0.7.0); the campaign's "
                  "profile becomes `server VERSION` (required with --server and --db)");
  cmd->add_option("--replay", options->replay.path,
                  "Record every trial played to this folder (WALK-DIRECTION-seedN.hwr; "
                  "holowalk view FILE draws one)");
  AddReplayFlags(cmd, options->replay, /*formats=*/false);
  cmd->callback([options] { RunSpeed(*options); });
}

CommandRegistrar registrar(20, AddSpeed);

}  // namespace
}  // namespace app
