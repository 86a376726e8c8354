#pragma once
// Joint servo: target angles -> the hinge velocity commands SimSpark takes (rad/s), within the
// joint ranges and the 6.1395 rad/s limit (agent/joints.h).
//
// Timing (DESIGN 3): the percept an agent answers was built before the physics step that is
// now running with the previous command, and the new command drives the step after it. The
// predictive servo therefore predicts where the joint will be when its command starts,
// sensed + previous command * dt, and asks for gain * (target - predicted) / dt, so one
// command of gain 1 would close the whole error in one step. The released UT servo
// (utaustinvilla-walk.md 2.9) is a PD on degrees, 0.15 e + 0.01 (e - e_prev) rad/s, which
// closes ~17% of the error per cycle (time constant ~6 cycles); it is kept as an option.
// Both are capped at the speed limit and never command a joint past its range (the command
// is limited so that predicted + v dt stays inside it).

#include "agent/joints.h"

namespace agent {

enum class ServoKind { kPredictive, kReleasedPd };

struct ServoParams {
  ServoKind kind = ServoKind::kPredictive;
  double gain = 0.7;  ///< predictive: fraction of the predicted error closed per cycle (1 = deadbeat;
                      ///< below 1 tolerates a motor that lags its command)
  double p_rad_s_per_deg = 0.15;  ///< released PD: P on the error in degrees
  double d_rad_s_per_deg = 0.01;  ///< released PD: D on the error change per cycle, degrees
  double max_speed_rad_s = kMaxJointSpeedRadS;
};

struct ServoState {
  JointArray<double> last_command_rad_s{};
  JointArray<double> last_error_deg{};
  bool has_last = false;
};

struct ServoOutput {
  JointArray<double> velocity_rad_s{};
  ServoState next;
};

/// The released PD servo (P 0.15, D 0.01 per degree). The walker walks with it: the released
/// fast sets rely on its low-pass (measured in the world: utaustinvilla-pos-t0 walks forward
/// at ~0.54 m/s with it and falls within ~3 s with the predictive servo).
ServoParams ReleasedPdServo();

/// The target clamped into the joint's range, radians.
double ClampToRange(Joint joint, double angle_rad);

/// One cycle for all 22 joints (targets and sensed angles in radians, SimSpark convention).
ServoOutput ServoStep(const ServoParams& params, const ServoState& state,
                      const JointArray<double>& target_rad, const JointArray<double>& sensed_rad,
                      double dt_s);

}  // namespace agent
