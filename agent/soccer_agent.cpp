#include "agent/soccer_agent.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agent/kinematics/body_model.h"
#include "agent/nao_model.h"
#include "core/error.h"

namespace agent {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

size_t RoleIndex(behavior::SetRole role) { return static_cast<size_t>(role); }

WalkerConfig WithWalk(WalkerConfig config, const walk::WalkParams& walk) {
  config.walk = walk;
  return config;
}

}  // namespace

behavior::BehaviorView ViewFromWorldState(const world_model::WorldState& s) {
  behavior::BehaviorView v;
  v.time_s = s.time_s;
  v.game_time_s = s.game_time_s;
  v.play_mode = s.play_mode;
  v.side = s.side;
  v.unum = s.unum;
  v.fallen = s.fallen;
  v.self.position_m = s.self.pose.position();
  v.self.heading_rad = s.self.pose.heading_rad;
  v.self_confidence = s.self.confidence;
  v.ball.known = s.ball.known;
  v.ball.position_m = s.ball.position_m;
  v.ball.velocity_m_s = s.ball.velocity_m_s;
  v.ball.age_s = s.ball.age_s;
  const size_t n = std::min(v.teammates.size(), s.teammates.size());
  for (size_t i = 0; i < n; ++i) {
    v.teammates[i] = {s.teammates[i].known, s.teammates[i].position_m, s.teammates[i].age_s,
                      s.teammates[i].fallen};
    v.opponents[i] = {s.opponents[i].known, s.opponents[i].position_m, s.opponents[i].age_s,
                      s.opponents[i].fallen};
  }
  return v;
}

std::vector<behavior::SetRole> RequiredSetRoles(behavior::SwitchingRule rule) {
  using behavior::SetRole;
  switch (rule) {
    case behavior::SwitchingRule::kSingle: return {SetRole::kWalk};
    case behavior::SwitchingRule::kSprint: return {SetRole::kGoToTarget, SetRole::kSprint};
    case behavior::SwitchingRule::kFinal:
      return {SetRole::kGoToTarget, SetRole::kSprint, SetRole::kPositioning};
  }
  return {};
}

SoccerAgent::SoccerAgent(SoccerAgentConfig config, uint64_t seed,
                         std::shared_ptr<const world_model::FieldMap> map)
    : config_([&] {
        for (const auto role : RequiredSetRoles(config.behavior.switching)) {
          if (!config.sets[RoleIndex(role)]) {
            throw core::UsageError("switching rule `{}` needs a `{}` parameter set, which is missing",
                                   behavior::SwitchingRuleName(config.behavior.switching),
                                   behavior::SetRoleName(role));
          }
        }
        config.behavior.params.roles.team_size = config.team_size;
        config.world_model.team_name = config.team_name;
        return std::move(config);
      }()),
      world_(config_.world_model, core::DeriveSeed(seed, "world-model"), std::move(map)),
      behavior_(config_.behavior),
      walker_(WithWalk(config_.walker,
                       *config_.sets[RoleIndex(RequiredSetRoles(config_.behavior.switching).front())])),
      set_in_use_(RequiredSetRoles(config_.behavior.switching).front()) {}

const walk::WalkParams& SoccerAgent::Set(behavior::SetRole role) const {
  const auto& set = config_.sets[RoleIndex(role)];
  return set ? *set : walker_.config().walk;
}

