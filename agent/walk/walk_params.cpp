#include "agent/walk/walk_params.h"

#include <cmath>

namespace agent::walk {

namespace {

using P = WalkParams;

// Loose sanity ranges: wide enough for every released set (utaustinvilla-walk.md 2.3, types
// 0-4, pos and app) and for CMA-ES excursions; they catch typos and unit mistakes, not bad
// walks. Bounds for learning live in the task files (DESIGN 6.4).
constexpr core::Field<P> kFields[] = {
    {"max_step_x_mm", &P::max_step_x_mm, "mm", 0, 400, "largest forward step per phase (maxStep_x; utwalk_max_step_size_x)"},
    {"max_step_y_mm", &P::max_step_y_mm, "mm", 0, 400, "largest sideways step per phase (maxStep_y; utwalk_max_step_size_y)"},
    {"max_step_turn_rad", &P::max_step_turn_rad, "rad", 0, 3.2, "largest turn per phase (maxStep_theta; utwalk_max_step_size_angle)"},
    {"shift_y_mm", &P::shift_y_mm, "mm", -150, 150, "side-to-side torso shift amplitude (y_shift; utwalk_shift_amount)"},
    {"torso_height_mm", &P::torso_height_mm, "mm", 50, 400, "hip-to-ankle height of the torso (z_torso; utwalk_walk_height)"},
    {"step_height_mm", &P::step_height_mm, "mm", 0, 250, "peak swing-foot lift (z_step; utwalk_step_height)"},
    {"foot_separation_mm", &P::foot_separation_mm, "mm", 20, 300, "lateral distance between the feet (y_sep; released hard-coded 100)"},
    {"fraction_on_ground", &P::fraction_on_ground, "", -2, 1, "phase fraction the swing foot stays down before lifting (f_g; utwalk_fraction_on_ground)"},
    {"fraction_in_air", &P::fraction_in_air, "", 0.01, 4, "phase fraction the swing foot is in the air (f_a; utwalk_fraction_in_air)"},
    {"fraction_still", &P::fraction_still, "", -1, 1, "phase fraction the swing foot stays still in x-y (f_s; utwalk_fraction_still)"},
    {"fraction_moving", &P::fraction_moving, "", 0.01, 4, "phase fraction the swing foot moves in x-y (f_m; utwalk_fraction_moving)"},
    {"phase_length_s", &P::phase_length_s, "s", 0.005, 2, "duration of one step (phi_length; utwalk_phase_length)"},
    {"step_change_x", &P::step_change_x, "", 0, 1, "step-size smoothing gain, x (delta; utwalk_pid_step_size_x)"},
    {"step_change_y", &P::step_change_y, "", 0, 1, "step-size smoothing gain, y (delta; utwalk_pid_step_size_y)"},
    {"step_change_turn", &P::step_change_turn, "", 0, 1, "step-size smoothing gain, turn (delta; utwalk_pid_step_size_rot)"},
    {"com_error_normal_mm", &P::com_error_normal_mm, "mm", -500, 1000, "mean COM error below which steps are not slowed (err_norm; utwalk_max_normal_com_error)"},
    {"com_error_max_mm", &P::com_error_max_mm, "mm", -500, 1000, "mean COM error at which steps reach 0 (err_max; utwalk_max_acceptable_com_error)"},
    {"com_delay_s", &P::com_delay_s, "s", 0, 0.3, "delay between commands and their sensed effect on the COM (paper ~0.08; released 0.02)"},
    {"x_offset_mm", &P::x_offset_mm, "mm", -100, 100, "constant forward offset of both feet (x_offset; utwalk_fwd_offset)"},
    {"x_factor", &P::x_factor, "", -5, 5, "times step_x, subtracted from both feet's x (x_factor; utwalk_fwd_offset_factor)"},
    {"default_com_x_mm", &P::default_com_x_mm, "mm", -200, 200, "x offset of the expected COM only (utwalk_default_com_pos_x)"},
    {"swing_ankle_pitch_rad", &P::swing_ankle_pitch_rad, "rad", -1, 1, "swing-foot pitch at touchdown, negative = toe up (utwalk_swing_ankle_offset)"},
    {"tilt_gain", &P::tilt_gain, "", -5, 5, "IMU tilt -> foot-target rotation about y (utwalk_pid_tilt)"},
    {"roll_gain", &P::roll_gain, "", -5, 5, "IMU roll -> foot-target rotation about x (utwalk_pid_roll)"},
    {"com_gain_x", &P::com_gain_x, "", -5, 5, "sensed COM x -> foot-target offset (utwalk_pid_com_x)"},
    {"com_gain_y", &P::com_gain_y, "", -5, 5, "sensed COM y -> foot-target offset (utwalk_pid_com_y)"},
    {"com_gain_z", &P::com_gain_z, "", -5, 5, "sensed COM height -> foot-target offset (utwalk_pid_com_z)"},
    {"arm_gain_x_deg_per_mm", &P::arm_gain_x_deg_per_mm, "deg/mm", -5, 5, "COM error x -> shoulder pitch (utwalk_pid_arm_x)"},
    {"arm_gain_y_deg_per_mm", &P::arm_gain_y_deg_per_mm, "deg/mm", -5, 5, "COM error y -> shoulder roll (utwalk_pid_arm_y)"},
    {"balance_hip_pitch", &P::balance_hip_pitch, "rad/rad", -5, 5, "hip pitch += gain * torso tilt (utwalk_balance_hip_pitch)"},
    {"balance_knee_pitch", &P::balance_knee_pitch, "rad/rad", -5, 5, "knee pitch += gain * torso tilt (utwalk_balance_knee_pitch)"},
    {"balance_hip_roll", &P::balance_hip_roll, "rad/rad", -5, 5, "hip roll += gain * torso roll (utwalk_balance_hip_roll)"},
    {"balance_ankle_roll", &P::balance_ankle_roll, "rad/rad", -5, 5, "ankle roll += gain * torso roll (utwalk_balance_ankle_roll)"},
    {"toe_offset_rad", &P::toe_offset_rad, "rad", -1, 1, "toe sinusoid offset; no toe joint on the 2011 Nao (utwalk_toe_const_offset)"},
    {"toe_amplitude_rad", &P::toe_amplitude_rad, "rad", -1, 1, "toe sinusoid amplitude; no effect on the 2011 Nao (utwalk_toe_amplitude)"},
    {"toe_phase", &P::toe_phase, "", -2, 2, "toe sinusoid phase; no effect on the 2011 Nao (utwalk_toe_phase_offset)"},
    {"ankle_offset_rad", &P::ankle_offset_rad, "rad", -1, 1, "ankle pitch sinusoid offset (utwalk_ankle_const_offset)"},
    {"ankle_amplitude_rad", &P::ankle_amplitude_rad, "rad", -1, 1, "ankle pitch sinusoid amplitude (utwalk_ankle_amplitude)"},
    {"ankle_phase", &P::ankle_phase, "", -2, 2, "ankle pitch sinusoid phase (utwalk_ankle_phase_offset)"},
    {"ik_hip_separation_mm", &P::ik_hip_separation_mm, "mm", 20, 300, "IK: distance between the hip joints (real Nao 100, sim 110)"},
    {"ik_thigh_mm", &P::ik_thigh_mm, "mm", 20, 300, "IK: hip to knee (real Nao 100, sim 120)"},
    {"ik_thigh_forward_mm", &P::ik_thigh_forward_mm, "mm", -50, 50, "IK: knee forward of the hip in the straight leg (real Nao 0, sim 5)"},
    {"ik_tibia_mm", &P::ik_tibia_mm, "mm", 20, 300, "IK: knee to ankle (real Nao 102.75, sim 100)"},
};

}  // namespace

core::FieldList<WalkParams> WalkFields() { return kFields; }

std::vector<std::string> WalkKeys() { return core::FieldKeys(WalkFields()); }

std::vector<std::string> ValidateWalk(const WalkParams& params) {
  std::vector<std::string> problems = core::Validate(params, WalkFields());
  if (!(params.com_error_max_mm > params.com_error_normal_mm)) {
    problems.push_back(fmt::format(
        "`com_error_max_mm` = {} must exceed `com_error_normal_mm` = {} (the slow-down divides "
        "by their difference)",
        params.com_error_max_mm, params.com_error_normal_mm));
  }
  const double reach = std::hypot(params.ik_thigh_mm, params.ik_thigh_forward_mm) + params.ik_tibia_mm;
  if (params.torso_height_mm >= reach) {
    problems.push_back(fmt::format(
        "`torso_height_mm` = {} is not below the leg's reach ik_thigh + ik_tibia = {} mm; the "
        "legs could not bend",
        params.torso_height_mm, reach));
  }
  return problems;
}

double PendulumK(const WalkParams& params) { return std::sqrt(9806.65 / params.torso_height_mm); }

}  // namespace agent::walk
