#pragma once
// 9 vs 9 games: the rules adapter (the 2011 rules and automatic referee of referee/rules.h as a
// Simulation RulesHook over a real World) and the game runner (setup, beams, the loop until
// GameOver, telemetry, physics failure -> aborted).
//
//   referee::GameConfig config;  config.seed = 123;  config.half_seconds = 300;
//   referee::GameResult r = referee::RunGame(config, left_team, right_team);
//
// The runner knows agents only through a factory per team (agent::Agent behind Think); which
// agent definitions and parameter sets play is the caller's business (params/agent_def.h,
// app/cmd_game.cpp). Every random draw comes from the run seed: the referee's stream
// ("referee"), the simulation's vision streams, and each agent's seed
// DeriveSeed(seed, "agent/<side>/<unum>").
//
// Referee moves: as SimSpark's MoveAgent, World::TranslateRobot moves the robot rigidly to the
// new torso position keeping its orientation and joints (a fallen robot stays fallen).

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/percept.h"
#include "referee/field_model.h"
#include "referee/physics_profile.h"
#include "referee/rules.h"
#include "referee/rules_config.h"
#include "referee/simulation.h"
#include "referee/world.h"

namespace referee {

/// Counts of what the rules did, by kind.
struct RulesTally {
  std::map<std::string, int> restarts;         ///< ball-out restarts by play mode name
  std::map<std::string, int> offences;         ///< automatic-referee offences by kind
  std::map<std::string, int> moves;            ///< robot moves by reason
  int drop_balls = 0;
  int ball_placements = 0;  ///< the referee moved the ball (holding it in place is not one)
};

/// A goal: game time, the scoring side, and the last toucher (may be of the other side: an own
/// goal), if any.
struct GoalRecord {
  double game_time_s = 0.0;
  agent::Side side = agent::Side::kLeft;
  std::optional<PlayerId> last_toucher;
};

/// The rules as a Simulation hook: observations from the World after each step, StepRules with
/// the run's "referee" stream, the ball placement and robot moves applied to the World, the
/// GameStatus (play mode, game clock) published to the percepts, beams vetoed by BeamAllowed.
class RulesAdapter : public RulesHook {
 public:
  RulesAdapter(RulesConfig config, FieldModel field, uint64_t run_seed);

  void AfterStep(World& world, GameStatus& status) override;
  bool AllowBeam(const World& world, const GameStatus& status, RobotId robot) const override;

  const GameState& state() const { return state_; }
  /// For a trainer (holowalk serve's monitor port): play mode, game clock and score as SimSpark's
  /// trainer commands set them; the rules go on from the changed state at the next step.
  GameState& mutable_state() { return state_; }
  const RulesConfig& config() const { return config_; }
  const RulesTally& tally() const { return tally_; }
  const std::vector<GoalRecord>& goals() const { return goals_; }
  /// The events of the last AfterStep.
  const std::vector<RulesEvent>& last_events() const { return last_events_; }
  /// The robot moves of the last AfterStep.
  const std::vector<RobotMove>& last_moves() const { return last_moves_; }
  /// Wall time spent in AfterStep so far.
  double wall_s() const { return wall_s_; }

  /// What the rules read from a World (the wiring of referee/rules.h's header comment).
  static RulesObservations Observe(const World& world);
  /// Carries out a rules step's ball placement and robot moves in `world`.
  static void Apply(World& world, const RulesStep& step);

 private:
  RulesConfig config_;
  FieldModel field_;
  core::Rng rng_;
  GameState state_;
  RulesTally tally_;
  std::vector<GoalRecord> goals_;
  std::vector<RulesEvent> last_events_;
  std::vector<RobotMove> last_moves_;
  double wall_s_ = 0.0;
};

/// Makes the agent of one robot. `seed` is that agent's own seed.
using AgentFactory =
    std::function<std::unique_ptr<agent::Agent>(agent::Side side, int unum, uint64_t seed)>;

struct TeamSetup {
  std::string team_name;  ///< what vision reports; the two teams' names must differ
  AgentFactory make_agent;
};

struct GameConfig {
  FieldModel field = Field2011();
  RulesConfig rules = Rules2011();  ///< half_time_s is replaced by half_seconds
  PhysicsProfileKind profile = PhysicsProfileKind::kFast;
  uint64_t seed = 0;
  double half_seconds = 300.0;
  int team_size = 9;
  /// Stop after this much simulated time even without GameOver (0: 2 halves + 60 s of slack).
  double max_simulated_s = 0.0;
  /// Called after every cycle (tests, traces); may not change the game.
  std::function<void(const Simulation& sim, const RulesAdapter& rules)> observer;
};

struct TeamTelemetry {
  int falls = 0;               ///< upright -> fallen transitions seen by the world (DESIGN 6.2)
  double time_fallen_s = 0.0;  ///< robot-seconds fallen
  double possession_s = 0.0;   ///< PlayOn time with this team the last to touch the ball
  /// Falls that began with another robot's torso within kFallContactRadiusM (horizontal): most
  /// likely a collision.
  int falls_near_robot = 0;
  /// Falls that began with the ball within kFallBallRadiusM of the torso (dribbling, kicking).
  int falls_near_ball = 0;
};

inline constexpr double kFallContactRadiusM = 0.5;
inline constexpr double kFallBallRadiusM = 0.5;

struct GameTelemetry {
  std::array<TeamTelemetry, 2> teams{};  ///< left, right
  RulesTally rules;
  std::vector<GoalRecord> goals;
  double physics_s = 0.0;  ///< wall time outside agents and rules: physics step and percepts
  double agents_s = 0.0;   ///< wall time in the agents' Think
  double rules_s = 0.0;    ///< wall time in the rules adapter
  double loop_s = 0.0;     ///< wall time of the whole cycle loop
};

struct GameResult {
  bool aborted = false;  ///< a physics failure ended the game
  std::string error;
  int score_left = 0;
  int score_right = 0;
  double wall_s = 0.0;
  double simulated_s = 0.0;
  double game_time_s = 0.0;
  uint64_t world_hash = 0;  ///< World::StateHash at the end
  uint64_t result_hash = 0; ///< world hash, game-state hash and score combined
  GameTelemetry telemetry;
};

/// Where robot `unum` of `side` starts before any beam: SimSpark's init placement
/// (simspark-2011.md 4.9: (-L/2 + 0.8, W/2 - 0.8), each next player 1.2 m further in -y,
/// mirrored for the right team), facing the opponent goal.
RobotPose InitialPlacement(const FieldModel& field, agent::Side side, int unum);

/// Plays one game. A physics failure ends it as aborted (the result so far is kept); any other
/// error propagates.
GameResult RunGame(const GameConfig& config, const TeamSetup& left, const TeamSetup& right);

}  // namespace referee
