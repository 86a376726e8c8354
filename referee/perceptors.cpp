#include "referee/perceptors.h"

#include <cmath>
#include <numbers>

namespace referee {

agent::GroundTruth TruthOf(const RobotReadings& readings,
                           const std::optional<Eigen::Vector3d>& ball_m) {
  agent::GroundTruth truth;
  truth.torso_position_m = readings.torso_pose.translation();
  const Eigen::Vector3d forward = readings.torso_pose.linear() * Eigen::Vector3d::UnitY();
  truth.torso_yaw_rad = std::atan2(forward.y(), forward.x());
  truth.ball_position_m = ball_m;
  return truth;
}

agent::Percept BuildPercept(const RobotReadings& readings, const PerceptClock& clock,
                            std::optional<agent::Vision> vision,
                            std::vector<agent::HeardMessage> heard,
                            std::optional<agent::GroundTruth> truth) {
  agent::Percept percept;
  percept.time_s = clock.time_s;
  percept.game_time_s = clock.game_time_s;
  percept.play_mode = clock.play_mode;
  percept.side = readings.side;
  percept.unum = readings.unum;
  for (int j = 0; j < agent::kNumJoints; ++j) {
    percept.joint_deg[static_cast<size_t>(j)] =
        readings.joint_rad[static_cast<size_t>(j)] * 180.0 / std::numbers::pi;
  }
  percept.gyro_deg_s = readings.gyro_deg_s;
  percept.accel_m_s2 = readings.accel_m_s2;
  percept.left_foot = readings.left_foot;
  percept.right_foot = readings.right_foot;
  percept.vision = std::move(vision);
  percept.heard = std::move(heard);
  percept.truth = std::move(truth);
  return percept;
}

}  // namespace referee
