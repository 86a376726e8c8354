#pragma once
// The 2011 soccer rules and automatic referee as pure logic: no ODE, no clock, no hidden state.
// One call per 20 ms cycle, after the physics step:
//
//   RulesStep out = referee::StepRules(config, field, state, observations, rng);
//   state = out.next;   // then the world carries out out.ball / out.moves; log out.events
//
// This follows rcssserver3d 0.6.5's SoccerRuleAspect::Update (simspark-2011.md 4.2-4.11, with the
// fixed goal counting of May 2011 and the fixed touch-group check of June 2011): the clock
// advances, CheckTime (half time, GameOver), the current play mode's update (BeforeKickOff,
// kick-off, kick-in, corner, goal kick, PlayOn: goal and ball out, Goal pause), then the
// automatic referee with the play mode read before that update. Automatic kick-off follows
// DESIGN 6.5: left kicks off the first half, right the second, the conceding team after a goal.
//
// Where SimSpark moved a body or the ball in the middle of its update, later checks of the same
// cycle see the moved position; StepRules does the same on its working copy, and reports each
// robot's final target once.
//
// Field frame: x toward the right team's goal, y left (seen from the left team), z up.
//
// Wiring to referee::World / Simulation (a RulesHook adapter, once per cycle after the step):
//   robots[i].player   = {world.side(id), world.unum(id)}
//   robots[i].torso_m  = world.Readings(id).torso_pose.translation()
//   robots[i].up_axis  = world.Readings(id).torso_pose.linear().col(2)
//   robots[i].bounds_m = RobotBounds(world.Readings(id))
//   ball_m, ball_velocity_m_s = world.Ball(); ball_touchers = world.BallTouchers() and
//   robot_contacts = world.RobotContacts(), each RobotId mapped to its PlayerId.
// Then: out.ball_m -> world.SetBall(p, zero velocity); each out.moves entry -> a rigid
// translation of that robot (orientation and joints kept, velocities zeroed); the percepts'
// play mode and game time come from out.next. Beams: BeamAllowed(state.play_mode) at the time
// the beam is realised, and ResolveBeam for the target.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agent/percept.h"
#include "core/random.h"
#include "referee/field_model.h"
#include "referee/rules_config.h"
#include "referee/sensor_readings.h"

namespace referee {

/// One rules cycle: SimSpark's fixed 20 ms step. Rule times are counted in cycles.
inline constexpr double kRulesCycleS = 0.02;
/// Uniform numbers the rules know (SimSpark: at most 11 per team, 1 = goalie).
inline constexpr int kMaxUnum = 11;
inline constexpr int kGoalieUnum = 1;

/// A player as the rules know it: team and uniform number (1..11).
struct PlayerId {
  agent::Side side = agent::Side::kLeft;
  int unum = 0;
  friend bool operator==(const PlayerId&, const PlayerId&) = default;
  friend auto operator<=>(const PlayerId&, const PlayerId&) = default;
};

/// What the referee tracks per player (SimSpark's playerGround, playerNotStanding, ...).
struct PlayerCounters {
  int64_t not_standing_cycles = 0;
  int64_t ground_cycles = 0;
  int64_t standing_cycles = 250;  ///< SimSpark's reset value: "standing for 5 s"
  bool inside_own_area = false;
  bool prev_inside_own_area = false;
  int64_t fault_cycles = 0;       ///< consecutive cycles with an offence
  int prev_touch_group_size = 1;  ///< size of its touch group in the previous cycle
  friend bool operator==(const PlayerCounters&, const PlayerCounters&) = default;
};

/// The last robot that touched the ball and the cycle of that step.
struct TouchRecord {
  PlayerId player;
  int64_t cycle = 0;
  friend bool operator==(const TouchRecord&, const TouchRecord&) = default;
};

/// Everything the rules carry from one cycle to the next.
struct GameState {
  int64_t cycle = 0;        ///< rules cycles so far (advances in every mode)
  int64_t game_cycles = 0;  ///< the game clock in cycles (stopped in BeforeKickOff and GameOver)
  int half = 1;             ///< 1 or 2
  agent::PlayMode play_mode = agent::PlayMode::kBeforeKickOff;
  int64_t mode_start_cycle = 0;  ///< `cycle` at the last play-mode change
  int score_left = 0;
  int score_right = 0;
  std::optional<TouchRecord> last_touch;
  /// The last ball position on the field (BallStateAspect's last valid position).
  Eigen::Vector3d last_valid_ball_m = Eigen::Vector3d(0, 0, 0.042);
  /// The restart spot of the current kick-in, corner or goal kick (SimSpark's mFreeKickPos).
  Eigen::Vector3d free_kick_m = Eigen::Vector3d(0, 0, 0.042);
  /// Per side (0 left, 1 right) and uniform number (index 1..11; 0 unused).
  std::array<std::array<PlayerCounters, kMaxUnum + 1>, 2> counters{};

