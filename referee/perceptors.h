#pragma once
// The percept builder: what the world read off one robot after a step, plus the time, the game
// state, the vision frame and the heard messages, turned into the agent::Percept SimSpark's
// perceptors would send (simspark-2011.md 1.5, 5.2; section 8 items 19-21), as unrounded
// doubles.
//
// Mirroring for the right team, as SimSpark does it: vision is head-relative, and the gyro,
// accelerometer, joint angles and foot forces are in body frames, so none of them is mirrored;
// only the hear direction is (referee/hear.h computes it in the listener team's frame). Ground
// truth, for single-robot protocols only, is in the field frame, unmirrored.

#include <optional>
#include <vector>

#include "agent/percept.h"
#include "referee/sensor_readings.h"

namespace referee {

/// Time and game state one percept reports.
struct PerceptClock {
  double time_s = 0.0;       ///< server time (advances in every play mode)
  double game_time_s = 0.0;  ///< game clock
  agent::PlayMode play_mode = agent::PlayMode::kBeforeKickOff;
};

/// Ground truth of one robot (field frame): torso position, and yaw as the heading of the
/// torso's forward axis (its local +y) from the field's +x axis, counter-clockwise, in
/// (-pi, pi]; 0 faces the right team's goal, as a beam with rot 0 does for the left team.
agent::GroundTruth TruthOf(const RobotReadings& readings,
                           const std::optional<Eigen::Vector3d>& ball_m);

/// The percept of one robot. Joint angles are converted to degrees (HJ); side and unum come from
/// the readings (GS); FRP entries only where the readings have foot contact.
agent::Percept BuildPercept(const RobotReadings& readings, const PerceptClock& clock,
                            std::optional<agent::Vision> vision,
                            std::vector<agent::HeardMessage> heard,
                            std::optional<agent::GroundTruth> truth);

}  // namespace referee
