#include "referee/physics_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>

#include "core/error.h"

namespace referee::bench {

using agent::Joint;

agent::JointArray<double> StandPose(double crouch_rad) {
  agent::JointArray<double> q{};
  for (const Joint j : {Joint::kLHipPitch, Joint::kRHipPitch}) q[agent::Index(j)] = crouch_rad;
  for (const Joint j : {Joint::kLKneePitch, Joint::kRKneePitch})
    q[agent::Index(j)] = -2 * crouch_rad;
  for (const Joint j : {Joint::kLFootPitch, Joint::kRFootPitch}) q[agent::Index(j)] = crouch_rad;
  for (const Joint j : {Joint::kLShoulderPitch, Joint::kRShoulderPitch}) q[agent::Index(j)] = -1.4;
  return q;
}

agent::JointArray<double> SteppingPose(double t_s, double frequency_hz, double amplitude_rad) {
  agent::JointArray<double> q = StandPose();
  const double w = 2 * std::numbers::pi * frequency_hz * t_s;
  const double lift_l = amplitude_rad * std::max(0.0, std::sin(w));
  const double lift_r = amplitude_rad * std::max(0.0, std::sin(w + std::numbers::pi));
  auto add = [&](Joint hip, Joint knee, Joint ankle, double lift) {
    q[agent::Index(hip)] += lift;
    q[agent::Index(knee)] -= 2 * lift;
    q[agent::Index(ankle)] += lift;
  };
  add(Joint::kLHipPitch, Joint::kLKneePitch, Joint::kLFootPitch, lift_l);
  add(Joint::kRHipPitch, Joint::kRKneePitch, Joint::kRFootPitch, lift_r);
  return q;
}

agent::JointArray<double> PControl(const agent::JointArray<double>& target_rad,
                                   const agent::JointArray<double>& angle_rad, double kp_per_s) {
  agent::JointArray<double> v{};
  for (int j = 0; j < agent::kNumJoints; ++j) {
    v[j] = std::clamp(kp_per_s * (target_rad[j] - angle_rad[j]), -agent::kMaxJointSpeedRadS,
                      agent::kMaxJointSpeedRadS);
  }
  return v;
}

bool IsStanding(const RobotReadings& r) {
  const double z = r.torso_pose.translation().z();
  return TorsoUprightness(r) > 0.8 && z > 0.30 && z < 0.45;
}

std::vector<RobotPose> SpreadPoses(const FieldModel& field) {
  std::vector<RobotPose> poses;
  const double hx = field.half_length_m(), hy = field.half_width_m();
  for (const double side : {-1.0, 1.0}) {
    for (const double fx : {0.75, 0.45, 0.15}) {
      for (const double fy : {-0.6, 0.0, 0.6}) {
        RobotPose p;
        p.torso_position_m =
            Eigen::Vector3d(side * fx * hx, side * fy * hy, RobotPose::kBeamTorsoHeightM);
        p.heading_rad = side < 0 ? 0.0 : std::numbers::pi;
        poses.push_back(p);
      }
    }
  }
  return poses;
}

std::string_view ScenarioName(Scenario s) {
  switch (s) {
    case Scenario::kS1W:
      return "S1W";
    case Scenario::kS18W:
      return "S18W";
    case Scenario::kPilec:
      return "PILEC";
  }
  return "?";
}

Scenario ScenarioByName(std::string_view name) {
  std::string upper(name);
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (const Scenario s : {Scenario::kS1W, Scenario::kS18W, Scenario::kPilec}) {
    if (upper == ScenarioName(s)) return s;
  }
  throw core::UsageError("unknown physics scenario `{}`; accepted: S1W, S18W, PILEC", name);
}

ScenarioResult RunScenario(Scenario scenario, PhysicsProfileKind profile, double seconds,
                           uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  World world(Field2011(), profile, seed);
  std::vector<RobotId> robots;
  std::vector<RobotId> pushed;
  constexpr double kStepStartS = 0.5;
  if (scenario == Scenario::kS1W) {
    robots.push_back(world.AddRobot(agent::Side::kLeft, 1, RobotPose{}));
  } else {
    std::vector<RobotPose> poses = SpreadPoses(world.field());
    if (scenario == Scenario::kPilec) {
      // Four robots (one per side of the ball) start 0.6 m out; the rest stay spread.
      for (int k = 0; k < 4; ++k) {
        const double a = k * std::numbers::pi / 2;
        poses[static_cast<size_t>(k == 0   ? 7
                                  : k == 1 ? 16
                                  : k == 2 ? 4
                                           : 13)] = RobotPose{
            Eigen::Vector3d(0.6 * std::cos(a), 0.6 * std::sin(a), RobotPose::kBeamTorsoHeightM),
            a + std::numbers::pi};
      }
    }
    for (size_t i = 0; i < poses.size(); ++i) {
      const agent::Side side = i < 9 ? agent::Side::kLeft : agent::Side::kRight;
      robots.push_back(world.AddRobot(side, static_cast<int>(i % 9) + 1, poses[i]));
    }
    if (scenario == Scenario::kPilec) pushed = {robots[7], robots[16], robots[4], robots[13]};
  }
  ScenarioResult result;
  result.robots = static_cast<int>(robots.size());
  const auto steps = static_cast<int64_t>(std::llround(seconds / World::kStepS));
  try {
    for (int64_t s = 0; s < steps; ++s) {
      const double t = world.time_s();
      if (scenario == Scenario::kPilec && s == static_cast<int64_t>(kStepStartS / World::kStepS)) {
        for (const RobotId id : pushed) {
          const Eigen::Vector3d p = world.Readings(id).torso_pose.translation();
          const Eigen::Vector3d dir = -Eigen::Vector3d(p.x(), p.y(), 0).normalized();
          const double heading = std::atan2(dir.y(), dir.x());
          world.MoveRobot(
              id,
              RobotPose{Eigen::Vector3d(-0.25 * dir.x(), -0.25 * dir.y(), p.z() + 0.002), heading});
          world.SetExternalForce(id, 15.0 * dir);
        }
      }
      const bool stepping = scenario != Scenario::kPilec && t >= kStepStartS;
      const agent::JointArray<double> target =
          stepping ? SteppingPose(t - kStepStartS) : StandPose();
      for (const RobotId id : robots) {
        world.SetJointVelocities(id, PControl(target, world.Readings(id).joint_rad));
      }
      world.Step();
    }
  } catch (const core::Error& e) {
    if (e.kind() != core::ErrorKind::kPhysics) throw;
    result.failed = true;
    result.failure = e.what();
  }
  result.sim_s = world.time_s();
  for (const RobotId id : robots) result.standing += IsStanding(world.Readings(id)) ? 1 : 0;
  result.state_hash = world.StateHash();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return result;
}

}  // namespace referee::bench
