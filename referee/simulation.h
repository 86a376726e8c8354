#pragma once
// The 20 ms cycle: robots with in-process agents (agent::Agent::Think), the world (ODE), the
// perceptors and effectors, and a hook for the rules. Each Cycle() runs SimSpark's order
// (simspark-2011.md 5.5, section 8 item 23; DESIGN 3):
//   1. apply the actions the agents sent in the previous cycle: joint velocities, beams (own-half
//      clamp, then the rules' veto), say broadcasts;
//   2. deliver each agent the percept built at the end of the previous cycle; its reply is kept
//      for step 1 of the next cycle;
//   3. one physics step (World::Step);
//   4. rules (RulesHook::AfterStep, with write access to the world and the game status);
//   5. build the new percepts from the state after the step (vision every third build).
// So an action sent in reply to the percept delivered in cycle k drives the step of cycle k+1
// and first shows in the percept delivered in cycle k+2: the agent acts one cycle late, as in
// SimSpark.
//
// Usage:
//   referee::Simulation sim(config);
//   auto id = sim.AddRobot({"UTAustin", agent::Side::kLeft, 2, pose}, std::make_unique<MyAgent>());
//   sim.SetRules(&rules);   // optional; the rules object must outlive the simulation
//   sim.Run(500);           // or sim.Cycle() in a loop, reading results in between
//   sim.world().Readings(id), sim.status().play_mode, sim.DeliveredPercept(id), ...

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/percept.h"
#include "core/random.h"
#include "referee/field_model.h"
#include "referee/hear.h"
#include "referee/physics_profile.h"
#include "referee/vision.h"
#include "referee/world.h"

namespace referee {

/// What the rules publish to every percept (GS): the play mode and the game clock.
struct GameStatus {
  agent::PlayMode play_mode = agent::PlayMode::kBeforeKickOff;
  double game_time_s = 0.0;
};

/// The rules hook. Another component (the soccer rules and automatic referee) implements it; the
/// simulation calls it once per cycle after the physics step, and before realising each beam.
class RulesHook {
 public:
  virtual ~RulesHook() = default;
  /// Called once per cycle, right after the physics step and before the percepts are built.
  /// The hook owns the game clock when installed: it advances `status.game_time_s` and changes
  /// `status.play_mode` as the rules say; it may move robots and the ball through `world`.
  virtual void AfterStep(World& world, GameStatus& status) = 0;
  /// Whether `robot`'s beam may act now (at step 1 of the cycle, before the physics step).
  /// The default is SimSpark 2011's: only in BeforeKickOff, Goal_Left and Goal_Right.
  virtual bool AllowBeam(const World& world, const GameStatus& status, RobotId robot) const;
};

/// SimSpark 2011's beam play modes: BeforeKickOff, Goal_Left, Goal_Right.
bool BeamAllowedIn(agent::PlayMode mode);

/// A beam in the field frame, as World::Beam takes it.
struct FieldBeam {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;  ///< 0 faces +x
};

/// SimSpark's beam effector geometry (simspark-2011.md 4.8): the team-frame position clamped to
/// the own half (x in [-L/2, 0], y in [-W/2, W/2]), mirrored for the right team (x, y -> -x, -y,
/// angle + 180 deg); beam angle 0 faces the opponent goal. nullopt for non-finite values.
std::optional<FieldBeam> BeamInField(const FieldModel& field, agent::Side side,
                                     const agent::Beam& beam);

/// Who may receive ground truth (DESIGN 3): only single-robot protocols (speed runs, learning
/// tasks) give agents agent::Percept::truth; games never do.
enum class SimulationProtocol { kGame = 0, kSingleRobot = 1 };

struct SimulationConfig {
  FieldModel field = Field2011();
  PhysicsProfileKind profile = PhysicsProfileKind::kFast;
  uint64_t seed = 0;  ///< run seed: vision streams are derived from it per robot
  SimulationProtocol protocol = SimulationProtocol::kGame;
  VisionConfig vision;
  HearConfig hear;
  /// False when the protocol has no ball on the field (speed runs): vision and ground truth then
  /// omit it. The world keeps its ball; the protocol parks it out of the way.
  bool ball_on_field = true;
  GameStatus initial_status;
};

/// A robot to add: team name (what others' vision reports), side, unum, start pose.
struct RobotSetup {
  std::string team;
  agent::Side side = agent::Side::kLeft;
  int unum = 0;
  RobotPose pose;
};

class Simulation {
 public:
  explicit Simulation(const SimulationConfig& config);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Adds a robot and its agent (nullptr: a robot without a mind, whose joint commands stay 0).
  /// Only before the first Cycle(). Draws the robot's calibration offset from its own stream.
  RobotId AddRobot(const RobotSetup& setup, std::unique_ptr<agent::Agent> agent);
  /// Installs the rules hook (non-owning; nullptr removes it). Without one, the play mode stays
  /// as set and the game clock advances 0.02 s a cycle except in BeforeKickOff and GameOver.
  void SetRules(RulesHook* rules);

