#include "referee/physics_profile.h"

#include "core/error.h"

namespace referee {

std::string_view ProfileName(PhysicsProfileKind kind) {
  return kind == PhysicsProfileKind::kFaithful ? "faithful" : "fast";
}

PhysicsProfileKind ProfileByName(std::string_view name) {
  if (name == "fast") return PhysicsProfileKind::kFast;
  if (name == "faithful") return PhysicsProfileKind::kFaithful;
  throw core::UsageError(
      "unknown physics profile `{}`; accepted: fast (default, merged model) or faithful "
      "(SimSpark 2011 exactly)",
      name);
}

namespace {

// SimSpark 2011 (rcssserver3d 0.6.5 + SimSpark 0.2.2), simspark-2011.md section 8 items 1-21.
// The struct defaults are these values; see physics_profile.h for the per-field sources.
PhysicsProfile MakeFaithful() {
  PhysicsProfile p;
  p.kind = PhysicsProfileKind::kFaithful;
  return p;
}

// Fast: every value equal to faithful unless the table below gives a reason.
PhysicsProfile MakeFast() {
  PhysicsProfile p = MakeFaithful();
  p.kind = PhysicsProfileKind::kFast;
  p.merged_model = true;
  p.auto_disable_robots = false;
  return p;
}

}  // namespace

const PhysicsProfile& FaithfulProfile() {
  static const PhysicsProfile p = MakeFaithful();
  return p;
}

const PhysicsProfile& FastProfile() {
  static const PhysicsProfile p = MakeFast();
  return p;
}

const PhysicsProfile& Profile(PhysicsProfileKind kind) {
  return kind == PhysicsProfileKind::kFaithful ? FaithfulProfile() : FastProfile();
}

const std::vector<ProfileEntry>& ProfileTable() {
  static const std::vector<ProfileEntry> table = {
      {"solver / step", "dWorldStep 0.02 s, 1 step a cycle", "same",
       "SimSpark 2011; iterative QuickStep does not hold the Nao up (ode-notes 1, pitfall 1)"},
      {"world CFM / ERP / surface layer", "1e-5 / 0.2 / 0.001", "same", "SimSpark spark.rb"},
      {"bodies", "23 bodies, 22 hinges", "14 bodies: 9 universal + 4 hinge joints (22 DOF)",
       "the mass-only spheres (neck, shoulder, elbow, hip1, ankle) are merged into a neighbour "
       "with their mass and inertia, so the joint chain has the same kinematics; ~35 % fewer "
       "solver rows per robot and dWorldStep is cubic in rows (ode-notes part 2, A)"},
      {"auto-disable", "on (ODE defaults), nonzero command re-enables", "off for robots",
       "a disabled robot ignores new motor commands; never freeze a commanded robot (DESIGN 4)"},
      {"motor FMax / joint CFM", "10 N m / 1e-8", "same", "hingejoint.rsg; kept"},
      {"stops ERP / CFM / bounce / fudge", "0.8 / 1e-8 / 1 / 1e-5", "same", "hingejoint.rsg; kept"},
      {"joint ranges", "simspark-2011.md 1.3", "same", "kept"},
      {"friction", "mu infinite, FDS slip", "same", "SimSpark contact handler; kept"},
      {"robot-ground soft ERP/CFM/slip", "0.4 / 1e-4 / 5e-3", "same", "derived pair values"},
      {"foot-ground contacts per pair", "4", "4 (same)",
       "2 points make the sole a line: a standing robot rocked in a limit cycle (gyro up to "
       "15.7 deg/s, accelerometer y 1.9 m/s2 at rest, measured), for ~5 % speed (ode-notes D)"},
      {"robot-robot contacts", "one joint per point between the two bodies", "same (not split)",
       "split contacts (one per body against the static world) failed the push test: the struck "
       "robot moved 0.7 mm instead of 103 mm in 1 s (measured; faithful 0.103 m, fast unsplit "
       "0.094 m); a lagged reaction-force variant exploded (DESIGN 4)"},
      {"ball contacts", "pair values of simspark-2011.md 2.2", "same, never split",
       "dribbling needs momentum to pass between robot and ball"},
      {"drag robot / ball", "0.01, 0.01 / 0.01, 0.00005", "same", "dragcontroller.rsg, ball.rsg"},
  };
  return table;
}

}  // namespace referee
