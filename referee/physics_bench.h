#pragma once
// Physics scenarios shared by the fidelity tests and `holowalk bench physics` (DESIGN 4): a tiny
// joint P controller (not the agent's servo), a slightly crouched stand pose, stepping in place,
// and the bench scenarios S1W, S18W and PILEC.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "agent/joints.h"
#include "referee/physics_profile.h"
#include "referee/world.h"

namespace referee::bench {

/// Stand pose: legs crouched by `crouch_rad` (hip pitch +c, knee -2c, ankle pitch +c, so the
/// feet stay flat), arms hanging nearly down (shoulder pitch -1.4 rad), everything else 0.
agent::JointArray<double> StandPose(double crouch_rad = 0.35);

/// Stepping in place (ode-notes part 2, S1W): per leg lift = amp * max(0, sin(2 pi f t + phase)),
/// the legs in anti-phase; lift adds hip +l, knee -2l, ankle +l to the stand pose.
agent::JointArray<double> SteppingPose(double t_s, double frequency_hz = 2.0,
                                       double amplitude_rad = 0.2);

/// v = clamp(kp (target - angle)) for every joint (rad/s; the world clamps to 6.1395).
agent::JointArray<double> PControl(const agent::JointArray<double>& target_rad,
                                   const agent::JointArray<double>& angle_rad,
                                   double kp_per_s = 10.0);

/// Upright (torso up axis z > 0.8) and torso centre between 0.30 and 0.45 m.
bool IsStanding(const RobotReadings& readings);

/// 18 robots spread over a field (9 a side on a 3 x 3 grid in each half, facing the other goal),
/// torso at the beam height.
std::vector<RobotPose> SpreadPoses(const FieldModel& field);

enum class Scenario { kS1W, kS18W, kPilec };
std::string_view ScenarioName(Scenario s);
/// "S1W", "S18W", "PILEC" (case-insensitive); else a usage error naming what is accepted.
Scenario ScenarioByName(std::string_view name);

struct ScenarioResult {
  double sim_s = 0.0;
  double wall_s = 0.0;
  double cpu_s = 0.0;           ///< process CPU time (robust on a shared machine)
  int robots = 0;
  int standing = 0;
  uint64_t state_hash = 0;
  bool failed = false;  ///< physics failure (the message is in `failure`)
  std::string failure;
  double rtf() const { return wall_s > 0 ? sim_s / wall_s : 0.0; }
  double cpu_rtf() const { return cpu_s > 0 ? sim_s / cpu_s : 0.0; }
};

/// Runs one scenario for `seconds` of simulated time, every robot P-controlled every step.
/// S1W: one robot, stepping from t = 0.5 s. S18W: 18 spread robots, stepping. PILEC: 18
/// robots; four stand up 0.6 m from the ball, are moved (arms down, not overlapping) to 0.25 m
/// from it on its four sides at t = 0.5 s and pushed 15 N toward it from then on.
ScenarioResult RunScenario(Scenario scenario, PhysicsProfileKind profile, double seconds,
                           uint64_t seed = 1);

}  // namespace referee::bench
