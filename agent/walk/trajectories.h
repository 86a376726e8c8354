#pragma once
// The foot trajectories of the walk (paper Section 3; utaustinvilla-walk.md 2.5), as small pure
// curves and one function that puts them together. All targets are relative to the midpoint
// between the hips in the robot frame (x forward, y left, z up), in mm.
//
// Time variables:
//   - the lateral pendulum shift uses the raw phase phi: -1.5 + 0.5 cosh(0.5 k phi);
//   - every other curve (swing height, forward, lateral step, turn, swing ankle) uses the
//     normalised time t = (phi - phi_start) / (phi_end - phi_start) in [0, 1].
// Where the released code differs (its phase window drifts from [-0.5, 0.5] for slow sets):
//   - its forward, turn, swing-ankle and still/moving windows use phi + 0.5 instead of t, so
//     on a window like [-0.47, 0.47] they never reach their end values; holowalk's reach them;
//   - its lateral step profiles put the raw phi - f_s (not t - f_s) in the cosine, so they start
//     and end a little off 0/1 and jump at the window edges; holowalk uses the clean raised
//     cosines they approximate (towards: 0 -> 1, away: -1 -> 0 over the moving window);
//   - its swing-ankle bump, 0.5 (1 - cos(pi (t - F/2) / (F/2))) from t = 1 - F with
//     F = 2 (1 - f_g - f_a), is a bump over [1 - F, 1] only for F = 0.4 (the defaults);
//     holowalk uses the bump 0.5 (1 - cos(2 pi (t - 1 + F) / F)) over [1 - F, 1] (identical
//     for the defaults).
// The paper prints the forward curves shifted by -0.5 (x_stance = 0.5 - t + f_s with t in
// [0, 1]); holowalk follows the released curves, which the released sets were tuned on:
// stance 1 + f_s - t, swing f_s - t while still, then a sigmoid to 1 + 2 f_s, then 2 + f_s - t.

#include "agent/kinematics/leg_kinematics.h"
#include "agent/walk/phase.h"
#include "agent/walk/walk_params.h"

namespace agent::walk {

/// Step sizes per phase: forward mm, sideways mm (the torso moves half of it per phase), turn rad.
struct StepSize {
  double x_mm = 0;
  double y_mm = 0;
  double turn_rad = 0;
  bool operator==(const StepSize&) const = default;
};

/// Lateral pendulum shift (raw phase): -1.5 + 0.5 cosh(0.5 k phi); -1 at phi = 0, 0 at +-3.525/k.
double ShiftFrac(double phi, double k);

/// Swing height fraction: 0.5 (1 - cos(2 pi (t - f_g) / f_a)) for f_g < t < f_g + f_a, else 0.
double SwingHeightFrac(double t, double f_g, double f_a);

/// Where t lies in the swing foot's x-y window: u = (t - f_s) / f_m (< 0 still, > 1 done).
double MovingFrac(double t, double f_s, double f_m);

/// Logistic with scale 10 over u in [0, 1], rescaled to run exactly from 0 to 1.
double NormalisedSigmoid(double u);

/// Forward position of the stance foot in units of step_x: 1 + f_s - t.
double StanceForwardFrac(double t, double f_s);

/// Forward position of the swing foot in units of step_x: f_s - t while still, a sigmoid from 0
/// to 1 + 2 f_s while moving, 2 + f_s - t after. Continuous when f_m = 1 - 2 f_s.
double SwingForwardFrac(double t, double f_s, double f_m);

/// Lateral step profiles in units of step_y (the foot on the step side gets "towards").
double TowardsSwingFrac(double t, double f_s, double f_m);   ///< 0 -> 1 over the moving window
double AwaySwingFrac(double t, double f_s, double f_m);      ///< -1 -> 0 over the moving window
double TowardsStanceFrac(double t);  ///< 0.25 (1 + cos 2 pi t) for t < 0.5, then 0
double AwayStanceFrac(double t);     ///< 0 for t < 0.5, then -0.25 (1 + cos 2 pi t)

/// Raised cosine 0 -> 1 over the moving window (0 before, 1 after).
double MovingRaisedCosine(double t, double f_s, double f_m);

/// Hip yaw-pitch ("groin") angle, <= 0: 0 -> -|turn| while the foot on the turn side swings,
/// -|turn| -> 0 while the other foot swings (both hips get it; SimSpark range -90..1 deg).
double GroinAngle(double t, double f_s, double f_m, double turn_rad, bool left_swing);

/// Swing-ankle pitch fraction: a bump over [1 - F, 1], F = 2 (1 - f_g - f_a); 0 when F <= 0.
double SwingAnkleFrac(double t, double f_g, double f_a);

/// The nominal targets of both feet, no feedback: ankle positions, foot orientations (swing
/// ankle pitch) and the shared hip yaw-pitch.
struct FeetTargets {
  kinematics::FootPose left;
  kinematics::FootPose right;
  double hip_yaw_pitch_rad = 0;
};

FeetTargets NominalFeet(const WalkParams& params, const PhaseState& phase, const StepSize& step);

/// The nominal body velocity of a step size (DESIGN 6.2): v_x = step_x / phase_length,
/// v_y = step_y / (2 phase_length) (mm/s); turn_rad is left 0 (the turn the hip yaw-pitch
/// gives per step is not modelled).
StepSize NominalVelocity(const WalkParams& params, const StepSize& step);

/// The step for walking in direction `direction_deg` (0 forward, 90 left) at full speed with
/// no turn: the nominal velocity points along d, scaled so that the larger of
/// |x|/max_step_x and |y|/max_step_y is 1 (DESIGN 6.2).
StepSize DirectionalStep(const WalkParams& params, double direction_deg);

}  // namespace agent::walk
