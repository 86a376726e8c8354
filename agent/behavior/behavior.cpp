#include "agent/behavior/behavior.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agent::behavior {

namespace {

bool IsBeamMode(PlayMode mode) {
  return mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft ||
         mode == PlayMode::kGoalRight;
}

Eigen::Vector2d Unit(const Eigen::Vector2d& v, const Eigen::Vector2d& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Eigen::Vector2d(v / n) : fallback;
}

}  // namespace

std::optional<bool> OwnRestart(PlayMode mode, Side side) {
  const bool left = side == Side::kLeft;
  switch (mode) {
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickInLeft:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kOffsideRight:  // an offside of the right team is the left team's restart
      return left;
    case PlayMode::kKickOffRight:
    case PlayMode::kKickInRight:
    case PlayMode::kCornerKickRight:
    case PlayMode::kGoalKickRight:
    case PlayMode::kFreeKickRight:
    case PlayMode::kOffsideLeft:
      return !left;
    default:
      return std::nullopt;
  }
}

bool OurKickOffNext(const BehaviorView& view) {
  const bool left = view.side == Side::kLeft;
  switch (view.play_mode) {
    case PlayMode::kGoalLeft: return !left;  // the left team scored: the right kicks off
    case PlayMode::kGoalRight: return left;
    default: return (view.game_time_s <= 1e-9) == left;  // first half: left; second: right
  }
}

Eigen::Vector2d AvoidTeammates(const AvoidParams& params, const BehaviorView& view,
                               const Eigen::Vector2d& target_m) {
  const Eigen::Vector2d self = view.self.position_m;
  const Eigen::Vector2d to_target = target_m - self;
  const double target_distance = to_target.norm();
  if (target_distance < 1e-6) return target_m;
  const Eigen::Vector2d dir = to_target / target_distance;
  const double cos_cone = std::cos(params.cone_deg * kDegToRad);
  double nearest = std::numeric_limits<double>::infinity();
  Eigen::Vector2d shifted = target_m;
  for (size_t i = 0; i < view.teammates.size(); ++i) {
    if (static_cast<int>(i) + 1 == view.unum) continue;
    const PlayerView& mate = view.teammates[i];
    if (!mate.known || mate.age_s > params.max_age_s) continue;
    const Eigen::Vector2d to_mate = mate.position_m - self;
    const double d = to_mate.norm();
    if (d < 1e-6 || d > params.radius_m || d > target_distance || d >= nearest) continue;
    if (to_mate.dot(dir) < cos_cone * d) continue;
    nearest = d;
    // Step to the side of the teammate away from it.
    const Eigen::Vector2d left(-dir.y(), dir.x());
    const double side = left.dot(to_mate) > 0 ? -1.0 : 1.0;
    shifted = self + dir * d + left * side * params.sidestep_m;
  }
  return shifted;
}

Behavior::Behavior(BehaviorConfig config) : config_(std::move(config)) {
  set_ = config_.switching == SwitchingRule::kSingle ? SetRole::kWalk : SetRole::kGoToTarget;
}

void Behavior::Finish(const BehaviorView& view, Decision& decision, const MoveGoal& goal_in,
                      bool avoid) {
  MoveGoal goal = goal_in;
  if (avoid) goal.target_m = AvoidTeammates(config_.params.avoid, view, goal.target_m);
  decision.target = GoTo(config_.params.movement, config_.policy, view.self, goal);
  const double ball_distance = view.ball.known ? (view.ball.position_m - view.self.position_m).norm()
                                               : std::numeric_limits<double>::infinity();
  const double bearing = std::atan2(decision.target.y_m, decision.target.x_m) / kDegToRad;
  set_ = ChooseSet(config_.params.switching, config_.switching, set_, ball_distance, bearing);
  decision.set = set_;
}

Decision Behavior::Decide(const BehaviorView& view) {
  Decision decision;
  decision.set = set_;
  if (!IsBeamMode(view.play_mode)) beamed_in_.reset();
  if (view.fallen) {
    decision.stand = true;
    was_on_ball_ = false;
    return decision;
  }
  if (IsBeamMode(view.play_mode)) {
    decision.stand = true;
    was_on_ball_ = false;
    dribble_ = DribblePhase::kApproach;
    if (beamed_in_ != view.play_mode) {
      const Pose pose = KickOffPose(config_.params.field, view.unum, OurKickOffNext(view));
      decision.beam = Beam{pose.position_m.x(), pose.position_m.y(), pose.heading_rad / kDegToRad};
      beamed_in_ = view.play_mode;
    }
    return decision;
  }
  if (view.play_mode == PlayMode::kGameOver) {
    decision.stand = true;
    return decision;
  }
  const BehaviorParams& p = config_.params;
  relocalising_ = relocalising_ ? view.self_confidence < p.relocalised_confidence
                                : view.self_confidence < p.lost_confidence;
  if (relocalising_) {
    decision.stand = true;
    decision.relocalising = true;
    was_on_ball_ = false;
    return decision;
  }
  return Play(view);
}

