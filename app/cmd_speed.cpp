// holowalk speed: directional walking speeds (DESIGN 6.2, 9; the paper's Table 2).

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "agent/behavior/set_switching.h"
#include "app/commands.h"
#include "app/server_speed.h"
#include "app/flag_ranges.h"
#include "protocols/limits.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "exec/progress.h"
#include "core/random.h"
#include "core/stats.h"
#include "core/text.h"
#include "league/speed_store.h"
#include "app/replay_support.h"
#include "params/content_hash.h"
#include "params/agent_def.h"
#include "params/lookup.h"
#include "params/parameter_set.h"
#include "protocols/speed_run.h"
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
  std::string server;          ///< HOST[:PORT] of a SimSpark server's agent port; empty: the world
  uint16_t monitor_port = 3200;  ///< its monitor/trainer port (same host)
  std::string server_version;  ///< what the server is (the campaign's profile is "server VERSION")
  ReplayOutput replay;  ///< replay.path: a folder, one replay per trial
};

/// One trial, in holowalk's world or in a SimSpark server.
using TrialRunner = std::function<protocols::SpeedTrialResult(const protocols::SpeedTrialConfig&,
                                                            const agent::walk::WalkParams&)>;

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

std::string DirectionLabel(double deg, bool turn) {
  if (turn) return "turn";
  if (deg == 0.0) return "forward";
  if (deg == 90.0) return "left";
  if (deg == 180.0 || deg == -180.0) return "backward";
  if (deg == -90.0) return "right";
  return fmt::format("{:g} deg", deg);
}

// What walks in a speed run: a parameter set, or an agent whose switching rule picks a set per
// direction (DESIGN 6.2: the rule is applied to a target 10 m away along d with turning
// suppressed, so the bearing to the target stays d; with no ball, positioning never engages).
struct Walk {
  std::string name;
  std::string hash;
  std::optional<params::AgentDefinition> agent;
  std::optional<params::ParameterSet> set;

  const params::ParameterSet& SetFor(double direction_deg, bool turn) const {
    if (set) return *set;
    using agent::behavior::SetRole;
    agent::behavior::SwitchingParams switching;
    const double bearing = turn ? 180.0 : std::abs(std::remainder(direction_deg, 360.0));
    SetRole role = agent->switching == agent::behavior::SwitchingRule::kSingle
                       ? SetRole::kWalk
                       : SetRole::kGoToTarget;
    for (int i = 0; i < 2; ++i)  // settle the hysteresis: the bearing never changes
      role = agent::behavior::ChooseSet(switching, agent->switching, role,
                                        std::numeric_limits<double>::infinity(), bearing);
    for (const auto& s : agent->sets)
      if (s.role == role) return s.set;
    return agent->sets.front().set;
  }

  // A speed store's recorded hashes, read against this walk (params/content_hash.h).
  league::SpeedStore::HashMigration HashMigration() const {
    return [this](std::string_view kind, const std::string& set_name, const std::string& recorded) {
      if (kind == "walk") {
        return agent ? params::MigratedOrRecorded(params::HashedKind::kAgent, recorded,
                                                  {agent->agent_hash, agent->legacy_hash})
                     : params::MigratedOrRecorded(params::HashedKind::kSet, recorded,
                                                  {set->content_hash, set->legacy_hash});
      }
      std::vector<const params::ParameterSet*> sets;
      if (set) sets.push_back(&*set);
      if (agent)
        for (const auto& s : agent->sets) sets.push_back(&s.set);
      for (const auto* s : sets)
        if (s->meta.name == set_name)
          return params::MigratedOrRecorded(params::HashedKind::kSet, recorded,
                                            {s->content_hash, s->legacy_hash});
      return recorded;
    };
  }
};

