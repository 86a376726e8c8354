// holowalk speed: directional walking speeds (DESIGN 6.2, 9; the paper's Table 2). Wiring only:
// the walk from params/walk_source.h, the campaign from league/speed_campaign.h, the table and
// JSON from reports/speed_run_report.h.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "league/speed_campaign.h"
#include "params/walk_source.h"
#include "reports/speed_run_report.h"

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

void RunSpeed(const SpeedOptions& o) {
  if (o.trials < 1) throw core::UsageError("--trials {} must be at least 1", o.trials);
  if (!(o.seconds > 0)) throw core::UsageError("--seconds {} must be positive", o.seconds);
  if (!(o.stand_seconds >= 0))
    throw core::UsageError("--stand-seconds {} must not be negative", o.stand_seconds);
  const auto profile = referee::ProfileByName(o.profile);
  const params::WalkSource walk = params::LoadWalkSource(o.walk);
  const league::SpeedRunConfig config{.walk_source = o.walk,
                                      .directions_deg = Directions(o),
                                      .turn = o.turn,
                                      .hold_heading = o.hold_heading,
                                      .seconds = o.seconds,
                                      .stand_seconds = o.stand_seconds,
                                      .trials = o.trials,
                                      .seed = o.seed,
                                      .profile = profile,
                                      .db = o.db,
                                      .build = VersionString(),
                                      .stop = &ScopedStopSignals::flag()};
  fmt::print(stderr, "speed: `{}` ({}), {} profile, {} trial{} x {:g} s per direction, seed {}\n",
             walk.name, walk.hash, referee::ProfileName(config.profile), o.trials,
             o.trials == 1 ? "" : "s", o.seconds, o.seed);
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
  cmd->add_option("--seconds", options->seconds, "Walking time per trial [s]")->capture_default_str();
  cmd->add_option("--stand-seconds", options->stand_seconds, "Standing before the walk [s]")
      ->capture_default_str();
  cmd->add_option("--trials", options->trials, "Trials per direction")->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the start-pose jitter and all other draws")
      ->capture_default_str();
  cmd->add_option("--profile", options->profile, "Physics profile: fast|faithful")
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "One JSON line per direction instead of the table");
  cmd->add_option("--db", options->db,
                  "Store every trial in this SQLite file (planned before play; the same command "
                  "again plays only the missing trials; read it with `holowalk report speeds`)");
  cmd->callback([options] { RunSpeed(*options); });
}

CommandRegistrar registrar(20, AddSpeed);

}  // namespace
}  // namespace app
