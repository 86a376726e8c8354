#pragma once
// Get-up motions as data (joint-angle keyframes, joint commands only, no beam) and a small pure
// player. A motion is a list of keyframes; the player moves every joint linearly from where it
// was when the keyframe began to the keyframe's angles over the keyframe's duration, and the
// servo tracks the result. The sequences are holowalk's own, in SimSpark's joint convention;
// their shape follows the usual one for the 3D-league Nao (front: push the chest up with the
// arms, tuck the legs under, push back over the feet, squat, stand; back: prop up on the arms
// behind the back, tuck the legs, bring the weight forward over the feet, squat, stand).
// NOTE: not yet tuned against the physics (the world is another engineer's); a world test
// must confirm that they get the robot up and tune the angles and durations.

#include <span>
#include <string_view>
#include <vector>

#include "agent/joints.h"

namespace agent {

struct Keyframe {
  double duration_s = 0;            ///< time to move from the previous pose to this one
  JointArray<double> angle_deg{};   ///< SimSpark convention, degrees
};

struct GetupMotion {
  std::string_view name;
  std::vector<Keyframe> frames;
};

/// Mirror-symmetric whole-body pose (degrees). "out" angles move the limb away from the body
/// (left +, right - on the hinges where the model's axes make them mirror), elbows bend in.
struct SymmetricPose {
  double shoulder_pitch = 0, shoulder_out = 0, elbow_yaw = 0, elbow_bend = 0;
  double hip_yaw_pitch = 0, hip_out = 0, hip_pitch = 0, knee = 0, foot_pitch = 0, foot_out = 0;
};

JointArray<double> PoseDeg(const SymmetricPose& pose);

/// For a robot lying face down / face up.
const GetupMotion& FrontGetup();
const GetupMotion& BackGetup();
/// Arms out sideways before classifying a fall (the released first get-up state, 0.2 s).
const GetupMotion& ArmsOut();

struct PlayerState {
  int frame = 0;                    ///< keyframe being played
  double time_in_frame_s = 0;
  JointArray<double> from_rad{};    ///< pose the current keyframe started from
  bool done = false;
};

/// Starts a motion from the current (sensed) joint angles.
PlayerState StartMotion(const JointArray<double>& current_rad);

struct PlayerOutput {
  JointArray<double> target_rad{};
  PlayerState next;
};

/// Advances by dt and returns this cycle's joint targets; once done it holds the last pose.
PlayerOutput AdvanceMotion(const GetupMotion& motion, const PlayerState& state, double dt_s);

/// Total duration of a motion.
double MotionDuration(const GetupMotion& motion);

}  // namespace agent