// A name is a parameter set when params/sets has it, else an agent; a path is an agent file
// when it has [agent] name.
Walk LoadWalk(const std::string& name_or_path) {
  Walk walk;
  bool is_agent = false;
  if (params::LooksLikePath(name_or_path)) {
    is_agent = core::Document::LoadToml(name_or_path).Has("agent.name");
  } else {
    using params::ParamsKind;
    const auto set = params::LookUpParamsFile(ParamsKind::kSet, name_or_path);
    const auto agent = params::LookUpParamsFile(ParamsKind::kAgent, name_or_path);
    if (!set.found && !agent.found) {
      std::vector<std::string> all = set.known;
      all.insert(all.end(), agent.known.begin(), agent.known.end());
      throw core::UsageError(
          "--walk `{}` is neither a parameter set (params/sets: {}) nor an agent (params/agents: "
          "{}){}",
          name_or_path, core::Join(set.known, ", "), core::Join(agent.known, ", "),
          core::DidYouMean(name_or_path, all));
    }
    is_agent = !set.found;
  }
  if (is_agent) {
    walk.agent = params::LoadAgentDefinition(name_or_path);
    walk.name = walk.agent->name;
    walk.hash = walk.agent->agent_hash;
  } else {
    walk.set = params::LoadParameterSet(name_or_path);
    walk.name = walk.set->meta.name;
    walk.hash = walk.set->content_hash;
  }
  return walk;
}

struct DirectionSummary {
  std::string label;
  double direction_deg = 0;
  std::vector<protocols::SpeedTrialResult> trials;
  std::string set_name;  ///< the parameter set that walked (an agent's rule picks it)
};

std::string Cell(double value, int precision) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value, precision) : std::string("n/a");
}

std::atomic<bool> g_stop{false};

extern "C" void OnSpeedStopSignal(int) {
  g_stop.store(true);
  static const char kMessage[] =
      "\nspeed: stopping after the trial in flight (finished trials are stored); Ctrl-C again "
      "quits at once\n";
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
}

// While a stored campaign plays, SIGINT/SIGTERM ask it to stop after the trial in flight; the
// second one ends the process at once (every finished trial is already committed).

