#include "agent/getup.h"

#include <algorithm>
#include <numbers>

namespace agent {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

void Set(JointArray<double>& j, Joint joint, double v) { j[static_cast<size_t>(Index(joint))] = v; }

JointArray<double> ToRad(const JointArray<double>& deg) {
  JointArray<double> rad{};
  for (size_t i = 0; i < rad.size(); ++i) rad[i] = deg[i] * kRadPerDeg;
  return rad;
}

// The walk's standing pose for the released real-Nao IK lengths and 175 mm height, rounded:
// where every get-up ends before the walker takes over.
constexpr SymmetricPose kCrouch{-80, 15, 70, 15, 0, 0, 30, -60, 30, 0};

GetupMotion MakeFront() {
  // Found by a keyframe search in holowalk's world (fast profile; robot pushed onto its
  // front from standing, 4 keyframes of (shoulder pitch, shoulder out, hip yaw-pitch, hip
  // out, hip pitch, knee, foot pitch), scored on torso height and uprightness 1 s after the
  // motion): a quick whip of arms and legs with the hips wide open that swings the torso up
  // over the feet. Values rounded to 0.01 deg.
  GetupMotion m{"front", {}};
  m.frames.push_back({0.10, PoseDeg({40.09, 90.00, 0, 0, -64.64, -22.34, 97.60, -117.18, 32.83, 0})});
  m.frames.push_back({0.10, PoseDeg({-21.61, 17.81, 0, 0, -42.71, 25.75, 75.59, -104.00, 45.10, 0})});
  m.frames.push_back({0.10, PoseDeg({-54.79, 89.20, 0, 0, -79.75, 41.75, 23.21, -54.70, -7.12, 0})});
  m.frames.push_back({0.10, PoseDeg({2.16, 33.04, 0, 0, -84.21, 31.25, 100.00, -64.50, -40.76, 0})});
  m.frames.push_back({0.60, PoseDeg(kCrouch)});
  return m;
}

GetupMotion MakeBack() {
  GetupMotion m{"back", {}};
  // Face up: arms swing behind the back into the ground and prop the torso up.
  m.frames.push_back({0.30, PoseDeg({-120, 10, 0, 0, 0, 0, 0, 0, 0, 0})});
  // Tuck the legs, feet toward the hips.
  m.frames.push_back({0.40, PoseDeg({-120, 10, 0, 0, 0, 0, 90, -130, 45, 0})});
  // Sit up over the feet: hips flexed fully, the arms still pushing.
  m.frames.push_back({0.40, PoseDeg({-100, 10, 0, 0, -30, 20, 100, -130, 65, 0})});
  // Bring the arms forward to move the weight over the feet.
  m.frames.push_back({0.50, PoseDeg({45, 10, 0, 0, 0, 0, 80, -130, 65, 0})});
  // Rise to the crouch.
  m.frames.push_back({0.60, PoseDeg(kCrouch)});
  return m;
}

}  // namespace

JointArray<double> PoseDeg(const SymmetricPose& p) {
  JointArray<double> j{};
  Set(j, Joint::kLShoulderPitch, p.shoulder_pitch);
  Set(j, Joint::kRShoulderPitch, p.shoulder_pitch);
  Set(j, Joint::kLShoulderYaw, p.shoulder_out);
  Set(j, Joint::kRShoulderYaw, -p.shoulder_out);
  Set(j, Joint::kLArmRoll, -p.elbow_yaw);
  Set(j, Joint::kRArmRoll, p.elbow_yaw);
  Set(j, Joint::kLArmYaw, -p.elbow_bend);
  Set(j, Joint::kRArmYaw, p.elbow_bend);
  Set(j, Joint::kLHipYawPitch, p.hip_yaw_pitch);
  Set(j, Joint::kRHipYawPitch, p.hip_yaw_pitch);
  Set(j, Joint::kLHipRoll, p.hip_out);
  Set(j, Joint::kRHipRoll, -p.hip_out);
  Set(j, Joint::kLHipPitch, p.hip_pitch);
  Set(j, Joint::kRHipPitch, p.hip_pitch);
  Set(j, Joint::kLKneePitch, p.knee);
  Set(j, Joint::kRKneePitch, p.knee);
  Set(j, Joint::kLFootPitch, p.foot_pitch);
  Set(j, Joint::kRFootPitch, p.foot_pitch);
  Set(j, Joint::kLFootRoll, p.foot_out);
  Set(j, Joint::kRFootRoll, -p.foot_out);
  return j;
}

const GetupMotion& FrontGetup() {
  static const GetupMotion m = MakeFront();
  return m;
}

const GetupMotion& BackGetup() {
  static const GetupMotion m = MakeBack();
  return m;
}

const GetupMotion& FallenHold() {
  static const GetupMotion m{"fallen-hold", {{0.20, PoseDeg(kCrouch)}}};
  return m;
}

PlayerState StartMotion(const JointArray<double>& current_rad) {
  PlayerState s;
  s.from_rad = current_rad;
  return s;
}

PlayerOutput AdvanceMotion(const GetupMotion& motion, const PlayerState& state, double dt_s) {
  PlayerOutput out;
  out.next = state;
  if (motion.frames.empty()) {
    out.next.done = true;
    out.target_rad = state.from_rad;
    return out;
  }
  if (state.done) {
    out.target_rad = ToRad(motion.frames.back().angle_deg);
    return out;
  }
  PlayerState& s = out.next;
  s.time_in_frame_s += dt_s;
  while (!s.done) {
    const Keyframe& f = motion.frames[static_cast<size_t>(s.frame)];
    if (s.time_in_frame_s < f.duration_s) break;
    s.time_in_frame_s -= f.duration_s;
    s.from_rad = ToRad(f.angle_deg);
    if (++s.frame >= static_cast<int>(motion.frames.size())) {
      s.done = true;
      s.frame = static_cast<int>(motion.frames.size()) - 1;
    }
  }
  const Keyframe& f = motion.frames[static_cast<size_t>(s.frame)];
  const JointArray<double> to = ToRad(f.angle_deg);
  const double a = s.done ? 1.0 : std::clamp(s.time_in_frame_s / f.duration_s, 0.0, 1.0);
  for (size_t i = 0; i < to.size(); ++i) out.target_rad[i] = (1.0 - a) * s.from_rad[i] + a * to[i];
  return out;
}

double MotionDuration(const GetupMotion& motion) {
  double total = 0;
  for (const auto& f : motion.frames) total += f.duration_s;
  return total;
}

}  // namespace agent
