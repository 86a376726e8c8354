#include "agent/walker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace agent {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kArmsOutS = 0.2;      // released get-up state 1 (arms out; here the crouch)
constexpr double kSettleS = 0.5;       // released initial wait before re-classifying
constexpr double kMinSettleS = 0.6;     // hold the end pose at least this long
constexpr double kMaxStillWaitS = 2.0;  // then wait for the gyro (released: at most 1 s)
constexpr double kTurnGainPerPhase = 0.5;  // fraction of the heading error asked per phase

bool IsZero(const walk::StepSize& s) { return s.x_mm == 0 && s.y_mm == 0 && s.turn_rad == 0; }

}  // namespace

std::string_view WalkerModeName(WalkerMode mode) {
  switch (mode) {
    case WalkerMode::kStanding: return "standing";
    case WalkerMode::kWalking: return "walking";
    case WalkerMode::kFallen: return "fallen";
    case WalkerMode::kGettingUp: return "getting-up";
    case WalkerMode::kSettling: return "settling";
  }
  return "?";
}

walk::StepSize StepTowardTarget(const walk::WalkParams& params, const TargetCommand& target) {
  walk::StepSize step;
  const double distance = std::hypot(target.x_m, target.y_m);
  if (distance > target.arrive_radius_m) {
    const double direction_deg = std::atan2(target.y_m, target.x_m) / kRadPerDeg;
    const double speed = std::min(1.0, distance / std::max(target.slow_radius_m, 1e-6));
    step = walk::DirectionalStep(params, direction_deg);
    step.x_mm *= speed;
    step.y_mm *= speed;
  }
  if (target.heading_deg) {
    const double error = std::remainder(*target.heading_deg, 360.0) * kRadPerDeg;
    step.turn_rad = std::clamp(kTurnGainPerPhase * error, -params.max_step_turn_rad, params.max_step_turn_rad);
  }
  return step;
}

Walker::Walker(WalkerConfig config) : config_(std::move(config)) {
  const auto problems = walk::ValidateWalk(config_.walk);
  if (!problems.empty()) throw core::UsageError("walk parameters: {}", core::Join(problems, "; "));
  HOLOWALK_CHECK(config_.dt_s > 0, "dt_s = {}", config_.dt_s);
  walk_ = walk::InitialWalkState();
}

Walker::Walker(const walk::WalkParams& params) : Walker([&] {
  WalkerConfig c;
  c.walk = params;
  return c;
}()) {}

void Walker::SetCommand(const WalkCommand& command) {
  command_ = command;
  target_.reset();
  stand_now_ = false;
}

void Walker::SetTarget(const TargetCommand& target) {
  target_ = target;
  stand_now_ = false;
}

void Walker::Stand() {
  command_ = {};
  target_.reset();
  stand_now_ = true;
}

void Walker::SetParams(const walk::WalkParams& params) {
  const auto problems = walk::ValidateWalk(params);
  if (!problems.empty()) throw core::UsageError("walk parameters: {}", core::Join(problems, "; "));
  config_.walk = params;
}

walk::StepSize Walker::CommandStep() const {
  if (stand_now_) return {};
  if (target_) return StepTowardTarget(config_.walk, *target_);
  return {command_.forward_mm, command_.left_mm, command_.turn_deg * kRadPerDeg};
}

Action Walker::Think(const Percept& percept) {
  const double dt = config_.dt_s;
  JointArray<double> sensed{};
  for (size_t i = 0; i < sensed.size(); ++i) sensed[i] = percept.joint_deg[i] * kRadPerDeg;
  fall_ = UpdateFallDetector(config_.fall, fall_, percept);
  status_.fall = fall_.state;
  mode_time_s_ += dt;

  auto enter = [&](WalkerMode mode) {
    status_.mode = mode;
    mode_time_s_ = 0;
  };
  const bool upright_mode = status_.mode == WalkerMode::kStanding || status_.mode == WalkerMode::kWalking;
  if (config_.get_up && upright_mode && fall_.state != FallState::kUpright) {
    ++status_.falls;
    enter(WalkerMode::kFallen);
    motion_ = &FallenHold();
    player_ = StartMotion(sensed);
  }

  const walk::StepSize wanted = CommandStep();
  JointArray<double> targets{};
  switch (status_.mode) {
    case WalkerMode::kStanding: {
      walk_.imu = walk::UpdateImu(walk_.imu, percept.gyro_deg_s, percept.accel_m_s2, dt);
      if (!IsZero(wanted)) {
        const walk::ImuEstimate imu = walk_.imu;
        walk_ = walk::InitialWalkState();
        walk_.imu = imu;
        zero_command_s_ = 0;
        enter(WalkerMode::kWalking);
      } else {
        targets = walk::StandPosture(config_.walk);
        break;
      }
      [[fallthrough]];
    }
    case WalkerMode::kWalking: {
      zero_command_s_ = IsZero(wanted) ? zero_command_s_ + dt : 0.0;
      if (stand_now_ || zero_command_s_ >= config_.stand_after_s) {
        enter(WalkerMode::kStanding);
        walk_.step = {};
        targets = walk::StandPosture(config_.walk);
        break;
      }
      walk::Sensed in;
      in.joint_rad = sensed;
      in.gyro_deg_s = percept.gyro_deg_s;
      in.accel_m_s2 = percept.accel_m_s2;
      const walk::WalkOutput out = walk::StepWalk(config_.walk, walk_, wanted, in, dt);
      walk_ = out.next;
      targets = out.joint_targets_rad;
      status_.slow_down_factor = out.slow_down_factor;
      break;
    }
    case WalkerMode::kFallen: {
      const PlayerOutput out = AdvanceMotion(*motion_, player_, dt);
      player_ = out.next;
      targets = out.target_rad;
      if (mode_time_s_ >= kArmsOutS + kSettleS) {
        // Side falls use the back get-up (as released).
        motion_ = fall_.state == FallState::kOnFront ? &FrontGetup() : &BackGetup();
        player_ = StartMotion(sensed);
        enter(WalkerMode::kGettingUp);
      }
      break;
    }
    case WalkerMode::kGettingUp: {
      const PlayerOutput out = AdvanceMotion(*motion_, player_, dt);
      player_ = out.next;
      targets = out.target_rad;
      if (player_.done) {
        enter(WalkerMode::kSettling);
        still_s_ = 0;
      }
      break;
    }
    case WalkerMode::kSettling: {
      targets = AdvanceMotion(*motion_, player_, dt).target_rad;
      still_s_ = IsStill(config_.fall, percept) ? still_s_ + dt : 0.0;
      if ((mode_time_s_ >= kMinSettleS && still_s_ >= 0.2) || mode_time_s_ >= kMaxStillWaitS) {
        walk_ = walk::InitialWalkState();
        enter(WalkerMode::kStanding);
      }
      break;
    }
  }

  const bool motion = status_.mode == WalkerMode::kFallen || status_.mode == WalkerMode::kGettingUp ||
                      status_.mode == WalkerMode::kSettling;
  const ServoOutput servo = ServoStep(motion ? config_.motion_servo : config_.servo, servo_, targets, sensed, dt);
  servo_ = servo.next;
  status_.step = walk_.step;
  status_.phase = walk_.phase;
  status_.joint_targets_rad = targets;
  Action action;
  action.joint_velocity_rad_s = servo.velocity_rad_s;
  return action;
}

}  // namespace agent
