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
  GetupMotion m{"front", {}};
  // Face down: arms pointing into the ground (pitch 0) lift the chest.
  m.frames.push_back({0.30, PoseDeg({0, 10, 0, 0, 0, 0, 0, 0, 0, 0})});
  // Tuck the legs under the body (kneeling on hands and knees).
  m.frames.push_back({0.40, PoseDeg({0, 10, 0, 0, 0, 0, 100, -130, 40, 0})});
  // Push back with the arms so the weight moves over the feet.
  m.frames.push_back({0.40, PoseDeg({-60, 10, 0, 0, 0, 0, 100, -130, 60, 0})});
  // Squat with the arms forward for balance.
  m.frames.push_back({0.50, PoseDeg({30, 10, 0, 0, 0, 0, 80, -130, 60, 0})});
  // Rise to the crouch.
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

const GetupMotion& ArmsOut() {
  static const GetupMotion m{"arms-out", {{0.20, PoseDeg({-90, 90, 0, 0, 0, 0, 0, 0, 0, 0})}}};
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
