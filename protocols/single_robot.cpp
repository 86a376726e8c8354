#include "protocols/single_robot.h"

#include <cmath>
#include <numbers>

#include "core/random.h"

namespace protocols {

referee::SimulationConfig SingleRobotConfig(const referee::FieldModel& field, referee::PhysicsProfileKind profile,
                                   uint64_t seed, bool ball_on_field) {
  referee::SimulationConfig config;
  config.field = field;
  config.profile = profile;
  config.seed = seed;
  config.protocol = referee::SimulationProtocol::kSingleRobot;  // ground truth to the agent
  config.ball_on_field = ball_on_field;
  config.initial_status.play_mode = agent::PlayMode::kPlayOn;
  return config;
}

referee::RobotPose JitteredCentrePose(uint64_t seed, std::string_view stream, double jitter_position_m,
                             double jitter_heading_deg) {
  core::Rng jitter(core::DeriveSeed(seed, stream));
  referee::RobotPose pose;
  pose.torso_position_m.x() = jitter.Uniform(-jitter_position_m, jitter_position_m);
  pose.torso_position_m.y() = jitter.Uniform(-jitter_position_m, jitter_position_m);
  pose.heading_rad =
      jitter.Uniform(-jitter_heading_deg, jitter_heading_deg) * std::numbers::pi / 180.0;
  return pose;
}

double Heading(const referee::RobotReadings& readings) {
  const Eigen::Vector3d forward = readings.torso_pose.linear() * Eigen::Vector3d::UnitY();
  return std::atan2(forward.y(), forward.x());
}

void ParkBall(referee::World& world, const referee::FieldModel& field) {
  world.SetBall(Eigen::Vector3d(-field.half_length_m() - 4.0, field.half_width_m() + 4.0,
                                field.ball_radius_m),
                Eigen::Vector3d::Zero());
}

}  // namespace protocols