// `--db`: the campaign of this walk and profile in the store; its trial list is stored before
// play, only the trials without a result are played, and the summaries are read back from the
// store (bit-exact doubles), so the table is the one an uninterrupted run without --db prints.
template <typename TrialConfig>
std::vector<DirectionSummary> RunStoredCampaign(const SpeedOptions& o, const Walk& walk,
                                                const std::vector<double>& directions,
                                                const std::string& profile_label,
                                                const TrialConfig& trial_config,
                                                const TrialRunner& run_trial) {
  league::SpeedCampaignConfig campaign_config;
  campaign_config.walk = walk.name;
  campaign_config.walk_kind = walk.agent ? "agent" : "set";
  campaign_config.walk_hash = walk.hash;
  campaign_config.walk_source = o.walk;
  campaign_config.switching =
      walk.agent ? std::string(agent::behavior::SwitchingRuleName(walk.agent->switching)) : "";
  campaign_config.profile = profile_label;
  campaign_config.seed = o.seed;
  campaign_config.seconds = o.seconds;
  campaign_config.stand_seconds = o.stand_seconds;

  std::vector<league::SpeedTrialPlan> plan;
  std::vector<const params::ParameterSet*> sets;  // per direction
  for (double d : directions) {
    const params::ParameterSet& set = walk.SetFor(d, o.turn);
    sets.push_back(&set);
    for (int t = 0; t < o.trials; ++t) {
      plan.push_back(league::SpeedTrialPlan{DirectionLabel(d, o.turn), d, o.turn, t,
                                            league::SpeedTrialSeed(o.seed, t), set.meta.name,
                                            set.content_hash});
    }
  }
  league::SpeedStore store = league::SpeedStore::OpenForWriting(o.db);
  if (const int migrated = store.MigrateHashes(walk.name, walk.HashMigration()))
    fmt::print(stderr, "speed: store {}: migrated {} recorded hashes to canonical content hashes\n",
               store.path(), migrated);
  const league::SpeedCampaign campaign =
      store.FindOrCreateCampaign(campaign_config, VersionString());
  const std::vector<league::SpeedTrial> trials = store.PlanTrials(campaign.id, plan);
  std::map<std::string, const params::ParameterSet*> set_of_direction;
  for (size_t di = 0; di < directions.size(); ++di)
    set_of_direction[DirectionLabel(directions[di], o.turn)] = sets[di];

  league::SpeedPlayOptions play;
  play.build = VersionString();
  play.stop = &g_stop;
  play.progress_interval_s = 5.0;
  league::SpeedPlaySummary summary;
  {
    ScopedStopSignals signals(g_stop, OnSpeedStopSignal);
    size_t stored = 0;
    for (const auto& t : trials) stored += store.Result(t.id) ? 1 : 0;
    fmt::print(
        stderr,
        "speed: store {}, campaign of walk `{}` ({} profile): {} of {} trials stored, {} to play\n",
        store.path(), campaign.config.walk, campaign.config.profile, stored, trials.size(),
        trials.size() - stored);
    summary = league::PlayMissingSpeedTrials(
        store, trials,
        [&](const league::SpeedTrial& t) {
          return run_trial(trial_config(t.plan.direction_deg, t.plan.seed),
                           set_of_direction.at(t.plan.direction)->walk);
        },
        play, std::cerr);
  }
  if (summary.interrupted) {
    throw core::RuntimeError(
        "speed interrupted: {} of {} trials stored ({} played now); run the same command again "
        "to play the rest",
        summary.already_done + summary.played, summary.planned, summary.played);
  }

  std::vector<DirectionSummary> summaries;
  size_t next = 0;
  for (size_t di = 0; di < directions.size(); ++di) {
    DirectionSummary s{
        DirectionLabel(directions[di], o.turn), directions[di], {}, sets[di]->meta.name};
    for (int t = 0; t < o.trials; ++t, ++next) {
      const auto record = store.Result(trials[next].id);
      HOLOWALK_CHECK(record.has_value(), "speed trial {} has no result after play",
                     trials[next].id);
      s.trials.push_back(record->result);
    }
    summaries.push_back(std::move(s));
  }
  return summaries;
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

void RunSpeed(const SpeedOptions& o) {
  if (o.trials < 1) throw core::UsageError("--trials {} must be at least 1", o.trials);
  if (!(o.seconds > 0)) throw core::UsageError("--seconds {} must be positive", o.seconds);
  if (!(o.stand_seconds >= 0))
    throw core::UsageError("--stand-seconds {} must not be negative", o.stand_seconds);
  const auto profile = referee::ProfileByName(o.profile);
  // A SimSpark server plays by its own physics; its campaigns are marked with its version.
  const std::string profile_label =
      o.server.empty() ? std::string(referee::ProfileName(profile)) : ServerProfileLabel(o);
  CheckReplayOutput(o.replay);
  if (!o.replay.path.empty() && !std::filesystem::is_directory(o.replay.path))
    throw core::UsageError("--replay {}: not a folder (one replay per trial is written there)",
                           o.replay.path);
  const Walk walk = LoadWalk(o.walk);

  std::vector<double> directions;
  if (o.turn) {
    if (!o.directions.empty() || !o.direction_range.empty())
      throw core::UsageError("--turn turns in place; it takes no --direction or --directions");
    directions = {0.0};
  } else {
    for (const auto& d : o.directions) directions.push_back(ParseDirection(d));
    if (!o.direction_range.empty())
      for (double d : ParseRange(o.direction_range)) directions.push_back(d);
    if (directions.empty()) directions = {0.0, 180.0, 90.0, -90.0};  // Table 2's directions
  }

  fmt::print(stderr, "speed: `{}` ({}), {} profile, {} trial{} x {:g} s per direction, seed {}\n",
             walk.name, walk.hash, profile_label, o.trials,
             o.trials == 1 ? "" : "s", o.seconds, o.seed);
  auto trial_config = [&](double direction_deg, uint64_t seed) {
    protocols::SpeedTrialConfig config;
    config.profile = profile;
    config.seed = seed;
    config.direction_deg = direction_deg;
    config.turn = o.turn;
    config.hold_heading = o.hold_heading;
    config.walk_s = o.seconds;
    config.stand_s = o.stand_seconds;
    if (!o.replay.path.empty()) {
      const params::ParameterSet& set = walk.SetFor(direction_deg, o.turn);
      const std::string label = DirectionLabel(direction_deg, o.turn);
      ReplayOutput out = o.replay;
      out.path = (std::filesystem::path(o.replay.path) /
                  fmt::format("{}-{}-seed{}.hwr", set.meta.name, label, seed)).string();
      const auto cycles = std::llround(config.stand_s / 0.02) + std::llround(config.walk_s / 0.02);
      config.observer = RecordRunTo(
          out, "speed", cycles, set.meta.name,
          {{"walk", walk.name}, {"set", set.meta.name}, {"set_hash", set.content_hash},
           {"direction", label}, {"direction_deg", direction_deg}, {"seed", seed},
           {"profile", std::string(referee::ProfileName(profile))}, {"stand_s", config.stand_s},
           {"walk_s", config.walk_s}},
          fmt::format("{} {} (seed {}, {:g} s)", set.meta.name, label, seed, config.walk_s));
    }
    return config;
  };

  if (o.hold_heading && !o.db.empty())
    throw core::UsageError(
        "--hold-heading with --db `{}`: speed stores keep Table 2's protocol (one command, no turn; "
        "DESIGN 6.2) and do not record the heading mode; run --hold-heading without --db",
        o.db);
  if (o.hold_heading && o.turn)
    throw core::UsageError("--hold-heading with --turn: a turn-in-place trial has no heading to hold; "
                           "give one of them");
  std::unique_ptr<ServerSpeedSession> session;
  TrialRunner run_trial = protocols::RunSpeedTrial;
  if (!o.server.empty()) {
    ServerSpeedConfig server_config;
    server_config.agent_port = simspark::ParseEndpoint(o.server, 3100, "--server");
    server_config.monitor_port = {server_config.agent_port.host, o.monitor_port};
    session = std::make_unique<ServerSpeedSession>(server_config);
    fmt::print(stderr, "speed: SimSpark server {}\n", session->ServerDescription());
    run_trial = [&session](const protocols::SpeedTrialConfig& c, const agent::walk::WalkParams& w) {
      return session->RunTrial(c, w);
    };
  }
  std::vector<DirectionSummary> summaries;
  if (o.db.empty()) {
    exec::ProgressConfig progress_config;
    progress_config.unit = "trials";
    exec::ProgressPrinter progress(
        std::cerr,
        exec::Progress(directions.size() * static_cast<size_t>(o.trials), 0,
                       exec::ProgressPrinter::SteadyClock()(), progress_config),
        exec::ProgressPrinter::SteadyClock(), 5.0);
    for (size_t di = 0; di < directions.size(); ++di) {
      DirectionSummary summary{DirectionLabel(directions[di], o.turn), directions[di], {}, ""};
      const params::ParameterSet& set = walk.SetFor(directions[di], o.turn);
      summary.set_name = set.meta.name;
      for (int t = 0; t < o.trials; ++t) {
        // Trial t of every direction shares its seed, so directions see the same start poses.
        summary.trials.push_back(run_trial(
            trial_config(directions[di], league::SpeedTrialSeed(o.seed, t)), set.walk));
        progress.Add();
      }
      summaries.push_back(std::move(summary));
    }
  } else {
    summaries = RunStoredCampaign(o, walk, directions, profile_label, trial_config, run_trial);
  }

  auto speeds = [&](const DirectionSummary& s) {
    std::vector<double> v;
    for (const auto& t : s.trials) v.push_back(o.turn ? t.turn_rate_deg_s : t.speed_m_s);
    return v;
  };
  auto drifts = [](const DirectionSummary& s) {
    std::vector<double> v;
    for (const auto& t : s.trials) v.push_back(t.drift_m);
    return v;
  };
  auto falls = [](const DirectionSummary& s) {
    int n = 0;
    for (const auto& t : s.trials) n += t.fell() ? 1 : 0;
    return n;
  };
  auto failures = [](const DirectionSummary& s) {
    int n = 0;
    for (const auto& t : s.trials) n += t.physics_failure ? 1 : 0;
    return n;
  };

  // Sideways = the mean of left and right (per trial), when both were run.
  std::optional<DirectionSummary> sideways;
  const DirectionSummary* left = nullptr;
  const DirectionSummary* right = nullptr;
  for (const auto& s : summaries) {
    if (!o.turn && s.direction_deg == 90.0) left = &s;
    if (!o.turn && s.direction_deg == -90.0) right = &s;
  }

  if (o.json) {
    for (const auto& s : summaries) {
      const auto sp = core::Summarize(speeds(s));
      nlohmann::json j;
      j["walk"] = walk.name;
      j["walk_hash"] = walk.hash;
      j["set"] = s.set_name;
      j["profile"] = profile_label;
      j["seed"] = o.seed;
      j["build"] = VersionString();
      j["direction"] = s.label;
      j["direction_deg"] = s.direction_deg;
      j["seconds"] = o.seconds;
      j["trials"] = s.trials.size();
      j[o.turn ? "mean_turn_rate_deg_s" : "mean_speed_m_s"] = sp.mean;
      j["se"] = std::isfinite(sp.se) ? nlohmann::json(sp.se) : nlohmann::json(nullptr);
      j["mean_drift_m"] = core::Mean(drifts(s));
      j["falls"] = falls(s);
      j["physics_failures"] = failures(s);
      nlohmann::json per_trial = nlohmann::json::array();
      for (const auto& t : s.trials) {
        per_trial.push_back({{"seed", t.seed},
                             {"distance_m", t.distance_m},
                             {"drift_m", t.drift_m},
                             {"turned_deg", t.turned_deg},
                             {"falls", t.falls},
                             {"time_fallen_s", t.time_fallen_s},
                             {"physics_failure", t.physics_failure}});
      }
      j["per_trial"] = per_trial;
      fmt::print("{}\n", j.dump());
    }
    return;
  }

  const char* unit = o.turn ? "deg/s" : "m/s";
  fmt::print("{:<12} {:>10} {:>8} {:>9} {:>7}\n", "direction", unit, "se", "drift m", "falls");
  auto row = [&](const std::string& label, const std::vector<double>& v,
                 const std::vector<double>& drift, int fell, size_t n) {
    const auto sp = core::Summarize(v);
    fmt::print("{:<12} {:>10} {:>8} {:>9} {:>7}\n", label, Cell(sp.mean, 3), Cell(sp.se, 3),
               Cell(core::Mean(drift), 3), fmt::format("{}/{}", fell, n));
  };
  for (const auto& s : summaries) row(s.label, speeds(s), drifts(s), falls(s), s.trials.size());
  if (left && right) {
    std::vector<double> mean_lr, drift_lr;
    const auto l = speeds(*left), r = speeds(*right);
    const auto dl = drifts(*left), dr = drifts(*right);
    mean_lr = core::PairMeans(l, r);
    drift_lr = core::PairMeans(dl, dr);
    row("sideways", mean_lr, drift_lr, falls(*left) + falls(*right),
        left->trials.size() + right->trials.size());
  }
  if (walk.agent && walk.agent->sets.size() == 1) {
    fmt::print("agent `{}` walks with its one set `{}`\n", walk.name, summaries.front().set_name);
  } else if (walk.agent) {
    std::vector<std::string> used;
    for (const auto& s : summaries) used.push_back(fmt::format("{}: {}", s.label, s.set_name));
    fmt::print("agent `{}` walked with its switching rule: {}{}\n", walk.name, core::Join(used, ", "),
               walk.agent->switching == agent::behavior::SwitchingRule::kFinal
                   ? " (no ball on the field, so the positioning set does not engage)"
                   : "");
  }
  int total_failures = 0;
  for (const auto& s : summaries) total_failures += failures(s);
  fmt::print("walk `{}` ({}), {} profile, {:g} s from a complete stop, {} trial(s) per direction, "
             "seed {}{}\n",
             walk.name, walk.hash, profile_label, o.seconds, o.trials,
             o.seed,
             total_failures ? fmt::format(", {} trials ended by a physics failure", total_failures)
                            : std::string());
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
