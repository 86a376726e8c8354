#pragma once
// A soccer-playing Nao: world model (agent/world_model) -> behaviour (agent/behavior) -> walker
// (walk engine, get-up), with head control and teammate messages, every 20 ms from the Percept
// alone (no ground truth reaches it in games, DESIGN 3).
//
//   agent::SoccerAgentConfig config;  // team name, behaviour, parameter sets by role
//   config.sets[Index(SetRole::kWalk)] = initial.walk;
//   agent::SoccerAgent player(config, core::DeriveSeed(seed, "agent/left/3"), shared_map);
//   Action a = player.Think(percept);

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "agent/behavior/behavior.h"
#include "agent/behavior/view.h"
#include "agent/percept.h"
#include "agent/set_role_reporter.h"
#include "agent/walk/walk_params.h"
#include "agent/walker.h"
#include "agent/world_model/world_model.h"

namespace agent {

/// Head motion: track the ball with a sweep (so landmarks and lines are seen too), or scan.
struct HeadParams {
  double track_sweep_deg = 45.0;  ///< +- around the ball's bearing while it is fresh
  double scan_deg = 110.0;        ///< +- when the ball is lost
  double period_s = 2.0;          ///< one sweep (UT pans every 2 s)
  double pitch_deg = -20.0;       ///< negative looks down (SimSpark hj2 axis: the robot's right)
  double ball_fresh_s = 1.0;      ///< ball sighting younger than this: track it
  double gain_per_s = 8.0;        ///< velocity = gain * angle error
  double max_yaw_deg = 115.0;     ///< SimSpark's head yaw range is +-120
};

struct SoccerAgentConfig {
  std::string team_name;  ///< own team (vision tells teammates by it; say messages are keyed by it)
  int team_size = 9;
  behavior::BehaviorConfig behavior;
  /// Parameter sets by role (behavior::SetRole order); the rule's roles must be present:
  /// single -> walk; sprint -> goToTarget, sprint; final -> goToTarget, sprint, positioning.
  std::array<std::optional<walk::WalkParams>, behavior::kNumSetRoles> sets;
  HeadParams head;
  WalkerConfig walker;  ///< servo, fall and get-up settings (`walk` is replaced by the sets)
  world_model::WorldModelConfig world_model;
  bool say = true;      ///< share pose and ball with teammates
};

/// The view the behaviour needs from a world model's state.
behavior::BehaviorView ViewFromWorldState(const world_model::WorldState& state);

/// Which set roles a switching rule needs.
std::vector<behavior::SetRole> RequiredSetRoles(behavior::SwitchingRule rule);

class SoccerAgent : public Agent, public SetRoleReporter {
 public:
  /// Throws a usage error if a set the switching rule needs is missing.
  SoccerAgent(SoccerAgentConfig config, uint64_t seed,
              std::shared_ptr<const world_model::FieldMap> map = nullptr);

  Action Think(const Percept& percept) override;
  int SetRoleInUse() const override { return static_cast<int>(set_in_use_); }

  const behavior::Decision& decision() const { return decision_; }
  const Walker& walker() const { return walker_; }
  const world_model::WorldState& world() const { return world_.state(); }

 private:
  const walk::WalkParams& Set(behavior::SetRole role) const;
  /// The torso's motion over the last cycle from the stance foot's kinematics (the foot with the
  /// larger ground force stays put; the torso moved by minus its displacement in the torso
  /// frame). Zero while no foot is loaded or the stance foot changed.
  world_model::Odometry StanceOdometry(const Percept& percept);
  void ControlHead(const Percept& percept, const world_model::WorldState& state, Action& action) const;

  SoccerAgentConfig config_;
  world_model::WorldModel world_;
  behavior::Behavior behavior_;
  Walker walker_;
  behavior::SetRole set_in_use_;
  behavior::Decision decision_;
  int stance_foot_ = -1;  ///< 0 left, 1 right, -1 none
  Eigen::Vector2d stance_position_m_ = Eigen::Vector2d::Zero();  ///< robot frame, torso-fixed
};

}  // namespace agent
