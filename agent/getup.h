#pragma once
// Get-up motions as data (joint-angle keyframes, joint commands only, no beam) and a small pure
// player. A motion is a list of keyframes; the player moves every joint linearly from where it
// was when the keyframe began to the keyframe's angles over the keyframe's duration, and the
// servo tracks the result. The sequences are holowalk's own, in SimSpark's joint convention;
// their shape follows the usual one for the 3D-league Nao (front: push the chest up with the
// arms, tuck the legs under, push back over the feet, squat, stand; back: prop up on the arms
// behind the back, tuck the legs, bring the weight forward over the feet, squat, stand).
// Status in holowalk's world (protocols/push_recovery.h: walking on `initial`, pushed over with
// 35-45 N for 0.3 s at a random step phase and heading, seeds 5000-5019): the front get-up
// stands the robot again (torso above 0.3 m, up axis above 0.8, 1 s) in 20/20 trials in both
// profiles, ~2.3 s (fast) / ~2.9 s (faithful) after the push; the back get-up (it sits up, then
// squats over the feet) in 20/20 in both, ~3.9 s / ~4.4 s; side falls (back get-up) in 40/40
// (fast) and 39/40 (faithful). A failed get-up is retried: the walker sees the robot still
// fallen and starts over.
// Both were tuned by keyframe search in the world over several fall states and both profiles.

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
/// What a fallen robot does before its get-up: 0.2 s to the crouch, held while the fall is
/// classified (the release spreads the arms here; holowalk holds the crouch, the pose its
/// front get-up was searched from).
const GetupMotion& FallenHold();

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
