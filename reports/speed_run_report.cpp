#include "reports/speed_run_report.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "agent/behavior/set_switching.h"
#include "core/stats.h"
#include "core/text.h"

namespace reports {
namespace {

std::string Cell(double value, int precision) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value, precision) : std::string("n/a");
}

std::vector<double> Speeds(const league::DirectionTrials& d, bool turn) {
  std::vector<double> v;
  for (const auto& t : d.trials) v.push_back(turn ? t.turn_rate_deg_s : t.speed_m_s);
  return v;
}

std::vector<double> Drifts(const league::DirectionTrials& d) {
  std::vector<double> v;
  for (const auto& t : d.trials) v.push_back(t.drift_m);
  return v;
}

int Falls(const league::DirectionTrials& d) {
  int n = 0;
  for (const auto& t : d.trials) n += t.fell() ? 1 : 0;
  return n;
}

int PhysicsFailures(const league::DirectionTrials& d) {
  int n = 0;
  for (const auto& t : d.trials) n += t.physics_failure ? 1 : 0;
  return n;
}

std::string Row(const std::string& label, const std::vector<double>& speeds,
                const std::vector<double>& drifts, int falls, size_t trials) {
  const auto sp = core::Summarize(speeds);
  return fmt::format("{:<12} {:>10} {:>8} {:>9} {:>7}\n", label, Cell(sp.mean, 3), Cell(sp.se, 3),
                     Cell(core::Mean(drifts), 3), fmt::format("{}/{}", falls, trials));
}

// Sideways = the mean of left and right per trial (they share their seeds), when both ran.
std::string SidewaysRow(const std::vector<league::DirectionTrials>& directions, bool turn) {
  const league::DirectionTrials* left = nullptr;
  const league::DirectionTrials* right = nullptr;
  for (const auto& d : directions) {
    if (!turn && d.direction_deg == 90.0) left = &d;
    if (!turn && d.direction_deg == -90.0) right = &d;
  }
  if (!left || !right) return {};
  return Row("sideways", core::PairMeans(Speeds(*left, turn), Speeds(*right, turn)),
             core::PairMeans(Drifts(*left), Drifts(*right)), Falls(*left) + Falls(*right),
             left->trials.size() + right->trials.size());
}

std::string AgentLine(const params::WalkSource& walk,
                      const std::vector<league::DirectionTrials>& directions) {
  if (!walk.agent) return {};
  if (walk.agent->sets.size() == 1)
    return fmt::format("agent `{}` walks with its one set `{}`\n", walk.name,
                       directions.front().set_name);
  std::vector<std::string> used;
  for (const auto& d : directions) used.push_back(fmt::format("{}: {}", d.label, d.set_name));
  return fmt::format("agent `{}` walked with its switching rule: {}{}\n", walk.name,
                     core::Join(used, ", "),
                     walk.agent->switching == agent::behavior::SwitchingRule::kFinal
                         ? " (no ball on the field, so the positioning set does not engage)"
                         : "");
}

}  // namespace

std::string RenderSpeedRunTable(const league::SpeedRunConfig& config,
                                const params::WalkSource& walk,
                                const std::vector<league::DirectionTrials>& directions) {
  std::string out = fmt::format("{:<12} {:>10} {:>8} {:>9} {:>7}\n", "direction",
                                config.turn ? "deg/s" : "m/s", "se", "drift m", "falls");
  int failures = 0;
  for (const auto& d : directions) {
    out += Row(d.label, Speeds(d, config.turn), Drifts(d), Falls(d), d.trials.size());
    failures += PhysicsFailures(d);
  }
  out += SidewaysRow(directions, config.turn);
  out += AgentLine(walk, directions);
  out += fmt::format(
      "walk `{}` ({}), {} profile, {:g} s from a complete stop, {} trial(s) per direction, "
      "seed {}{}\n",
      walk.name, walk.hash, config.ProfileLabel(), config.seconds, config.trials,
      config.seed,
      failures ? fmt::format(", {} trials ended by a physics failure", failures) : std::string());
  return out;
}

std::string RenderSpeedRunJson(const league::SpeedRunConfig& config,
                               const params::WalkSource& walk,
                               const std::vector<league::DirectionTrials>& directions) {
  std::string out;
  for (const auto& d : directions) {
    const auto sp = core::Summarize(Speeds(d, config.turn));
    nlohmann::json j;
    j["walk"] = walk.name;
    j["walk_hash"] = walk.hash;
    j["set"] = d.set_name;
    j["profile"] = config.ProfileLabel();
    j["seed"] = config.seed;
    j["build"] = config.build;
    j["direction"] = d.label;
    j["direction_deg"] = d.direction_deg;
    j["seconds"] = config.seconds;
    j["trials"] = d.trials.size();
    j[config.turn ? "mean_turn_rate_deg_s" : "mean_speed_m_s"] = sp.mean;
    j["se"] = std::isfinite(sp.se) ? nlohmann::json(sp.se) : nlohmann::json(nullptr);
    j["mean_drift_m"] = core::Mean(Drifts(d));
    j["falls"] = Falls(d);
    j["physics_failures"] = PhysicsFailures(d);
    nlohmann::json per_trial = nlohmann::json::array();
    for (const auto& t : d.trials)
      per_trial.push_back({{"seed", t.seed},
                           {"distance_m", t.distance_m},
                           {"drift_m", t.drift_m},
                           {"turned_deg", t.turned_deg},
                           {"falls", t.falls},
                           {"time_fallen_s", t.time_fallen_s},
                           {"physics_failure", t.physics_failure}});
    j["per_trial"] = per_trial;
    out += j.dump() + "\n";
  }
  return out;
}

}  // namespace reports
