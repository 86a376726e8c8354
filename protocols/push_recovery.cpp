#include "protocols/push_recovery.h"

#include <cmath>
#include <numbers>

#include "agent/walk/trajectories.h"
#include "agent/walker.h"
#include "core/error.h"
#include "core/random.h"
#include "referee/simulation.h"
#include "protocols/single_robot.h"
#include "protocols/solo_walker.h"
#include "protocols/speed_run.h"

namespace protocols {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

int64_t Cycles(double seconds) { return static_cast<int64_t>(std::llround(seconds / referee::World::kStepS)); }

}  // namespace

PushTrialResult RunPushTrial(const PushTrialConfig& config, const agent::walk::WalkParams& walk) {
  PushTrialResult result;
  result.seed = config.seed;

  referee::Simulation sim(SingleRobotConfig(config.field, config.profile, config.seed, false));
  const referee::RobotPose pose = JitteredCentrePose(config.seed, "push/start-jitter",
                                            config.jitter_position_m, config.jitter_heading_deg);
  core::Rng push_rng(core::DeriveSeed(config.seed, "push/push"));
  const double push_at_s = config.walk_before_push_s + push_rng.Uniform(0.0, config.push_time_jitter_s);
  const double force_n =
      config.push_force_n + push_rng.Uniform(-config.push_force_jitter_n, config.push_force_jitter_n);

  const auto [robot, walker] = AddSoloWalker(sim, config.field, walk, pose);
  const auto step = agent::walk::DirectionalStep(walk, config.walk_direction_deg);
  walker->SetCommand(agent::WalkCommand{step.x_mm, step.y_mm, 0.0});

  const int64_t push_start = Cycles(push_at_s);
  const int64_t push_end = push_start + std::max<int64_t>(1, Cycles(config.push_s));
  const int64_t recover_end = push_start + Cycles(config.recover_s);
  const int64_t hold_cycles = Cycles(kStandingHoldS);
  int64_t standing_run = 0;
  int64_t stood_at = -1;  // cycle the standing window completed
  Eigen::Vector3d stood_position = Eigen::Vector3d::Zero();
  bool was_getting_up = false;
  try {
    for (int64_t i = 0;; ++i) {
      if (i == push_start) {
        const double a = Heading(sim.world().Readings(robot)) + config.push_direction_deg * kDegToRad;
        sim.mutable_world().SetExternalForce(robot, force_n * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
      }
      if (i == push_end) sim.mutable_world().SetExternalForce(robot, Eigen::Vector3d::Zero());
      sim.Cycle();
      const auto& r = sim.world().Readings(robot);
      const double z = r.torso_pose.translation().z();
      const double up = referee::TorsoUprightness(r);
      const bool getting_up = walker->status().mode == agent::WalkerMode::kGettingUp;
      if (getting_up && !was_getting_up) ++result.getups;
      was_getting_up = getting_up;
      if (i < push_start) continue;
      if (referee::IsFallen(z, up)) result.toppled = true;
      if (stood_at < 0) {
        const bool standing = result.toppled && z > kStandingTorsoHeightM && up > kStandingUprightness;
        standing_run = standing ? standing_run + 1 : 0;
        if (standing_run >= hold_cycles) {
          stood_at = i;
          result.stood_again = true;
          result.time_to_stand_s = static_cast<double>(i + 1 - hold_cycles - push_start) * referee::World::kStepS;
          stood_position = r.torso_pose.translation();
        }
        if (stood_at < 0 && i + 1 >= recover_end) break;
      } else {
        if (referee::IsFallen(z, up)) result.fell_after = true;
        if (i - stood_at >= Cycles(config.walk_after_s)) {
          result.walked_after_m = (r.torso_pose.translation() - stood_position).head<2>().norm();
          break;
        }
      }
    }
  } catch (const core::Error& e) {
    if (e.kind() != core::ErrorKind::kPhysics) throw;
    result.physics_failure = true;
    result.error = e.what();
  }
  result.simulated_s = sim.world().time_s();
  return result;
}

}  // namespace protocols
