#pragma once
// The omnidirectional walk's parameters (paper Section 3, Table 1; every parameter of the
// released UT Austin Villa walk, utaustinvilla-walk.md 2.2, feedback terms included). Units are
// in the names: mm, rad, s; fractions are of one phase (one step of one foot). One field list,
// `WalkFields()`, drives loading, saving, validation and the optimiser's vector. Every key is
// stated in every file; nothing is defaulted (DESIGN 8).

#include <string>
#include <vector>

#include "core/fields.h"

namespace agent::walk {

struct WalkParams {
  // Step sizes (paper: maxStep_x, maxStep_y, maxStep_theta; per phase).
  double max_step_x_mm = 0;      ///< largest forward step per phase (utwalk_max_step_size_x)
  double max_step_y_mm = 0;      ///< largest sideways step per phase (utwalk_max_step_size_y)
  double max_step_turn_rad = 0;  ///< largest turn per phase (utwalk_max_step_size_angle)
  // Geometry of the gait.
  double shift_y_mm = 0;         ///< y_shift: side-to-side torso shift amplitude (utwalk_shift_amount)
  double torso_height_mm = 0;    ///< z_torso: hip-to-ankle height; sets k (utwalk_walk_height)
  double step_height_mm = 0;     ///< z_step: peak swing-foot lift (utwalk_step_height)
  double foot_separation_mm = 0;  ///< y_sep: lateral distance between the feet (released: 100)
  // Timing (fractions of a phase).
  double fraction_on_ground = 0;  ///< f_g: swing foot on the ground before lifting
  double fraction_in_air = 0;     ///< f_a: swing foot in the air (independent key, DESIGN 8)
  double fraction_still = 0;      ///< f_s: swing foot still in x-y before moving
  double fraction_moving = 0;     ///< f_m: swing foot moving in x-y (independent key)
  double phase_length_s = 0;      ///< phi_length: duration of one step
  // Step-size smoothing (paper delta, one per component).
  double step_change_x = 0;     ///< delta_x: step += delta (target - step) each cycle
  double step_change_y = 0;     ///< delta_y
  double step_change_turn = 0;  ///< delta_theta
  // Stability slow-down on COM error.
  double com_error_normal_mm = 0;  ///< err_norm: mean COM error below which nothing slows
  double com_error_max_mm = 0;     ///< err_max: mean COM error at which steps reach 0
  double com_delay_s = 0;          ///< delay between a command and its sensed effect on the COM
  // Torso offsets.
  double x_offset_mm = 0;        ///< x_offset: constant forward offset of both feet
  double x_factor = 0;           ///< x_factor: times step_x, subtracted from both feet's x
  double default_com_x_mm = 0;   ///< x offset used only for the expected COM (utwalk_default_com_pos_x)
  double swing_ankle_pitch_rad = 0;  ///< swing-foot pitch at touchdown, negative = toe up
  // Feedback gains.
  double tilt_gain = 0;  ///< IMU tilt -> rotation of the foot targets about y (utwalk_pid_tilt)
  double roll_gain = 0;  ///< IMU roll -> rotation of the foot targets about x (utwalk_pid_roll)
  double com_gain_x = 0;  ///< sensed COM x -> foot target offset (utwalk_pid_com_x)
  double com_gain_y = 0;  ///< sensed COM y -> foot target offset
  double com_gain_z = 0;  ///< sensed COM height -> foot target offset
  double arm_gain_x_deg_per_mm = 0;  ///< (expected - sensed COM) x -> shoulder pitch, deg per mm
  double arm_gain_y_deg_per_mm = 0;  ///< (expected - sensed COM) y -> shoulder roll, deg per mm
  double balance_hip_pitch = 0;   ///< hip pitch += gain * torso tilt (rad/rad)
  double balance_knee_pitch = 0;  ///< knee pitch += gain * torso tilt
  double balance_hip_roll = 0;    ///< hip roll += gain * torso roll
  double balance_ankle_roll = 0;  ///< ankle roll += gain * torso roll
  // Toe and ankle sinusoids (released for the toed type 4; the 2011 Nao has no toe joint, so
  // the toe keys are read, validated and have no effect).
  double toe_offset_rad = 0;
  double toe_amplitude_rad = 0;
  double toe_phase = 0;
  double ankle_offset_rad = 0;     ///< ankle pitch += offset + amplitude cos(pi (tau + phase))
  double ankle_amplitude_rad = 0;
  double ankle_phase = 0;
  // Leg inverse kinematics (the released sets assume the real Nao's lengths).
  double ik_hip_separation_mm = 0;  ///< distance between the two hip joints
  double ik_thigh_mm = 0;           ///< hip to knee, along the straight leg
  double ik_thigh_forward_mm = 0;   ///< forward offset of the knee from the hip (0 real Nao, 5 sim)
  double ik_tibia_mm = 0;           ///< knee to ankle

  bool operator==(const WalkParams&) const = default;
};

/// The field list: key (the section is "walk"), member, unit, loose sanity range, meaning.
core::FieldList<WalkParams> WalkFields();

/// Every field key in list order.
std::vector<std::string> WalkKeys();

/// Checks the per-field ranges and the relations between fields (err_max > err_norm, ...);
/// every problem, one line each.
std::vector<std::string> ValidateWalk(const WalkParams& params);

/// k = sqrt(g / z_torso) with g = 9806.65 mm/s^2; it multiplies the dimensionless phase.
double PendulumK(const WalkParams& params);

/// The paper's 14 optimised parameters as keys of the field list, delta standing for all three
/// step_change keys (DESIGN 6.4).
inline constexpr std::string_view kPaperOptimisedKeys[] = {
    "max_step_x_mm", "max_step_y_mm", "max_step_turn_rad", "shift_y_mm", "torso_height_mm",
    "step_height_mm", "fraction_on_ground", "fraction_still", "phase_length_s", "step_change_x",
    "x_offset_mm", "x_factor", "com_error_normal_mm", "com_error_max_mm"};

}  // namespace agent::walk
