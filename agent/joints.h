#pragma once
// The 2011 Nao's 22 hinge joints, in SimSpark's order (simspark-2011.md 1.3; values copied into
// the project from the RoboCup 2011 server rcssserver3d 0.6.5, data/rsg/agent/nao/*.rsg).

#include <array>
#include <string_view>

namespace agent {

enum class Joint : int {
  kHeadYaw = 0,      // hj1 / he1
  kHeadPitch,        // hj2 / he2
  kLShoulderPitch,   // laj1 / lae1
  kLShoulderYaw,     // laj2 / lae2 (real-Nao ShoulderRoll)
  kLArmRoll,         // laj3 / lae3 (real-Nao ElbowYaw)
  kLArmYaw,          // laj4 / lae4 (real-Nao ElbowRoll)
  kLHipYawPitch,     // llj1 / lle1
  kLHipRoll,         // llj2 / lle2
  kLHipPitch,        // llj3 / lle3
  kLKneePitch,       // llj4 / lle4
  kLFootPitch,       // llj5 / lle5
  kLFootRoll,        // llj6 / lle6
  kRHipYawPitch,     // rlj1 / rle1
  kRHipRoll,         // rlj2 / rle2
  kRHipPitch,        // rlj3 / rle3
  kRKneePitch,       // rlj4 / rle4
  kRFootPitch,       // rlj5 / rle5
  kRFootRoll,        // rlj6 / rle6
  kRShoulderPitch,   // raj1 / rae1
  kRShoulderYaw,     // raj2 / rae2
  kRArmRoll,         // raj3 / rae3
  kRArmYaw,          // raj4 / rae4
};

inline constexpr int kNumJoints = 22;

/// Per-joint values indexed by Joint.
template <typename T>
using JointArray = std::array<T, kNumJoints>;

constexpr int Index(Joint j) { return static_cast<int>(j); }

/// Perceptor names (HJ n) and effector names, SimSpark's spelling.
inline constexpr std::array<std::string_view, kNumJoints> kPerceptorNames = {
    "hj1",  "hj2",  "laj1", "laj2", "laj3", "laj4", "llj1", "llj2", "llj3", "llj4", "llj5",
    "llj6", "rlj1", "rlj2", "rlj3", "rlj4", "rlj5", "rlj6", "raj1", "raj2", "raj3", "raj4"};
inline constexpr std::array<std::string_view, kNumJoints> kEffectorNames = {
    "he1",  "he2",  "lae1", "lae2", "lae3", "lae4", "lle1", "lle2", "lle3", "lle4", "lle5",
    "lle6", "rle1", "rle2", "rle3", "rle4", "rle5", "rle6", "rae1", "rae2", "rae3", "rae4"};

/// Joint ranges in degrees, with the left/right asymmetric ranges (simspark-2011.md 1.3).
struct JointRangeDeg {
  double lo_deg;
  double hi_deg;
};
inline constexpr JointArray<JointRangeDeg> kJointRangeDeg = {{
    {-120, 120}, {-45, 45},                                   // head
    {-120, 120}, {-1, 95},   {-120, 120}, {-90, 1},           // left arm
    {-90, 1},    {-25, 45},  {-25, 100},  {-130, 1}, {-45, 75}, {-45, 25},  // left leg
    {-90, 1},    {-45, 25},  {-25, 100},  {-130, 1}, {-45, 75}, {-25, 45},  // right leg
    {-120, 120}, {-95, 1},   {-120, 120}, {-1, 90},           // right arm
}};

/// The velocity command limit of every joint: 351.77 deg/s (simspark-2011.md 1.4).
inline constexpr double kMaxJointSpeedRadS = 6.1395;

}  // namespace agent
