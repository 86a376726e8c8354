#pragma once
// Physics profiles (DESIGN 4). One model description (agent/nao_model.h, referee/field_model.h),
// two ways to build it in ODE:
//  - faithful: SimSpark 2011 exactly (simspark-2011.md section 8, items 1-21);
//  - fast (the default): same kinematics and mass distribution, mass-only joint spheres merged
//    into their neighbours through universal joints (14 bodies), never auto-disabling robots.
// Every value is pinned here as data with its reason (`ProfileTable`), printed by the bench.

#include <string>
#include <string_view>
#include <vector>

namespace referee {

enum class PhysicsProfileKind { kFast = 0, kFaithful = 1 };

std::string_view ProfileName(PhysicsProfileKind kind);
/// "fast" or "faithful"; anything else is a usage error naming what is accepted.
PhysicsProfileKind ProfileByName(std::string_view name);

/// Surface parameters of one contact pair class (mu is always infinite, as in SimSpark 2011).
struct ContactSurface {
  double soft_erp = 0.2;
  double soft_cfm = 0.0;  ///< 0 = mode off
  double slip = 0.0;      ///< force-dependent slip (FDS) on both directions; 0 = off
  double bounce = 0.0;    ///< 0 = mode off
  double bounce_min_vel_m_s = 0.0;
  int max_contacts = 4;  ///< contact points per geom pair
};

struct PhysicsProfile {
  PhysicsProfileKind kind = PhysicsProfileKind::kFast;
  // World (simspark-2011.md 2.1).
  double step_s = 0.02;
  double gravity_m_s2 = 9.81;
  double world_cfm = 1e-5;
  double world_erp = 0.2;
  double contact_surface_layer_m = 0.001;
  bool auto_disable_robots = true;  ///< ODE default thresholds (0.01, 0.01, 10 steps)
  bool auto_disable_ball = true;
  // Robot model.
  bool merged_model = false;  ///< 14 bodies with universal joints instead of 23/22 hinges
  // Joint motors and stops (hingejoint.rsg, simspark-2011.md 1.4).
  double motor_fmax_nm = 10.0;
  double joint_cfm = 1e-8;
  double stop_erp = 0.8;
  double stop_cfm = 1e-8;
  double fudge_factor = 1e-5;
  double stop_bounce = 1.0;
  // Drag, force = -c v, torque = -c w (dragcontroller.rsg, ball.rsg).
  double robot_linear_drag = 0.01;
  double robot_angular_drag = 0.01;
  // Contacts (derived pair values, simspark-2011.md 2.2).
  ContactSurface robot_ground{0.4, 1e-4, 5e-3, 0.0, 0.0, 4};
  ContactSurface foot_ground{0.4, 1e-4, 5e-3, 0.0, 0.0, 4};
  ContactSurface robot_robot{0.6, 1e-4, 5e-3, 0.0, 0.0, 4};
  ContactSurface ball_ground{0.35, 0.05, 0.3025, 0.8, 0.8, 4};
  ContactSurface ball_robot{0.55, 0.02505, 0.3025, 0.8, 0.8, 4};
  ContactSurface ball_static{0.5, 0.05, 0.6, 0.8, 1.4, 4};    ///< goal posts, back bar, walls
  ContactSurface robot_static{0.6, 1e-4, 5e-3, 0.8, 2.0, 4};  ///< goal posts, back bar, walls
  /// Experimental, off in both profiles: each robot-robot contact point becomes one contact per
  /// body against the static world, so touching robots stay separate islands (DESIGN 4). It
  /// fails the fidelity push test (the struck robot barely moves), so fast does not use it.
  bool split_robot_robot_contacts = false;
  /// Explosion limits: any body beyond these is a physics failure.
  double max_linear_speed_m_s = 100.0;
  double max_angular_speed_rad_s = 1000.0;
  double max_abs_position_m = 1000.0;
};

const PhysicsProfile& FaithfulProfile();
const PhysicsProfile& FastProfile();
const PhysicsProfile& Profile(PhysicsProfileKind kind);

/// One pinned value of a profile with its reason (the bench and docs print this).
struct ProfileEntry {
  std::string key;
  std::string faithful;
  std::string fast;
  std::string reason;
};
const std::vector<ProfileEntry>& ProfileTable();

}  // namespace referee
