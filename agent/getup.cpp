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
// Where the get-ups end: the crouch with the forearms unrotated (the pose they were tuned to).
constexpr SymmetricPose kRiseEnd{-80, 15, 0, 15, 0, 0, 30, -60, 30, 0};

GetupMotion MakeFront() {
  // Face down. Designed as: the arms reach forward-down and push the chest off the ground while
  // the hips open wide (hip yaw-pitch near its -90 deg limit, hips rolled out) so that the
  // thighs can fold under the torso; the knees tuck the feet under the hips; the arms then
  // swing back and the hips extend, rocking the torso up over the feet; the rise to the crouch
  // is slow so that the centre of mass stays over the feet. Tuned by a keyframe search in
  // holowalk's world (robot walking on `initial`, pushed over at several step phases, headings
  // and forces, fast and faithful profiles alike; scored on standing 1 s and walking on after).
  // The short frames are limited by the 6.14 rad/s joint speed: the player asks for more than
  // the joints can give and the servo saturates, a whip. SymmetricPose order: shoulder pitch,
  // shoulder out, elbow yaw, elbow bend, hip yaw-pitch, hip out, hip pitch, knee, foot pitch,
  // foot out.
  GetupMotion m{"front", {}};
  m.frames.push_back({0.10, PoseDeg({40.09, 95.00, 0, 0.00, -68.03, -25.00, 97.60, -71.35, 55.53, 0})});
  m.frames.push_back({0.19, PoseDeg({-21.94, 38.55, 0, 0.00, -42.71, 24.01, 83.75, -130.00, 20.80, 0})});
  m.frames.push_back({0.06, PoseDeg({-24.97, 89.20, 0, 23.99, -81.73, 41.75, 2.12, -42.19, -7.12, 0})});
  m.frames.push_back({0.06, PoseDeg({-14.11, 33.17, 0, 1.81, -90.00, 11.85, 100.00, -64.50, -44.70, 0})});
  m.frames.push_back({0.72, PoseDeg(kRiseEnd)});
  return m;
}

// A keyframe with the left and right limbs apart (degrees; "out" as in SymmetricPose): shoulder
// pitch and out per arm (elbows bent 15 deg, unrotated), one hip yaw-pitch (the Nao's two are
// one motor), hip out, hip pitch and knee per leg, one foot pitch; head and foot rolls 0.
Keyframe SplitFrame(double duration_s, double l_shoulder_pitch, double l_shoulder_out,
                    double r_shoulder_pitch, double r_shoulder_out, double hip_yaw_pitch,
                    double l_hip_out, double l_hip_pitch, double r_hip_out, double r_hip_pitch,
                    double l_knee, double r_knee, double foot_pitch) {
  JointArray<double> j{};
  Set(j, Joint::kLShoulderPitch, l_shoulder_pitch);
  Set(j, Joint::kLShoulderYaw, l_shoulder_out);
  Set(j, Joint::kRShoulderPitch, r_shoulder_pitch);
  Set(j, Joint::kRShoulderYaw, -r_shoulder_out);
  Set(j, Joint::kLArmYaw, -15);
  Set(j, Joint::kRArmYaw, 15);
  Set(j, Joint::kLHipYawPitch, hip_yaw_pitch);
  Set(j, Joint::kRHipYawPitch, hip_yaw_pitch);
  Set(j, Joint::kLHipRoll, l_hip_out);
  Set(j, Joint::kRHipRoll, -r_hip_out);
  Set(j, Joint::kLHipPitch, l_hip_pitch);
  Set(j, Joint::kRHipPitch, r_hip_pitch);
  Set(j, Joint::kLKneePitch, l_knee);
  Set(j, Joint::kRKneePitch, r_knee);
  Set(j, Joint::kLFootPitch, foot_pitch);
  Set(j, Joint::kRFootPitch, foot_pitch);
  return {duration_s, j};
}

GetupMotion MakeBack() {
  // Face up. Designed as: sit up, then squat over the feet and rise. The first four frames
  // swing the legs up and slap them down asymmetrically while the arms push the ground behind
  // the back, which sits the torso up (upright, ~0.16 m); then the legs tuck under the hips with
  // the hips wide (hip yaw-pitch -60..-80), the arms swing forward to carry the centre of mass
  // over the feet, and the robot rises slowly to the crouch. Tuned by a keyframe search in
  // holowalk's world (robot walking on `initial`, pushed onto its back at several step phases,
  // headings and forces, fast and faithful profiles alike; scored on standing 1 s and walking
  // on after). Columns: SplitFrame's arguments.
  GetupMotion m{"back", {}};
  m.frames.push_back(SplitFrame(0.30, -56.75, 14.55, 5.98, -1.00, -21.11, -25.00, 64.94, -25.00, 43.53, -27.88, -15.29, 0.00));
  m.frames.push_back(SplitFrame(0.43, 23.53, -1.00, -105.24, 84.12, -48.65, -9.72, 100.00, 31.68, -25.00, -11.00, 0.00, 0.00));
  m.frames.push_back(SplitFrame(0.17, -108.42, 21.97, -120.00, 73.24, 0.00, -6.17, -15.72, 31.22, 20.00, -49.04, -24.60, 0.00));
  m.frames.push_back(SplitFrame(0.06, -120.00, 18.48, 93.30, 9.66, -90.00, -25.00, 45.05, -12.83, 40.10, -34.02, 0.00, 0.00));
  m.frames.push_back(SplitFrame(0.52, -120.00, 37.18, -102.21, 12.67, -60.00, 32.16, 100.00, 36.35, 100.00, -130.00, -99.13, 45.00));
  m.frames.push_back(SplitFrame(0.54, 7.06, 28.08, 90.00, -1.00, -79.87, 45.00, 100.00, 8.01, 100.00, -102.13, -90.02, 40.17));
  m.frames.push_back(SplitFrame(0.62, 0.00, -1.00, 5.84, -1.00, 0.00, -1.53, 54.98, -17.16, 59.36, -54.17, -37.69, 14.35));
  m.frames.push_back(SplitFrame(0.37, -80.00, 15.00, -80.00, 15.00, 0.00, 0.00, 30.00, 0.00, 30.00, -60.00, -60.00, 30.00));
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