  /// One 20 ms cycle (see the header comment). Throws core::Error kPhysics on a blow-up.
  void Cycle();
  /// `cycles` cycles.
  void Run(int64_t cycles);

  // --- reading results ------------------------------------------------------------------
  const SimulationConfig& config() const { return config_; }
  const World& world() const { return *world_; }
  /// Write access for protocols and trainer-style commands (move the ball, a robot, ...)
  /// between cycles. Changes show in the percepts built at the end of the next cycle.
  World& mutable_world() { return *world_; }
  /// Cycles completed.
  int64_t cycle() const { return cycle_; }
  const GameStatus& status() const { return status_; }
  /// Trainer-style override of play mode and game clock, between cycles.
  void SetStatus(const GameStatus& status) { status_ = status; }
  int num_robots() const { return static_cast<int>(robots_.size()); }
  const RobotSetup& setup(RobotId robot) const;
  agent::Agent* agent(RobotId robot) const;
  /// The percept built at the end of the last cycle (or the initial one), to be delivered at
  /// the next cycle's step 2.
  const agent::Percept& PendingPercept(RobotId robot) const;
  /// The percept delivered in the last cycle's step 2 (nullopt before the first cycle).
  const std::optional<agent::Percept>& DeliveredPercept(RobotId robot) const;
  /// The agent's reply in the last cycle, to be applied at the next cycle's step 1.
  const std::optional<agent::Action>& PendingAction(RobotId robot) const;
  /// The robot's vision calibration offset (m, world frame).
  const Eigen::Vector3d& CalibrationOffset(RobotId robot) const;
  /// Beams realised and vetoed so far (all robots).
  int64_t beams_realised() const { return beams_realised_; }
  int64_t beams_vetoed() const { return beams_vetoed_; }

 private:
  struct Robot {
    RobotSetup setup;
    RobotId id;
    std::unique_ptr<agent::Agent> agent;
    Eigen::Vector3d calibration_offset_m = Eigen::Vector3d::Zero();
    core::Rng vision_rng{0};
    HearState hear;
    agent::Percept pending_percept;
    std::optional<agent::Percept> delivered_percept;
    std::optional<agent::Action> pending_action;
  };

  const Robot& RobotAt(RobotId robot) const;
  void ApplyActions();
  void DeliverPercepts();
  void BuildPercepts();

  SimulationConfig config_;
  std::unique_ptr<World> world_;
  RulesHook* rules_ = nullptr;
  GameStatus status_;
  std::vector<Robot> robots_;
  VisionScene static_scene_;
  int64_t cycle_ = 0;
  int64_t percept_builds_ = 0;  ///< builds so far; vision on builds 0, 3, 6, ...
  bool started_ = false;
  int64_t beams_realised_ = 0;
  int64_t beams_vetoed_ = 0;
};

}  // namespace referee