Decision Behavior::Play(const BehaviorView& view) {
  const BehaviorParams& p = config_.params;
  Decision decision;
  const std::optional<bool> own_restart = OwnRestart(view.play_mode, view.side);
  const bool kick_off = view.play_mode == PlayMode::kKickOffLeft ||
                        view.play_mode == PlayMode::kKickOffRight;
  const bool their_restart = own_restart && !*own_restart;
  const bool ball_fresh = view.ball.known && view.ball.age_s <= p.ball_lost_s;
  const Eigen::Vector2d ball = view.ball.known ? view.ball.position_m : Eigen::Vector2d::Zero();

  const RoleAssignment roles = AssignRoles(p.field, p.roles, view, was_on_ball_, kick_off);
  decision.role = roles.Of(view.unum);
  was_on_ball_ = decision.role == Role::kOnBall;

  if (!ball_fresh && (decision.role == Role::kOnBall || !view.ball.known)) {
    // Look for the ball: turn in place (the head scans too).
    decision.searching = true;
    decision.target = TargetCommand{};
    decision.target.heading_deg = 90.0;
    decision.set = set_;
    return decision;
  }

  const double face_ball = Direction(view.self.position_m, ball);
  if (decision.role == Role::kOnBall && their_restart) {
    // Wait outside the clearing distance, between the ball and the own goal, facing the ball.
    const Eigen::Vector2d away = Unit(p.field.OwnGoal() - ball, -Eigen::Vector2d::UnitX());
    MoveGoal goal;
    goal.target_m = ball + away * p.restart_clearance_m;
    goal.final_heading_rad = Direction(goal.target_m, ball);
    Finish(view, decision, goal, true);
    return decision;
  }
  if (decision.role == Role::kOnBall) {
    const Eigen::Vector2d target =
        DribbleTarget(p.dribble, view, ball, Eigen::Vector2d(p.field.half_length_m + 0.3, 0.0),
                      dodge_side_);
    const DribblePlan plan =
        PlanDribble(p.dribble, config_.policy, view.self, ball, target, dribble_);
    dribble_ = plan.phase;
    decision.dribble = plan.phase;
    Finish(view, decision, plan.goal, plan.phase == DribblePhase::kApproach &&
                                          (ball - view.self.position_m).norm() > 1.0);
    return decision;
  }
  dribble_ = DribblePhase::kApproach;
  dodge_side_ = 0;
  if (decision.role == Role::kGoalie) {
    MoveGoal goal;
    goal.target_m = GoalieSpot(p.field, ball);
    goal.final_heading_rad = face_ball;
    Finish(view, decision, goal, false);
    return decision;
  }
  MoveGoal goal;
  goal.target_m = RoleSpot(p.field, decision.role, ball, kick_off);
  if (their_restart) {
    // Stay out of the clearing radius (and out of their penalty area at their goal kick).
    const Eigen::Vector2d from_ball = goal.target_m - ball;
    if (from_ball.norm() < p.restart_clearance_m)
      goal.target_m = ball + Unit(from_ball, -Eigen::Vector2d::UnitX()) * p.restart_clearance_m;
    const bool goal_kick = view.play_mode == PlayMode::kGoalKickLeft ||
                           view.play_mode == PlayMode::kGoalKickRight;
    if (goal_kick && std::abs(goal.target_m.y()) < p.field.penalty_half_width_m + 0.5)
      goal.target_m.x() = std::min(goal.target_m.x(),
                                   p.field.half_length_m - p.field.penalty_depth_m - 0.5);
  }
  if ((goal.target_m - view.self.position_m).norm() <= p.spot_face_ball_m) {
    goal.final_heading_rad = face_ball;
    goal.face_point_m = ball;
  }
  Finish(view, decision, goal, true);
  return decision;
}

}  // namespace agent::behavior
