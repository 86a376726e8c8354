#pragma once
// A speed campaign as `holowalk speed` runs it (DESIGN 6.2; the paper's Table 2): trials of one
// walk in a list of directions, trial t of every direction sharing its seed (the same start
// pose), each a protocols::RunSpeedTrial. Without a store the trials play here in order, with a
// progress line; with one (league/speed_store.h) its trial list is stored before play, only the
// trials without a result are played, and every result is read back from the store (bit-exact
// doubles), so the figures are those of an uninterrupted run without a store.

#include <atomic>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "params/walk_source.h"
#include "protocols/speed_run.h"
#include "referee/physics_profile.h"

namespace league {

/// One trial of a walk's parameters, in holowalk's world or in a SimSpark server.
using TrialRunner = std::function<protocols::SpeedTrialResult(const protocols::SpeedTrialConfig&,
                                                            const agent::walk::WalkParams&)>;

struct SpeedRunConfig {
  std::string walk_source;  ///< the name or path the user gave (stored with a campaign)
  std::vector<double> directions_deg;
  bool turn = false;          ///< turn in place (one "direction")
  bool hold_heading = false;  ///< see protocols::SpeedTrialConfig (not with a store)
  double seconds = 10.0;
  double stand_seconds = 1.0;
  int trials = 20;
  std::uint64_t seed = 1;
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFast;
  std::string db;     ///< the speed store; empty: none
  std::string build;  ///< stored with the campaign and every result
  const std::atomic<bool>* stop = nullptr;  ///< with a store: checked between trials
  /// What the trials ran in, as stored and printed: the profile's name in holowalk's world,
  /// "server VERSION" in a SimSpark server. Empty: the profile's name.
  std::string profile_label;
  /// Plays one trial: protocols::RunSpeedTrial (holowalk's world) when empty, or a SimSpark
  /// server's runner (app/server_speed.h).
  TrialRunner run_trial;
  /// Called on each trial's configuration before it plays, with the set that walks (a replay
  /// recorder attaches its observer); may be empty.
  std::function<void(protocols::SpeedTrialConfig&, const params::ParameterSet&)> prepare_trial;

  std::string ProfileLabel() const;
};

/// The trials of one direction, in trial order.
struct DirectionTrials {
  std::string label;  ///< "forward", "left", "30 deg", "turn"
  double direction_deg = 0;
  std::vector<protocols::SpeedTrialResult> trials;
  std::string set_name;  ///< the parameter set that walked (an agent's rule picks it)
};

/// "forward", "left", "backward", "right", "30 deg"; "turn" for turn-in-place trials.
std::string DirectionLabel(double deg, bool turn);

/// Plays the campaign (see the file comment); logs on `log`. Usage errors for settings a store
/// cannot keep; an interrupted stored campaign is a runtime error saying how to go on.
std::vector<DirectionTrials> RunSpeedCampaign(const SpeedRunConfig& config,
                                              const params::WalkSource& walk, std::ostream& log);

}  // namespace league
