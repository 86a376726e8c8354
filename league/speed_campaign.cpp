#include "league/speed_campaign.h"

#include <map>

#include <fmt/format.h>

#include "agent/behavior/set_switching.h"
#include "core/error.h"
#include "exec/progress.h"
#include "league/speed_store.h"

namespace league {
namespace {

protocols::SpeedTrialConfig TrialConfig(const SpeedRunConfig& c, double direction_deg,
                                        std::uint64_t seed, const params::ParameterSet& set) {
  protocols::SpeedTrialConfig config;
  config.profile = c.profile;
  config.seed = seed;
  config.direction_deg = direction_deg;
  config.turn = c.turn;
  config.hold_heading = c.hold_heading;
  config.walk_s = c.seconds;
  config.stand_s = c.stand_seconds;
  if (c.prepare_trial) c.prepare_trial(config, set);
  return config;
}

protocols::SpeedTrialResult RunTrial(const SpeedRunConfig& c,
                                     const protocols::SpeedTrialConfig& config,
                                     const agent::walk::WalkParams& walk) {
  return c.run_trial ? c.run_trial(config, walk) : protocols::RunSpeedTrial(config, walk);
}

std::vector<DirectionTrials> PlayHere(const SpeedRunConfig& c, const params::WalkSource& walk,
                                      std::ostream& log) {
  exec::ProgressConfig progress_config;
  progress_config.unit = "trials";
  exec::ProgressPrinter progress(
      log,
      exec::Progress(c.directions_deg.size() * static_cast<size_t>(c.trials), 0,
                     exec::ProgressPrinter::SteadyClock()(), progress_config),
      exec::ProgressPrinter::SteadyClock(), 5.0);
  std::vector<DirectionTrials> out;
  for (const double d : c.directions_deg) {
    const params::ParameterSet& set = walk.SetFor(d, c.turn);
    DirectionTrials direction{DirectionLabel(d, c.turn), d, {}, set.meta.name};
    for (int t = 0; t < c.trials; ++t) {
      // Trial t of every direction shares its seed, so directions see the same start poses.
      direction.trials.push_back(
          RunTrial(c, TrialConfig(c, d, SpeedTrialSeed(c.seed, t), set), set.walk));
      progress.Add();
    }
    out.push_back(std::move(direction));
  }
  return out;
}

SpeedCampaignConfig CampaignConfig(const SpeedRunConfig& c, const params::WalkSource& walk) {
  SpeedCampaignConfig config;
  config.walk = walk.name;
  config.walk_kind = walk.agent ? "agent" : "set";
  config.walk_hash = walk.hash;
  config.walk_source = c.walk_source;
  config.switching =
      walk.agent ? std::string(agent::behavior::SwitchingRuleName(walk.agent->switching)) : "";
  config.profile = c.ProfileLabel();
  config.seed = c.seed;
  config.seconds = c.seconds;
  config.stand_seconds = c.stand_seconds;
  return config;
}

std::vector<DirectionTrials> PlayStored(const SpeedRunConfig& c, const params::WalkSource& walk,
                                        std::ostream& log) {
  std::vector<SpeedTrialPlan> plan;
  std::map<std::string, const params::ParameterSet*> set_of_direction;
  for (const double d : c.directions_deg) {
    const params::ParameterSet& set = walk.SetFor(d, c.turn);
    set_of_direction[DirectionLabel(d, c.turn)] = &set;
    for (int t = 0; t < c.trials; ++t)
      plan.push_back(SpeedTrialPlan{DirectionLabel(d, c.turn), d, c.turn, t,
                                    SpeedTrialSeed(c.seed, t), set.meta.name, set.content_hash});
  }
  SpeedStore store = SpeedStore::OpenForWriting(c.db);
  const auto migrate = [&walk](std::string_view kind, const std::string& set_name,
                               const std::string& recorded) {
    return walk.Migrated(kind, set_name, recorded);
  };
  if (const int migrated = store.MigrateHashes(walk.name, migrate))
    log << fmt::format("speed: store {}: migrated {} recorded hashes to canonical content hashes\n",
                       store.path(), migrated);
  const SpeedCampaign campaign = store.FindOrCreateCampaign(CampaignConfig(c, walk), c.build);
  const std::vector<SpeedTrial> trials = store.PlanTrials(campaign.id, plan);
  size_t stored = 0;
  for (const auto& t : trials) stored += store.Result(t.id) ? 1 : 0;
  log << fmt::format(
      "speed: store {}, campaign of walk `{}` ({} profile): {} of {} trials stored, {} to play\n",
      store.path(), campaign.config.walk, campaign.config.profile, stored, trials.size(),
      trials.size() - stored);
  log.flush();
  SpeedPlayOptions play;
  play.build = c.build;
  play.stop = c.stop;
  play.progress_interval_s = 5.0;
  const SpeedPlaySummary summary = PlayMissingSpeedTrials(
      store, trials,
      [&](const SpeedTrial& t) {
        const params::ParameterSet& set = *set_of_direction.at(t.plan.direction);
        return RunTrial(c, TrialConfig(c, t.plan.direction_deg, t.plan.seed, set), set.walk);
      },
      play, log);
  if (summary.interrupted)
    throw core::RuntimeError(
        "speed interrupted: {} of {} trials stored ({} played now); run the same command again "
        "to play the rest",
        summary.already_done + summary.played, summary.planned, summary.played);
  std::vector<DirectionTrials> out;
  size_t next = 0;
  for (const double d : c.directions_deg) {
    DirectionTrials direction{DirectionLabel(d, c.turn), d, {},
                              set_of_direction.at(DirectionLabel(d, c.turn))->meta.name};
    for (int t = 0; t < c.trials; ++t, ++next) {
      const auto record = store.Result(trials[next].id);
      HOLOWALK_CHECK(record.has_value(), "speed trial {} has no result after play",
                     trials[next].id);
      direction.trials.push_back(record->result);
    }
    out.push_back(std::move(direction));
  }
  return out;
}

}  // namespace

std::string SpeedRunConfig::ProfileLabel() const {
  return profile_label.empty() ? std::string(referee::ProfileName(profile)) : profile_label;
}

std::string DirectionLabel(double deg, bool turn) {
  if (turn) return "turn";
  if (deg == 0.0) return "forward";
  if (deg == 90.0) return "left";
  if (deg == 180.0 || deg == -180.0) return "backward";
  if (deg == -90.0) return "right";
  return fmt::format("{:g} deg", deg);
}

std::vector<DirectionTrials> RunSpeedCampaign(const SpeedRunConfig& config,
                                              const params::WalkSource& walk, std::ostream& log) {
  if (config.hold_heading && !config.db.empty())
    throw core::UsageError(
        "--hold-heading with --db `{}`: speed stores keep Table 2's protocol (one command, no "
        "turn; DESIGN 6.2) and do not record the heading mode; run --hold-heading without --db",
        config.db);
  if (config.hold_heading && config.turn)
    throw core::UsageError(
        "--hold-heading with --turn: a turn-in-place trial has no heading to hold; give one of "
        "them");
  return config.db.empty() ? PlayHere(config, walk, log) : PlayStored(config, walk, log);
}

}  // namespace league