  double game_time_s() const { return static_cast<double>(game_cycles) * kRulesCycleS; }
  double time_s() const { return static_cast<double>(cycle) * kRulesCycleS; }
  /// Time in the current play mode (SimSpark's GetModeTime).
  double mode_time_s() const {
    return static_cast<double>(cycle - mode_start_cycle) * kRulesCycleS;
  }
  int score(agent::Side side) const {
    return side == agent::Side::kLeft ? score_left : score_right;
  }
  PlayerCounters& Counters(PlayerId player);
  const PlayerCounters& Counters(PlayerId player) const;
  friend bool operator==(const GameState&, const GameState&) = default;
};

/// One robot as the world sees it after the physics step.
struct RobotObservation {
  PlayerId player;
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();  ///< torso centre (SimSpark's AgentAspect)
  /// The torso's up axis in the field frame (1 in z = upright). The 2011 referee itself uses
  /// only the torso height; this is carried for telemetry (DESIGN 6.2's fallen test).
  Eigen::Vector3d up_axis = Eigen::Vector3d::UnitZ();
  /// Axis-aligned box around the robot's colliders (SimSpark's GetAgentBoundingBox); the
  /// clearing rules test it against halves, circles and penalty areas.
  Eigen::AlignedBox3d bounds_m;
};

/// What the rules read each cycle.
struct RulesObservations {
  Eigen::Vector3d ball_m = Eigen::Vector3d(0, 0, 0.042);
  Eigen::Vector3d ball_velocity_m_s = Eigen::Vector3d::Zero();
  std::vector<RobotObservation> robots;
  /// Robots whose bodies touched the ball in this step. If several did, the last one listed
  /// counts as the last toucher (SimSpark's order was the collision callback order).
  std::vector<PlayerId> ball_touchers;
  /// Unordered pairs of robots whose bodies touched each other in this step.
  std::vector<std::pair<PlayerId, PlayerId>> robot_contacts;
};

/// Why a robot is moved.
enum class MoveReason {
  kBeforeKickOffClear,  ///< out of the opponent half before the kick-off (4.4)
  kKickOffClear,        ///< kick-off clearing of halves and centre circle (4.5)
  kFreeKickClear,       ///< opponent near a kick-in or corner spot (4.6)
  kGoalKickClear,       ///< opponent inside the goal-kick team's penalty area (4.6)
  kDropBallClear,       ///< near a dropped ball (4.5, 4.6)
  kReferee,             ///< automatic referee: moved beside the field (4.9, 4.10)
};
std::string_view MoveReasonName(MoveReason reason);

/// Move a robot rigidly so its torso centre is at `torso_m`: every body translated by the same
/// vector, orientation and joints kept, all velocities zeroed (SimSpark's MoveAgent).
struct RobotMove {
  PlayerId player;
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
  MoveReason reason = MoveReason::kReferee;
  friend bool operator==(const RobotMove&, const RobotMove&) = default;
};

/// The automatic referee's offences (4.10).
enum class Offence {
  kCrowding,        ///< our 2nd/3rd closest too near the ball while an opponent is close
  kIllegalDefence,  ///< too many of a team inside its own penalty area
  kFallenGround,    ///< on the ground too long
  kNotStanding,     ///< not standing too long
  kTouchGroup,      ///< joined a touching group that became too large
};
std::string_view OffenceName(Offence offence);

enum class EventKind {
  kModeChange,  ///< play mode changed: `mode` is the new one
  kGoal,        ///< `side` scored; `player` is the last toucher, if any
  kBallOut,     ///< ball left the field: `mode` is the restart, `position_m` its spot
  kDropBall,    ///< drop ball at `position_m`
  kHalfTime,    ///< the first half ended
  kGameOver,
  kOffence,     ///< `player` committed `offence` and was moved to `position_m`
};
std::string_view EventKindName(EventKind kind);

/// Telemetry of one cycle.
struct RulesEvent {
  EventKind kind = EventKind::kModeChange;
  double game_time_s = 0.0;
  agent::PlayMode mode = agent::PlayMode::kBeforeKickOff;
  std::optional<agent::Side> side;
  std::optional<PlayerId> player;
  std::optional<Offence> offence;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

/// The outcome of one cycle: the next state and what the world must carry out now.
struct RulesStep {
  GameState next;
  /// Put the ball here with zero linear and angular velocity.
  std::optional<Eigen::Vector3d> ball_m;
  /// One entry per moved robot (its final target this cycle, the last reason).
  std::vector<RobotMove> moves;
  std::vector<RulesEvent> events;
};

/// The state before the first cycle: BeforeKickOff, first half, 0:0.
GameState InitialGameState(const FieldModel& field);
/// Exact-bits hash of a GameState (determinism checks, next to the world's StateHash).
uint64_t HashGameState(const GameState& state);

/// One 20 ms rules cycle. `rng` supplies the clearing moves' U(a, b) draws and the touch-group
/// evaluation order; pass a stream derived from the run seed ("referee").
RulesStep StepRules(const RulesConfig& config, const FieldModel& field, const GameState& state,
                    const RulesObservations& observations, core::Rng& rng);

/// A kick-off for `side` now (the trainer's kickOff command, when automatic kick-off is off).
GameState KickOff(const GameState& state, agent::Side side);

/// The team that kicks off automatically: left in the first half, right in the second
/// (DESIGN 6.5; after a goal the conceding team, handled by StepRules).
agent::Side AutomaticKickOffSide(const GameState& state);

// --- beam (4.8) ---------------------------------------------------------------------------

/// Whether a beam acts in this play mode: BeforeKickOff, Goal_Left and Goal_Right only.
bool BeamAllowed(agent::PlayMode mode);

/// Where a legal beam puts the robot, in the field frame.
struct BeamTarget {
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();  ///< z = agent_radius_m
  /// Field-frame direction the robot faces (0 = +x), as referee::RobotPose::heading_rad.
  double heading_rad = 0.0;
  /// The torso's yaw about z from SimSpark's construction frame (model faces +y): the server's
  /// rot - 90 deg (left) / rot + 90 deg (right). Equals heading_rad - pi/2.
  double model_yaw_rad = 0.0;
};

/// The target of (beam x y rot) from `side` in `mode`: nullopt when the mode forbids beaming or
/// x, y or rot is not finite. x and y are own-team coordinates clamped to the own half
/// (x in [-L/2, 0], y in [-W/2, W/2]); the right team's are mirrored (x, y -> -x, -y).
/// rot is in degrees, 0 facing the opponent goal.
std::optional<BeamTarget> ResolveBeam(const RulesConfig& config, const FieldModel& field,
                                      agent::PlayMode mode, agent::Side side,
                                      const agent::Beam& beam);

// --- helpers for the world glue and scripted tests ------------------------------------------

/// A box around a robot from its readings: the torso centre and the five visible parts,
/// padded by `pad_m` (limb thickness). Stands in for SimSpark's collider bounding box.
Eigen::AlignedBox3d RobotBounds(const RobotReadings& readings, double pad_m = 0.06);
/// A box of the given half extents around a torso centre, down to the ground (scripted robots).
Eigen::AlignedBox3d BoundsAround(const Eigen::Vector3d& torso_m, double half_x_m = 0.1,
                                 double half_y_m = 0.15);

/// Whether the ball lies on the field: not wholly over a touch or goal line
/// (|x| < L/2 + r + 0.001 and |y| < W/2 + r + 0.001, BallStateAspect).
bool BallOnField(const FieldModel& field, const Eigen::Vector3d& ball_m);
/// The goal the ball is in, if any: the side whose goal it is (kLeft = the left team's goal at
/// -x). The goal sensor box or the fixed analytic check of May 2011 (4.7).
std::optional<agent::Side> GoalEntered(const FieldModel& field, const Eigen::Vector3d& ball_m,
                                       const Eigen::Vector3d& ball_velocity_m_s);
/// The penalty area of `side` (the rule area: 1.8 deep, 6.0 wide on the 2011 field), in x, y.
Eigen::AlignedBox2d PenaltyArea(const FieldModel& field, agent::Side side);
/// Where the automatic referee puts an offender (RepositionOutsidePos).
Eigen::Vector3d RepositionOutside(const RulesConfig& config, const FieldModel& field,
                                  PlayerId player, const Eigen::Vector3d& ball_m);

}  // namespace referee
