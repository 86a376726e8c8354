#pragma once
// The directional speed protocol (DESIGN 6.2, the paper's Table 2): beam one robot to the field
// centre facing +x with the start-pose jitter of DESIGN 6.1, no ball on the field, stand 1 s,
// then walk in direction d relative to the starting heading with no turn at full speed, and
// measure the torso's displacement along d (and the drift across it). `--turn` trials turn in
// place at the set's full turn instead. The world, not the agent, decides falls: torso below
// 0.25 m or its up axis below 0.6 in z. Raw measurements only; statistics live with the callers.

#include <cstdint>
#include <functional>
#include <string>

#include "agent/walk/walk_params.h"
#include "referee/field_model.h"
#include "referee/physics_profile.h"

namespace referee {
class Simulation;
}  // namespace referee

namespace protocols {

struct SpeedTrialConfig {
  referee::FieldModel field = referee::Field2011();
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFast;
  uint64_t seed = 0;               ///< this trial's seed (jitter and every other stream)
  double direction_deg = 0.0;      ///< 0 forward, 90 left, 180 backward, -90 right
  bool turn = false;               ///< turn in place (counter-clockwise) instead of walking
  /// Hold the starting heading: each cycle the walk is asked for direction d relative to the
  /// starting heading and a turn correcting the heading error, as an agent's holonomic policy
  /// walks (agent::Walker targets). Off: one fixed command with no turn (DESIGN 6.2).
  bool hold_heading = false;
  double stand_s = 1.0;            ///< standing before the walk starts
  double walk_s = 10.0;            ///< measured walking time
  double jitter_position_m = 0.05; ///< uniform +-, each of x and y (DESIGN 6.1)
  double jitter_heading_deg = 10.0;///< uniform +-
  /// Called after every cycle (replays); may not change the run.
  std::function<void(const referee::Simulation&)> observer;
};

struct SpeedTrialResult {
  uint64_t seed = 0;
  double direction_deg = 0.0;
  double distance_m = 0.0;       ///< torso displacement along d over the walk (signed)
  double drift_m = 0.0;          ///< displacement across d (positive = to the left of d)
  double speed_m_s = 0.0;        ///< distance_m / walk_s
  double turned_deg = 0.0;       ///< heading change over the walk (turn trials; unwrapped)
  double turn_rate_deg_s = 0.0;
  int falls = 0;                 ///< upright -> fallen transitions seen by the world
  double time_fallen_s = 0.0;
  bool fell() const { return falls > 0; }
  bool physics_failure = false;  ///< the run ended early on a physics failure (NaN, explosion)
  std::string error;             ///< its message
  double simulated_s = 0.0;
  double wall_s = 0.0;
};

/// Runs one trial of a single-set walk.
SpeedTrialResult RunSpeedTrial(const SpeedTrialConfig& config, const agent::walk::WalkParams& walk);


}  // namespace protocols
