#include "agent/walk/walk_engine.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agent/kinematics/body_model.h"
#include "agent/kinematics/leg_kinematics.h"

namespace agent::walk {

namespace {

using kinematics::Leg;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Released hard-coded arm posture (utaustinvilla-walk.md 2.2): shoulder pitch -80, shoulder
// roll 15, elbow roll -15, elbow yaw -70 (UT convention, degrees), here in SimSpark's: arms
// down, slightly outward, elbows bent inward, mirrored left/right.
constexpr double kShoulderPitchDeg = -80.0;
constexpr double kShoulderOutDeg = 15.0;
constexpr double kElbowYawDeg = 70.0;
constexpr double kElbowRollDeg = 15.0;

void SolveLegs(const WalkParams& p, const FeetTargets& feet, JointArray<double>& joints) {
  const auto g = IkGeometry(p);
  kinematics::WriteLeg(joints, Leg::kLeft,
                       kinematics::SolveLegClamped(g, Leg::kLeft, feet.left, feet.hip_yaw_pitch_rad).angles);
  kinematics::WriteLeg(joints, Leg::kRight,
                       kinematics::SolveLegClamped(g, Leg::kRight, feet.right, feet.hip_yaw_pitch_rad).angles);
}

double& At(JointArray<double>& j, Joint joint) { return j[static_cast<size_t>(Index(joint))]; }

WalkState PushExpected(const WalkState& s, const Eigen::Vector3d& com) {
  WalkState out = s;
  out.expected_com_mm[static_cast<size_t>(out.expected_next)] = com;
  out.expected_next = (out.expected_next + 1) % kComHistory;
  out.expected_count = std::min(out.expected_count + 1, kComHistory);
  return out;
}

}  // namespace

WalkState InitialWalkState() { return WalkState{}; }

kinematics::LegGeometry IkGeometry(const WalkParams& p) {
  return {p.ik_hip_separation_mm, p.ik_thigh_mm, p.ik_thigh_forward_mm, p.ik_tibia_mm};
}

void WriteArms(JointArray<double>& j, double pitch_offset_deg, double roll_offset_deg) {
  At(j, Joint::kLShoulderPitch) = (kShoulderPitchDeg + pitch_offset_deg) * kDegToRad;
  At(j, Joint::kRShoulderPitch) = (kShoulderPitchDeg + pitch_offset_deg) * kDegToRad;
  // Shoulder "yaw" (laj2/raj2, z axis): left outward is +, right outward is -.
  At(j, Joint::kLShoulderYaw) = (kShoulderOutDeg + roll_offset_deg) * kDegToRad;
  At(j, Joint::kRShoulderYaw) = (-kShoulderOutDeg + roll_offset_deg) * kDegToRad;
  At(j, Joint::kLArmRoll) = -kElbowYawDeg * kDegToRad;
  At(j, Joint::kRArmRoll) = kElbowYawDeg * kDegToRad;
  At(j, Joint::kLArmYaw) = -kElbowRollDeg * kDegToRad;
  At(j, Joint::kRArmYaw) = kElbowRollDeg * kDegToRad;
}

JointArray<double> StandPosture(const WalkParams& p) {
  JointArray<double> joints{};
  FeetTargets feet;
  feet.left.position_mm = Eigen::Vector3d(p.x_offset_mm, 0.5 * p.foot_separation_mm, -p.torso_height_mm);
  feet.right.position_mm = Eigen::Vector3d(p.x_offset_mm, -0.5 * p.foot_separation_mm, -p.torso_height_mm);
  SolveLegs(p, feet, joints);
  WriteArms(joints, 0.0, 0.0);
  return joints;
}

Eigen::Vector3d DelayedExpectedCom(const WalkState& s, double lag_cycles) {
  if (s.expected_count == 0) return Eigen::Vector3d::Zero();
  const double lag = std::clamp(lag_cycles, 0.0, static_cast<double>(s.expected_count - 1));
  const int lo = static_cast<int>(std::floor(lag));
  const int hi = std::min(lo + 1, s.expected_count - 1);
  auto entry = [&](int back) {
    const int i = ((s.expected_next - 1 - back) % kComHistory + kComHistory) % kComHistory;
    return s.expected_com_mm[static_cast<size_t>(i)];
  };
  const double f = lag - lo;
  return (1.0 - f) * entry(lo) + f * entry(hi);
}

WalkOutput StepWalk(const WalkParams& p, const WalkState& state, const StepSize& target,
                    const Sensed& sensed, double dt_s) {
  WalkOutput out;
  WalkState s = state;

  // 1. Torso orientation.
  s.imu = UpdateImu(s.imu, sensed.gyro_deg_s, sensed.accel_m_s2, dt_s);
  const Eigen::Matrix3d torso = TorsoRotation(s.imu);

  // 2. Step control on the COM errors of the previous cycles.
  out.slow_down_factor = SlowDownFactor(ComErrorExcess(p, MeanComError(s.com_errors)));
  s.step = UpdateStep(p, s.step, target, out.slow_down_factor);

  // 3. Phase.
  const PhaseAdvance advance = AdvancePhase(s.phase, dt_s / p.phase_length_s, PendulumK(p));
  s.phase = advance.next;
  out.support_switched = advance.switched;

  // 4. Nominal targets.
  const FeetTargets nominal = NominalFeet(p, s.phase, s.step);

  // 5. Expected COM of the nominal command (torso upright, default COM offset, nominal arms).
  {
    FeetTargets shifted = nominal;
    shifted.left.position_mm.x() += p.default_com_x_mm;
    shifted.right.position_mm.x() += p.default_com_x_mm;
    JointArray<double> joints{};
    SolveLegs(p, shifted, joints);
    WriteArms(joints, 0.0, 0.0);
    out.expected_com_mm = kinematics::CentreOfMassWalkFrame(joints);
    s = PushExpected(s, out.expected_com_mm);
  }

  // 6. Sensed COM and the tracking error against the delayed expectation.
  const auto bodies = kinematics::ForwardBodies(sensed.joint_rad);
  const Eigen::Vector3d com =
      torso * kinematics::ToWalkFrameMm(kinematics::CentreOfMassConstruction(bodies));
  out.sensed_com_mm = Eigen::Vector3d(com.x(), com.y(), com.z() - kinematics::LowestSoleZMm(bodies, torso));
  const Eigen::Vector3d expected = DelayedExpectedCom(s, p.com_delay_s / dt_s);
  const Eigen::Vector2d error = out.sensed_com_mm.head<2>() - expected.head<2>();
  s.com_errors = PushComError(s.com_errors, error.allFinite() ? error : Eigen::Vector2d::Zero());

  // 7. Feedback on the foot targets and the arms.
  FeetTargets feet = nominal;
  const Eigen::Vector3d com_offset(-p.com_gain_x * out.sensed_com_mm.x(),
                                   -p.com_gain_y * out.sensed_com_mm.y(),
                                   -p.com_gain_z * out.sensed_com_mm.z());
  const Eigen::Matrix3d tilt = kinematics::Rotation(Eigen::Vector3d::UnitY(), -p.tilt_gain * s.imu.tilt_rad) *
                               kinematics::Rotation(Eigen::Vector3d::UnitX(), -p.roll_gain * s.imu.roll_rad);
  for (kinematics::FootPose* foot : {&feet.left, &feet.right}) {
    foot->position_mm = tilt * (foot->position_mm + com_offset);
    foot->rotation = tilt * foot->rotation;
  }
  out.feet = feet;

  // 8. Joints: legs by IK, balance terms, ankle sinusoid, arms, head.
  JointArray<double>& j = out.joint_targets_rad;
  SolveLegs(p, feet, j);
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    kinematics::LegAngles a = kinematics::ReadLeg(j, leg);
    a.hip_pitch_rad += p.balance_hip_pitch * s.imu.tilt_rad;
    a.knee_pitch_rad += p.balance_knee_pitch * s.imu.tilt_rad;
    a.hip_roll_rad += p.balance_hip_roll * s.imu.roll_rad;
    a.foot_roll_rad += p.balance_ankle_roll * s.imu.roll_rad;
    // Released: tau = phi (+1 while the left foot swings), the right foot half a cycle later;
    // the UT ankle pitch is SimSpark's with the sign flipped (positive = toe down).
    const double tau = s.phase.phase + (s.phase.left_swing ? 1.0 : 0.0) + (leg == Leg::kRight ? 1.0 : 0.0);
    a.foot_pitch_rad -= p.ankle_offset_rad + p.ankle_amplitude_rad * std::cos(std::numbers::pi * (tau + p.ankle_phase));
    kinematics::WriteLeg(j, leg, a);
  }
  const Eigen::Vector3d arm = expected - out.sensed_com_mm;
  WriteArms(j, p.arm_gain_x_deg_per_mm * arm.x(), p.arm_gain_y_deg_per_mm * arm.y());
  At(j, Joint::kHeadYaw) = 0.0;
  At(j, Joint::kHeadPitch) = 0.0;

  out.next = s;
  return out;
}

}  // namespace agent::walk
