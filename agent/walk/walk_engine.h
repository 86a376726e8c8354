#pragma once
// The omnidirectional walk engine (paper Section 3) as one pure function of explicit state:
// WalkState + the wanted step + what the robot senses in, the next WalkState + foot targets +
// the 22 joint targets out. No clocks (dt is an argument), no hidden members.
//
// Each cycle, in order:
//   1. torso tilt/roll from gyro + accelerometer (imu.h);
//   2. step control: target step cropped, slowed by 1 - 2e/(1+e) on the 20-cycle mean COM
//      error of the previous cycles, smoothed by delta, cropped (step_control.h);
//   3. phase advance and, past phi_end, support exchange with the pendulum restart (phase.h);
//   4. nominal foot targets (trajectories.h);
//   5. expected COM: the nominal targets shifted by (default_com_x, 0, 0), through IK, the
//      arms at their nominal posture, torso upright, through the simulated Nao's FK and masses
//      (kinematics/body_model.h); kept in a history so that it can be compared with what is
//      sensed com_delay_s later;
//   6. sensed COM: FK of the sensed joint angles, rotated by the sensed tilt/roll; x, y
//      relative to the hip midpoint, z above the lowest sole corner; error = sensed - expected
//      (delayed) goes into the 20-cycle window;
//   7. feedback: foot targets += -(com_gain . sensed COM), then rotated about the hip midpoint
//      by Ry(-tilt_gain tilt) Rx(-roll_gain roll); arms: shoulder pitch -80 deg +
//      arm_gain_x (expected - sensed).x, shoulder roll 15 deg (outward) + arm_gain_y (...).y
//      (mm read as degrees, as released);
//   8. leg IK (link lengths from the parameters), then the balance terms (hip/knee pitch +=
//      gain tilt, hip/ankle roll += gain roll) and the ankle-pitch sinusoid.
//
// Where the released code differs: it evaluates the expected COM by re-running the foot curves
// at phi - delay/phase_length with the current step sizes (wrapping into the previous phase);
// holowalk keeps the expected COM of past cycles and interpolates, so the delay may be any
// length up to 0.3 s. Its body model uses the real Nao's masses (B-Human MassCalibration);
// holowalk's uses the simulated 2011 Nao's, so released sets tuned with real-Nao masses see
// slightly different COM errors (DESIGN 8). The released sensed COM uses a Kalman IMU filter;
// holowalk a complementary filter.

#include <array>

#include <Eigen/Core>

#include "agent/joints.h"
#include "agent/walk/imu.h"
#include "agent/walk/phase.h"
#include "agent/walk/step_control.h"
#include "agent/walk/trajectories.h"
#include "agent/walk/walk_params.h"

namespace agent::walk {

/// Expected-COM history length (cycles); com_delay_s up to 0.3 s at 20 ms needs 16.
inline constexpr int kComHistory = 32;

struct WalkState {
  PhaseState phase;
  StepSize step;  ///< the smoothed step in force
  ImuEstimate imu;
  ComErrorWindow com_errors;
  std::array<Eigen::Vector3d, kComHistory> expected_com_mm{};  ///< ring, newest at next - 1
  int expected_count = 0;
  int expected_next = 0;
};

/// A fresh walk: phase [-0.5, 0.5], left foot swings first, no step.
WalkState InitialWalkState();

/// What the engine reads off the robot each cycle.
struct Sensed {
  JointArray<double> joint_rad{};                        ///< hinge angles, SimSpark convention
  Eigen::Vector3d gyro_deg_s = Eigen::Vector3d::Zero();  ///< SimSpark torso frame
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();  ///< SimSpark torso frame, includes -g
};

struct WalkOutput {
  WalkState next;
  FeetTargets feet;                      ///< after feedback, what the IK solved
  JointArray<double> joint_targets_rad{};  ///< all 22 joints (head 0)
  Eigen::Vector3d expected_com_mm = Eigen::Vector3d::Zero();  ///< this cycle's, walk frame
  Eigen::Vector3d sensed_com_mm = Eigen::Vector3d::Zero();    ///< x, y walk frame; z height
  double slow_down_factor = 1.0;
  bool support_switched = false;
};

/// One 20 ms (dt_s) cycle of the walk toward the wanted step (per phase; cropped to the maxima).
WalkOutput StepWalk(const WalkParams& params, const WalkState& state, const StepSize& target,
                    const Sensed& sensed, double dt_s);

/// The nominal arm posture (SimSpark convention, rad) with COM-error offsets in degrees:
/// shoulder pitch -80 deg + dx (arms down), shoulder "yaw" 15 deg outward + dy (both arms
/// toward +y for dy > 0), elbow 70 deg and 15 deg (released hard-coded posture).
void WriteArms(JointArray<double>& joints_rad, double pitch_offset_deg, double roll_offset_deg);

/// The standing posture of a parameter set: both feet flat at (x_offset, +-y_sep/2,
/// -z_torso), hip yaw-pitch 0, nominal arms, head 0. The walk starts from (and near) it.
JointArray<double> StandPosture(const WalkParams& params);

/// The IK geometry a parameter set names.
kinematics::LegGeometry IkGeometry(const WalkParams& params);

/// The expected COM of `lag_cycles` ago (0 = newest), linearly interpolated; the oldest
/// entry when the history is shorter.
Eigen::Vector3d DelayedExpectedCom(const WalkState& state, double lag_cycles);

}  // namespace agent::walk
