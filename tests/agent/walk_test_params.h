#pragma once
// Parameter sets for the walk tests, copied from params/sets/initial.toml and
// params/sets/utaustinvilla-pos-t0.toml (source: the released UT Austin Villa defaults and
// type-0 positioning set, utaustinvilla-walk.md 2.2-2.3); the params tests check the files.

#include "agent/walk/walk_params.h"

namespace walk_test {

inline agent::walk::WalkParams Initial() {
  agent::walk::WalkParams p;
  p.max_step_x_mm = 50.0;
  p.max_step_y_mm = 40.0;
  p.max_step_turn_rad = 1.22;
  p.shift_y_mm = 20.0;
  p.torso_height_mm = 175.0;
  p.step_height_mm = 20.0;
  p.foot_separation_mm = 100.0;
  p.fraction_on_ground = 0.2;
  p.fraction_in_air = 0.6;
  p.fraction_still = 0.2;
  p.fraction_moving = 0.6;
  p.phase_length_s = 0.38;
  p.step_change_x = p.step_change_y = p.step_change_turn = 0.03;
  p.com_error_normal_mm = 7.5;
  p.com_error_max_mm = 12.5;
  p.com_delay_s = 0.02;
  p.x_offset_mm = 2.5;
  p.x_factor = 0.5;
  p.default_com_x_mm = 0.0;
  p.swing_ankle_pitch_rad = -0.087266463;
  p.tilt_gain = 0.15;
  p.roll_gain = 0.2;
  p.com_gain_x = 1.0;
  p.com_gain_y = 1.0;
  p.com_gain_z = 0.0;
  p.ik_hip_separation_mm = 100.0;
  p.ik_thigh_mm = 100.0;
  p.ik_thigh_forward_mm = 0.0;
  p.ik_tibia_mm = 102.75;
  return p;
}

inline agent::walk::WalkParams PosT0() {
  agent::walk::WalkParams p = Initial();
  p.max_step_turn_rad = 0.8545494920155963;
  p.max_step_x_mm = 97.3370999925245;
  p.max_step_y_mm = 86.05383913184158;
  p.shift_y_mm = -6.28025527312195;
  p.torso_height_mm = 164.73062881817913;
  p.step_height_mm = 99.78154903105181;
  p.fraction_still = 0.3335746450599291;
  p.fraction_on_ground = -0.02207231908990039;
  p.fraction_moving = 0.701917533891856;
  p.fraction_in_air = 1.1229075969791498;
  p.phase_length_s = 0.06252433781071613;
  p.default_com_x_mm = -0.03388678863233263;
  p.step_change_x = 0.015223307475066804;
  p.step_change_y = 0.049536000043868426;
  p.step_change_turn = 0.10935016019620925;
  p.com_error_normal_mm = 29.541917028506017;
  p.com_error_max_mm = 168.19797533625513;
  p.x_offset_mm = 5.383050376364819;
  p.x_factor = 1.186447305495243;
  p.swing_ankle_pitch_rad = -0.12017916982142124;
  p.tilt_gain = 0.19220698479426948;
  p.roll_gain = 0.0683336940436052;
  p.com_gain_x = 1.3388420239842675;
  p.com_gain_y = 1.0002121242348725;
  p.com_gain_z = 0.04401545283135938;
  p.arm_gain_x_deg_per_mm = -0.25099065181854435;
  p.arm_gain_y_deg_per_mm = -0.24379385047916316;
  return p;
}

// DynamicRewards as learned on course v2 with a free heading (2026-12-13, 50 generations;
// params/sets/dynamicRewards.toml of commit c4c9a64): one fixed sideways command turns it by
// about 40 degrees in 10 s, so it shows whether a policy holds the heading.
inline agent::walk::WalkParams TurningDynamicRewards() {
  agent::walk::WalkParams p = Initial();
  p.max_step_x_mm = 140.77318726642406;
  p.max_step_y_mm = 149.27753357326412;
  p.max_step_turn_rad = 1.3316445210246304;
  p.shift_y_mm = 4.880815931581238;
  p.torso_height_mm = 194.76259505974576;
  p.step_height_mm = 49.141892983050994;
  p.fraction_on_ground = -0.247359834841534;
  p.fraction_in_air = 1.494719669683068;
  p.fraction_still = 0.005190042295731678;
  p.fraction_moving = 0.9896199154085367;
  p.phase_length_s = 0.1821625124067661;
  p.step_change_x = 0.0884598565667813;
  p.step_change_y = 0.0884598565667813;
  p.step_change_turn = 0.0884598565667813;
  p.com_error_normal_mm = 7.7734313699538555;
  p.com_error_max_mm = 18.530078286603246;
  p.x_offset_mm = 2.2045399180683996;
  p.x_factor = 0.7130678594183735;
  p.arm_gain_x_deg_per_mm = 0.0;
  p.arm_gain_y_deg_per_mm = 0.0;
  p.balance_hip_pitch = 0.0;
  p.balance_knee_pitch = 0.0;
  p.balance_hip_roll = 0.0;
  p.balance_ankle_roll = 0.0;
  p.toe_offset_rad = 0.0;
  p.toe_amplitude_rad = 0.0;
  p.toe_phase = 0.0;
  p.ankle_offset_rad = 0.0;
  p.ankle_amplitude_rad = 0.0;
  p.ankle_phase = 0.0;
  return p;
}

}  // namespace walk_test
