#pragma once
// Head and camera kinematics from the percept alone: where the camera is and how it is turned
// relative to the torso (head yaw hj1, head pitch hj2), the torso's tilt and roll from the IMU
// (the walk's complementary filter, agent/walk/imu.h), and the torso's height above the ground
// from the legs' forward kinematics. With these a vision polar becomes a vector in the level
// frame, from which the localiser and the ball filter take its ground-plane part.
//
// Frames (all right-handed, metres):
// * camera frame: the head's axes in the robot convention, x out of the face, y left, z up;
//   SimSpark's polar (distance, horizontal angle positive left, vertical angle positive up)
//   is a vector in it (simspark-2011.md 5.3: theta = atan2 - 90 deg in the +y-forward model).
// * torso frame: the robot frame fixed to the torso, x forward, y left, z up, origin at the
//   torso centre (agent/nao_model.h ConstructionToRobot).
// * level frame: origin at the torso centre, z up along gravity, x the torso's forward axis
//   projected onto the ground (the robot's heading), y left. A pose (x, y, heading) of the
//   robot in the team frame maps level-frame ground vectors to the field.
//
// The model's head: neck yaw hinge at torso +0.09 m about z, head pitch hinge at +0.15 m about
// the model's x (the robot's -y, so positive pitch looks up), camera at the head centre, torso
// +0.155 m in the zero pose (simspark-2011.md 1.2-1.3, read from agent/nao_model.h).

#include <Eigen/Core>

#include "agent/joints.h"
#include "agent/percept.h"
#include "agent/walk/imu.h"

namespace agent::world_model {

/// A camera pose: its axes (columns: forward, left, up) and centre in some frame.
struct CameraPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

/// The camera relative to the torso frame for head yaw and pitch (degrees, as in the percept).
CameraPose CameraInTorso(double head_yaw_deg, double head_pitch_deg);

/// The camera in the level frame, for a torso orientation (torso frame to level frame, e.g.
/// walk::TorsoRotation of the IMU estimate).
CameraPose CameraInLevel(const CameraPose& camera_in_torso, const Eigen::Matrix3d& torso_rotation);

/// The camera-frame vector of a polar observation.
Eigen::Vector3d PolarToCamera(const Polar& polar);

/// A polar observation as a vector from the torso centre in the frame `camera` is given in.
Eigen::Vector3d ObservationVector(const CameraPose& camera, const Polar& polar);

/// The torso centre's height above the ground (m): the lowest corner of either foot sole,
/// from the joint angles (degrees) and the torso orientation (torso to level frame).
double TorsoHeightM(const JointArray<double>& joint_deg, const Eigen::Matrix3d& torso_rotation);

/// What the body says about itself this cycle (state: the IMU filter carries over).
struct BodyEstimate {
  walk::ImuEstimate imu;                                         ///< torso tilt and roll
  Eigen::Matrix3d torso_rotation = Eigen::Matrix3d::Identity();  ///< torso to level frame
  CameraPose camera;                                             ///< camera in the level frame
  double torso_height_m = 0.35;  ///< torso centre above the ground (legs' kinematics)
  double camera_height_m = 0.5;  ///< camera above the ground
};

/// One cycle: IMU update, then the camera pose and, when `with_height`, the torso height (the
/// legs' forward kinematics: ~1 us, so only needed on vision cycles).
BodyEstimate UpdateBody(const BodyEstimate& previous, const Percept& percept, double dt_s,
                        bool with_height);

}  // namespace agent::world_model