world_model::Odometry SoccerAgent::StanceOdometry(const Percept& percept) {
  const double left = percept.left_foot ? percept.left_foot->force_n.z() : 0.0;
  const double right = percept.right_foot ? percept.right_foot->force_n.z() : 0.0;
  const WalkerMode mode = walker_.status().mode;
  if ((left <= 1.0 && right <= 1.0) ||
      (mode != WalkerMode::kWalking && mode != WalkerMode::kStanding)) {
    stance_foot_ = -1;
    return {};
  }
  const int foot = left >= right ? 0 : 1;
  JointArray<double> rad{};
  for (int j = 0; j < kNumJoints; ++j) rad[j] = percept.joint_deg[j] * kDegToRad;
  const kinematics::BodyMotions motions = kinematics::ForwardBodies(rad);
  const Body body = foot == 0 ? Body::kLFoot : Body::kRFoot;
  const Eigen::Vector3d centre = motions[static_cast<size_t>(body)] * Spec(body).centre_m;
  const Eigen::Vector2d position = ConstructionToRobot(centre).head<2>();
  world_model::Odometry odometry;
  // A walking torso moves well under 5 cm a cycle; more means the stance guess was wrong.
  constexpr double kMaxStepM = 0.05;
  if (foot == stance_foot_ && (stance_position_m_ - position).norm() < kMaxStepM) {
    const Eigen::Vector2d moved = stance_position_m_ - position;
    odometry.forward_m = moved.x();
    odometry.left_m = moved.y();
  }
  stance_foot_ = foot;
  stance_position_m_ = position;
  return odometry;
}

void SoccerAgent::ControlHead(const Percept& percept, const world_model::WorldState& state,
                              Action& action) const {
  const HeadParams& h = config_.head;
  const double sweep = std::sin(2.0 * std::numbers::pi * percept.time_s / h.period_s);
  double yaw_deg = h.scan_deg * sweep;
  if (state.ball.known && state.ball.age_s <= h.ball_fresh_s && !state.fallen) {
    // The ball's bearing in the torso frame (level frame ~ torso frame in yaw).
    const Eigen::Vector2d rel = state.ball.relative_m;
    const double bearing = std::atan2(rel.y(), rel.x()) / kDegToRad;
    yaw_deg = bearing + h.track_sweep_deg * sweep;
  }
  yaw_deg = std::clamp(yaw_deg, -h.max_yaw_deg, h.max_yaw_deg);
  auto command = [&](Joint joint, double target_deg) {
    const double error_rad = (target_deg - percept.joint_deg[Index(joint)]) * kDegToRad;
    action.joint_velocity_rad_s[Index(joint)] =
        std::clamp(h.gain_per_s * error_rad, -kMaxJointSpeedRadS, kMaxJointSpeedRadS);
  };
  command(Joint::kHeadYaw, yaw_deg);
  command(Joint::kHeadPitch, h.pitch_deg);
}

Action SoccerAgent::Think(const Percept& percept) {
  const world_model::WorldState& state = world_.Update(percept, StanceOdometry(percept));
  behavior::BehaviorView view = ViewFromWorldState(state);
  // Lying or getting up is the walker's business: its state, not the world model's flag.
  const WalkerMode walker_mode = walker_.status().mode;
  view.fallen = walker_mode == WalkerMode::kFallen || walker_mode == WalkerMode::kGettingUp ||
                walker_mode == WalkerMode::kSettling;
  decision_ = behavior_.Decide(view);
  if (decision_.set != set_in_use_ && config_.sets[RoleIndex(decision_.set)]) {
    walker_.SetParams(*config_.sets[RoleIndex(decision_.set)]);
    set_in_use_ = decision_.set;
  }
  if (decision_.stand) {
    // From a walk: step in place (the engine slows the step down) and let the walker stand
    // after its cool-down; an abrupt switch to the stand posture topples fast sets.
    if (walker_mode == WalkerMode::kWalking && !decision_.beam) {
      walker_.SetCommand(WalkCommand{});
    } else {
      walker_.Stand();
    }
  } else {
    walker_.SetTarget(decision_.target);
  }
  Action action = walker_.Think(percept);
  const bool getting_up = walker_.status().mode == WalkerMode::kFallen ||
                          walker_.status().mode == WalkerMode::kGettingUp ||
                          walker_.status().mode == WalkerMode::kSettling;
  if (!getting_up) ControlHead(percept, state, action);
  if (decision_.beam) {
    action.beam = decision_.beam;
    world_.NoteBeam(*decision_.beam);
  }
  if (config_.say && world_model::IsSayTurn(state.time_s, state.unum, config_.team_size)) {
    action.say = world_.SayText();
  }
  return action;
}

}  // namespace agent
