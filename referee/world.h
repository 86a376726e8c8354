#pragma once
// The physical world of a game or a single-robot protocol: the ODE model of the field (ground,
// boundary walls, goals), the ball and any number of 2011 Naos, stepped 0.02 s at a time
// (one ODE step per 20 ms cycle, as SimSpark 2011). Two physics profiles (DESIGN 4):
// `kFaithful` reproduces SimSpark 2011; `kFast` (the default) has the same kinematics and mass
// distribution built for speed. This header does not expose ODE.
//
// Frames. Field frame: x toward the right team's goal, y left (seen from the left team), z up,
// origin at the centre spot on the ground. A robot's body frames keep SimSpark's construction
// axes: in a body frame the robot faces +y, +x is its right and +z is up (agent/nao_model.h).
// So `RobotReadings::torso_pose.linear()` maps construction-frame vectors to the field frame,
// and a robot with heading 0 (facing +x) has torso rotation Rz(-90 deg).
//
// Cycle (DESIGN 3): the caller applies actions (SetJointVelocities, Beam, ...), then calls
// Step() once, then reads Readings()/Ball()/touches to build percepts and apply rules.
//
// Threads: a World is single-threaded; construct and step it on the same thread (ODE's
// per-thread collision data is allocated by the constructor). Separate Worlds in separate
// threads or processes are independent.
//
// Failures: Step() throws core::Error with ErrorKind::kPhysics when any body becomes NaN or
// explodes (absurd speed or position); the message names the body and the value. The world
// must not be stepped again after that.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agent/joints.h"
#include "agent/percept.h"
#include "referee/field_model.h"
#include "referee/physics_profile.h"
#include "referee/sensor_readings.h"

namespace referee {

/// A robot in one World: its index in AddRobot order (0, 1, ...).
struct RobotId {
  int index = -1;
  friend bool operator==(RobotId, RobotId) = default;
  friend auto operator<=>(RobotId, RobotId) = default;
};

/// Where to put a robot: the torso centre in the field frame and the direction it faces
/// (field frame, radians, 0 = facing +x, pi/2 = facing +y).
struct RobotPose {
  Eigen::Vector3d torso_position_m = Eigen::Vector3d(0, 0, kBeamTorsoHeightM);
  double heading_rad = 0.0;

  /// SimSpark's beam torso height (AgentRadius 0.4, simspark-2011.md 4.8).
  static constexpr double kBeamTorsoHeightM = 0.4;
};

struct BallState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
};

/// The last robot whose body touched the ball, and the world time of that step's end.
struct BallTouch {
  RobotId robot;
  double time_s = 0.0;
};

class World {
 public:
  /// One physics step: 0.02 s (SimSpark 2011, simspark-2011.md 2.1).
  static constexpr double kStepS = 0.02;

