#pragma once
// Get-up motions as data (joint-angle keyframes, joint commands only, no beam) and a small pure
// player. A motion is a list of keyframes; the player moves every joint linearly from where it
// was when the keyframe began to the keyframe's angles over the keyframe's duration, and the
// servo tracks the result. The sequences are holowalk's own, in SimSpark's joint convention;
// their shape follows the usual one for the 3D-league Nao (front: push the chest up with the
// arms, tuck the legs under, push back over the feet, squat, stand; back: prop up on the arms
// behind the back, tuck the legs, bring the weight forward over the feet, squat, stand).
// Status against holowalk's world (fast profile, robot pushed over with 40 N for 0.3 s):
// the front get-up (found by a keyframe search) brings the torso upright (0.35 m, up axis
// 0.98) but the robot then topples backward about 1 s later while holding the crouch; the back
// get-up is a hand-made sequence that does not get the robot up yet. Both need a world test
// and tuning (a search over the keyframes, several fall states, both profiles).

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
