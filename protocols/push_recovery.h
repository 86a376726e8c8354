#pragma once
// The push-recovery protocol (the walk's acceptance check): one robot walks on a walk set, a
// horizontal force on its torso topples it forwards or backwards, and the world watches whether
// its walker gets up with joint commands alone and stands again: torso centre above 0.3 m and
// its up axis above 0.8 in z, without a break, for 1 s, within 10 s of the push. The walker
// keeps its walk command throughout, so a robot that stands again walks on. Raw measurements
// only; rates live with the callers.
//
//   protocols::PushTrialConfig c;
//   c.seed = 7;
//   c.push_direction_deg = 180;   // push toward the robot's back: it falls onto its back
//   const auto r = protocols::RunPushTrial(c, walk_params);
//   if (r.toppled && r.stood_again) ... r.time_to_stand_s ...

#include <cstdint>
#include <string>

#include "agent/walk/walk_params.h"
#include "referee/field_model.h"
#include "referee/physics_profile.h"

namespace protocols {

/// Standing again, as the protocol defines it.
inline constexpr double kStandingTorsoHeightM = 0.3;
inline constexpr double kStandingUprightness = 0.8;
inline constexpr double kStandingHoldS = 1.0;

struct PushTrialConfig {
  referee::FieldModel field = referee::Field2011();
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFast;
  uint64_t seed = 0;                  ///< start jitter, push timing and force from streams of it
  double walk_direction_deg = 0.0;    ///< walk direction relative to the heading (0 forward)
  double push_direction_deg = 0.0;    ///< push relative to the heading: 0 forward (falls on its
                                      ///< front), 180 backward (falls on its back)
  double push_force_n = 40.0;         ///< horizontal force at the torso centre...
  double push_force_jitter_n = 5.0;   ///< ... uniform +- this
  double push_s = 0.3;                ///< ... for this long
  double walk_before_push_s = 2.0;    ///< walking before the push ...
  double push_time_jitter_s = 0.4;    ///< ... plus uniform [0, this) (any point of the step)
  double recover_s = 10.0;            ///< the standing window must be complete by then
  double walk_after_s = 2.0;          ///< watched after the robot stands again
  double jitter_position_m = 0.05;    ///< start pose jitter, as the speed protocol
  double jitter_heading_deg = 180.0;  ///< uniform +-: lying headings differ from trial to trial
};

struct PushTrialResult {
  uint64_t seed = 0;
  bool toppled = false;           ///< the world saw the robot fallen after the push
  bool stood_again = false;       ///< a full standing window ended within recover_s
  double time_to_stand_s = -1.0;  ///< push start to the start of that window (-1: never)
  int getups = 0;                 ///< get-ups the walker started (retries count)
  double walked_after_m = 0.0;    ///< torso travel in the walk_after_s after standing again
  bool fell_after = false;        ///< fallen again (world's test) in that time
  bool physics_failure = false;
  std::string error;
  double simulated_s = 0.0;
};

/// Runs one trial with the walker's default configuration on this walk set.
PushTrialResult RunPushTrial(const PushTrialConfig& config, const agent::walk::WalkParams& walk);

}  // namespace protocols
