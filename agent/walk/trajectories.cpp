#include "agent/walk/trajectories.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agent::walk {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSigmoidScale = 10.0;  // released hard-coded constant (utaustinvilla-walk.md 2.2)

double Logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

double ShiftFrac(double phi, double k) { return -1.5 + 0.5 * std::cosh(0.5 * k * phi); }

double SwingHeightFrac(double t, double f_g, double f_a) {
  if (!(t > f_g && t < f_g + f_a)) return 0.0;
  return 0.5 * (1.0 - std::cos(2.0 * kPi * (t - f_g) / f_a));
}

double MovingFrac(double t, double f_s, double f_m) { return (t - f_s) / f_m; }

double NormalisedSigmoid(double u) {
  const double lo = Logistic(-0.5 * kSigmoidScale), hi = Logistic(0.5 * kSigmoidScale);
  return (Logistic(kSigmoidScale * (u - 0.5)) - lo) / (hi - lo);
}

double StanceForwardFrac(double t, double f_s) { return 1.0 + f_s - t; }

double SwingForwardFrac(double t, double f_s, double f_m) {
  const double u = MovingFrac(t, f_s, f_m);
  if (u < 0) return f_s - t;
  if (u < 1) return (1.0 + 2.0 * f_s) * NormalisedSigmoid(u);
  return 2.0 + f_s - t;
}

double MovingRaisedCosine(double t, double f_s, double f_m) {
  const double u = MovingFrac(t, f_s, f_m);
  if (u < 0) return 0.0;
  if (u < 1) return 0.5 * (1.0 - std::cos(kPi * u));
  return 1.0;
}

double TowardsSwingFrac(double t, double f_s, double f_m) { return MovingRaisedCosine(t, f_s, f_m); }

double AwaySwingFrac(double t, double f_s, double f_m) { return MovingRaisedCosine(t, f_s, f_m) - 1.0; }

double TowardsStanceFrac(double t) { return t < 0.5 ? 0.25 * (1.0 + std::cos(2.0 * kPi * t)) : 0.0; }

double AwayStanceFrac(double t) { return t < 0.5 ? 0.0 : -0.25 * (1.0 + std::cos(2.0 * kPi * t)); }

double GroinAngle(double t, double f_s, double f_m, double turn_rad, bool left_swing) {
  const double p = MovingRaisedCosine(t, f_s, f_m);
  const bool swing_on_turn_side = left_swing == (turn_rad >= 0);
  return -std::abs(turn_rad) * (swing_on_turn_side ? p : 1.0 - p);
}

double SwingAnkleFrac(double t, double f_g, double f_a) {
  const double f = 2.0 * (1.0 - f_g - f_a);
  if (!(f > 0) || t < 1.0 - f) return 0.0;
  return 0.5 * (1.0 - std::cos(2.0 * kPi * (t - 1.0 + f) / f));
}

FeetTargets NominalFeet(const WalkParams& p, const PhaseState& phase, const StepSize& step) {
  const double t = NormalisedTime(phase);
  const double k = PendulumK(p);
  const bool left_swing = phase.left_swing;

  // Forward: both feet share the torso offset x_offset - x_factor step_x.
  const double dx = p.x_offset_mm - p.x_factor * step.x_mm;
  const double stance_x = StanceForwardFrac(t, p.fraction_still) * step.x_mm + dx;
  const double swing_x = SwingForwardFrac(t, p.fraction_still, p.fraction_moving) * step.x_mm + dx;

  // Sideways: the stance foot follows the pendulum; the swing foot keeps y_sep from it; the
  // foot on the side of the step gets the "towards" profiles, the other the "away" ones.
  const double shift = p.shift_y_mm * ShiftFrac(phase.phase, k);
  const bool left_towards = step.y_mm >= 0;
  const bool swing_towards = left_swing == left_towards;
  const double stance_step =
      step.y_mm * (swing_towards ? AwayStanceFrac(t) : TowardsStanceFrac(t));
  const double swing_step =
      step.y_mm * (swing_towards ? TowardsSwingFrac(t, p.fraction_still, p.fraction_moving)
                                 : AwaySwingFrac(t, p.fraction_still, p.fraction_moving));
  const double side = left_swing ? -1.0 : 1.0;  // +1 when the left foot is the stance foot
  const double stance_y = side * (0.5 * p.foot_separation_mm + shift) + stance_step;
  const double swing_y = stance_y - side * p.foot_separation_mm + swing_step;

  // Height: the stance foot stays down; the swing foot lifts on a cosine.
  const double stance_z = -p.torso_height_mm;
  const double swing_z =
      -p.torso_height_mm + p.step_height_mm * SwingHeightFrac(t, p.fraction_on_ground, p.fraction_in_air);

  // Swing-foot pitch (negative = toe up) near touchdown.
  const double ankle = p.swing_ankle_pitch_rad * SwingAnkleFrac(t, p.fraction_on_ground, p.fraction_in_air);

  FeetTargets out;
  kinematics::FootPose stance, swing;
  stance.position_mm = Eigen::Vector3d(stance_x, stance_y, stance_z);
  swing.position_mm = Eigen::Vector3d(swing_x, swing_y, swing_z);
  swing.rotation = kinematics::Rotation(Eigen::Vector3d::UnitY(), ankle);
  out.left = left_swing ? swing : stance;
  out.right = left_swing ? stance : swing;
  out.hip_yaw_pitch_rad =
      GroinAngle(t, p.fraction_still, p.fraction_moving, step.turn_rad, left_swing);
  return out;
}

StepSize NominalVelocity(const WalkParams& params, const StepSize& step) {
  return {step.x_mm / params.phase_length_s, step.y_mm / (2.0 * params.phase_length_s), 0.0};
}

StepSize DirectionalStep(const WalkParams& params, double direction_deg) {
  const double d = direction_deg * kPi / 180.0;
  // Velocity along d: step_x ~ cos d, step_y ~ 2 sin d (the torso moves half of step_y).
  double x = std::cos(d), y = 2.0 * std::sin(d);
  if (std::abs(x) < 1e-12) x = 0.0;
  if (std::abs(y) < 1e-12) y = 0.0;
  const double scale = std::max(std::abs(x) / params.max_step_x_mm, std::abs(y) / params.max_step_y_mm);
  if (!(scale > 0)) return {};
  return {x / scale, y / scale, 0.0};
}

}  // namespace agent::walk
