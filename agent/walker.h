#pragma once
// The walking agent: walk engine + leg IK + servo, with fall detection and get-up, every
// 20 ms from the Percept alone (joint angles, gyro, accelerometer, foot forces). It is an
// agent::Agent; behaviours (or protocols) steer it with a walk command each cycle.
//
//   agent::Walker walker(params);                 // params: a walk::WalkParams
//   walker.SetCommand(agent::WalkCommand{50, 0, 0});  // forward mm, left mm, turn deg per step
//   Action a = walker.Think(percept);                              // every cycle
//
// States: standing -> walking on a nonzero command; walking -> standing after the command
// has been zero for 0.5 s (the released cool-down); any -> fallen when the accelerometer
// says so, then the crouch (0.2 s) held 0.5 s, the front or back get-up (side falls use
// the back one, as released), holding the end pose at least 0.6 s and until the gyro has been
// quiet for 0.2 s (at most 2 s), then standing.

#include <optional>
#include <string_view>

#include "agent/fall.h"
#include "agent/getup.h"
#include "agent/percept.h"
#include "agent/servo.h"
#include "agent/walk/walk_engine.h"
#include "agent/walk/walk_params.h"

namespace agent {

/// A velocity target in the robot frame, as engine step sizes per phase (one step of one
/// foot): forward mm (the torso moves this per phase), left mm (the torso moves half of it
/// per phase, walk/trajectories.h), turn deg (positive = counter-clockwise). Cropped to the
/// parameter set's maxima.
struct WalkCommand {
  double forward_mm = 0;
  double left_mm = 0;
  double turn_deg = 0;
  bool operator==(const WalkCommand&) const = default;
};

/// A target position in the robot frame (metres; x forward, y left) and, optionally, the
/// wanted final heading relative to the current one (deg). The walker walks straight at it
/// (holonomic: the direction mapping of walk::DirectionalStep), slowing within
/// `slow_radius_m`, and turns only toward `heading_deg`. Refresh it every cycle from a world
/// model: the walker has no localisation.
struct TargetCommand {
  double x_m = 0;
  double y_m = 0;
  std::optional<double> heading_deg;
  double slow_radius_m = 0.5;
  double arrive_radius_m = 0.05;
};

struct WalkerConfig {
  walk::WalkParams walk;
  ServoParams servo = ReleasedPdServo();  ///< standing and walking (see servo.h)
  ServoParams motion_servo;                ///< get-up motions: the predictive servo
  FallParams fall;
  double dt_s = 0.02;            ///< the cycle
  bool get_up = true;            ///< false: a fallen robot just lies (for tests)
  double stand_after_s = 0.5;    ///< zero command this long -> stand
};

enum class WalkerMode { kStanding, kWalking, kFallen, kGettingUp, kSettling };
std::string_view WalkerModeName(WalkerMode mode);

/// What the walker is doing (read-only, for behaviours, logs and tests).
struct WalkerStatus {
  WalkerMode mode = WalkerMode::kStanding;
  FallState fall = FallState::kUpright;
  int falls = 0;                   ///< falls detected since construction
  walk::StepSize step;             ///< the step in force
  walk::PhaseState phase;
  double slow_down_factor = 1.0;
  JointArray<double> joint_targets_rad{};
};

class Walker : public Agent {
 public:
  explicit Walker(WalkerConfig config);
  /// The default servo, fall detector and cycle with this parameter set.
  explicit Walker(const walk::WalkParams& params);

  /// Walk with this velocity target (zero = walk in place, then stand after 0.5 s).
  void SetCommand(const WalkCommand& command);
  /// Walk to a relative target (see TargetCommand); replaces the velocity command.
  void SetTarget(const TargetCommand& target);
  /// Stop at once (stand; the walk restarts from rest on the next nonzero command).
  void Stand();
  /// Switches the parameter set, immediately (as released).
  void SetParams(const walk::WalkParams& params);

  Action Think(const Percept& percept) override;

  const WalkerStatus& status() const { return status_; }
  const WalkerConfig& config() const { return config_; }

 private:
  walk::StepSize CommandStep() const;

  WalkerConfig config_;
  WalkCommand command_;
  std::optional<TargetCommand> target_;
  bool stand_now_ = false;
  walk::WalkState walk_;
  ServoState servo_;
  FallDetector fall_;
  PlayerState player_;
  const GetupMotion* motion_ = nullptr;
  double mode_time_s_ = 0;
  double zero_command_s_ = 0;
  double still_s_ = 0;
  WalkerStatus status_;
};

/// The walk step (per phase) a target command asks for now.
walk::StepSize StepTowardTarget(const walk::WalkParams& params, const TargetCommand& target);

}  // namespace agent