  /// The ground, walls, goals and the ball at rest on the centre spot. `seed` is the run seed
  /// (the world itself draws nothing random today; it is kept for the state's provenance).
  World(const FieldModel& field, PhysicsProfileKind profile = PhysicsProfileKind::kFast,
        uint64_t seed = 0);
  /// With explicit profile values (experiments and tests; games use the named profiles).
  World(const FieldModel& field, const PhysicsProfile& profile, uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const FieldModel& field() const;
  const PhysicsProfile& profile() const;
  uint64_t seed() const;
  /// Simulated time: kStepS per Step().
  double time_s() const;
  int64_t steps() const;

  // --- robots ---------------------------------------------------------------------------

  /// Builds a Nao in the zero pose (all joint angles 0) at `pose`. Any number of robots;
  /// (side, unum) must be unique. Readings are valid at once (before the first step).
  RobotId AddRobot(agent::Side side, int unum, const RobotPose& pose);
  int num_robots() const;
  /// The robot with this side and uniform number, if it is in the world.
  std::optional<RobotId> FindRobot(agent::Side side, int unum) const;
  agent::Side side(RobotId robot) const;
  int unum(RobotId robot) const;

  /// Velocity motor commands in rad/s (child relative to parent, the hinge angle's sense),
  /// clamped to +-agent::kMaxJointSpeedRadS; each persists until changed. In the faithful
  /// profile a nonzero command re-enables an auto-disabled body (SimSpark's HingeEffector).
  void SetJointVelocities(RobotId robot, const agent::JointArray<double>& velocity_rad_s);
  void SetJointVelocity(RobotId robot, agent::Joint joint, double velocity_rad_s);
  /// The commands in force (after clamping).
  const agent::JointArray<double>& JointVelocityCommands(RobotId robot) const;

  /// Readings after the last Step() (or after AddRobot/Beam/MoveRobot before any step).
  const RobotReadings& Readings(RobotId robot) const;

  /// SimSpark's beam: torso centre to (x, y, 0.4), torso orientation becomes the pure yaw
  /// `heading_rad`, the joint configuration is kept and every velocity is zeroed. No rule
  /// checks here (own half, play mode): that is the referee's job.
  void Beam(RobotId robot, double x_m, double y_m, double heading_rad);
  /// Moves the robot rigidly so that its torso centre is at `pose.torso_position_m` and its
  /// torso is upright with `pose.heading_rad`; joints kept, velocities zeroed (trainer
  /// "agent (move ...)" and the referee's repositioning).
  void MoveRobot(RobotId robot, const RobotPose& pose);
  /// SimSpark's referee move (MoveAgent): every body of the robot is translated by the same
  /// `translation_m` (field frame); orientations and the joint configuration are kept (a fallen
  /// robot stays fallen), every velocity is zeroed.
  void TranslateRobot(RobotId robot, const Eigen::Vector3d& translation_m);

  /// A force (field frame, N) applied at the torso centre on every step until changed
  /// (push tests, PILEC). Zero removes it.
  void SetExternalForce(RobotId robot, const Eigen::Vector3d& force_n);

  /// Total mass of the robot's ODE bodies (4.6071 kg in both profiles).
  double RobotMassKg(RobotId robot) const;

  // --- ball -----------------------------------------------------------------------------

  BallState Ball() const;
  /// Places the ball (field frame) with the given velocity, angular velocity zeroed, enabled.
  void SetBall(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s);
  /// Adds an impulse (N s) to the ball's centre now (takes effect in the next step).
  void AddBallImpulse(const Eigen::Vector3d& impulse_n_s);
  /// The last robot that touched the ball (over the whole run), if any.
  std::optional<BallTouch> LastBallTouch() const;
  /// Robots touching the ball in the last step (ascending).
  const std::vector<RobotId>& BallTouchers() const;

  // --- contacts between robots ----------------------------------------------------------

  /// Unordered pairs (first < second) of robots whose bodies touched in the last step,
  /// ascending, no duplicates (touch groups are built from this).
  const std::vector<std::pair<RobotId, RobotId>>& RobotContacts() const;

  // --- stepping -------------------------------------------------------------------------

  /// One physics step of kStepS: drag, external forces, collision, ODE step, readings,
  /// NaN/explosion check (throws core::Error kPhysics).
  void Step();

  /// Hash over every body's position, orientation, linear and angular velocity, the ball, the
  /// time and the motor commands (core::Hasher, exact bits): equal hashes = equal states.
  uint64_t StateHash() const;

  /// Number of ODE messages (warnings such as LCP internal errors) received so far; ODE
  /// messages are routed to the world and never abort the process.
  int64_t ode_message_count() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Torso up-axis z component (1 = upright) from the readings.
double TorsoUprightness(const RobotReadings& readings);

/// Fallen as the world decides it for games and protocols alike (DESIGN 6.2): torso centre
/// below 0.25 m or its up axis' z component below 0.6.
inline constexpr double kFallenTorsoHeightM = 0.25;
inline constexpr double kFallenUprightness = 0.6;

/// True when the world calls a torso at this height and uprightness fallen.
bool IsFallen(double torso_height_m, double uprightness);
/// The same for a robot's readings.
bool IsFallen(const RobotReadings& readings);

}  // namespace referee
