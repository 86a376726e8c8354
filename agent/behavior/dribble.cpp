#include "agent/behavior/dribble.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agent::behavior {

namespace {

Eigen::Vector2d Unit(const Eigen::Vector2d& v, const Eigen::Vector2d& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Eigen::Vector2d(v / n) : fallback;
}

Eigen::Vector2d Polar(double angle_rad, double radius) {
  return {radius * std::cos(angle_rad), radius * std::sin(angle_rad)};
}

}  // namespace

std::string_view DribblePhaseName(DribblePhase phase) {
  switch (phase) {
    case DribblePhase::kApproach: return "approach";
    case DribblePhase::kCircle: return "circle";
    case DribblePhase::kPush: return "push";
  }
  return "?";
}

Eigen::Vector2d DribbleApproachPoint(const Eigen::Vector2d& ball_m, const Eigen::Vector2d& target_m,
                                     double behind_m) {
  const Eigen::Vector2d g = Unit(target_m - ball_m, Eigen::Vector2d::UnitX());
  return ball_m - behind_m * g;
}

double OffLineAngleDeg(const Eigen::Vector2d& self_m, const Eigen::Vector2d& ball_m,
                       const Eigen::Vector2d& target_m) {
  const Eigen::Vector2d g = Unit(target_m - ball_m, Eigen::Vector2d::UnitX());
  const Eigen::Vector2d r = Unit(self_m - ball_m, -g);
  return std::acos(std::clamp(r.dot(-g), -1.0, 1.0)) / kDegToRad;
}

Eigen::Vector2d DribbleTarget(const DribbleParams& params, const BehaviorView& view,
                              const Eigen::Vector2d& ball_m, const Eigen::Vector2d& goal_m,
                              int& dodge_side) {
  const Eigen::Vector2d g = Unit(goal_m - ball_m, Eigen::Vector2d::UnitX());
  const double cos_cone = std::cos(params.block_cone_deg * kDegToRad);
  const double radius = dodge_side != 0 ? params.dodge_exit_radius_m : params.block_radius_m;
  double nearest = std::numeric_limits<double>::infinity();
  int side = 0;
  for (const PlayerView& opponent : view.opponents) {
    if (!opponent.known || opponent.age_s > params.opponent_max_age_s) continue;
    const Eigen::Vector2d to_opponent = opponent.position_m - ball_m;
    const double d = to_opponent.norm();
    if (d > radius || d >= nearest) continue;
    // Entering a dodge needs the opponent ahead of the ball; a dodge in force holds while the
    // opponent stays near (the turned line no longer points at it).
    if (dodge_side == 0 && to_opponent.dot(g) < cos_cone * d) continue;
    nearest = d;
    // The ball's side of the opponent, seen along the dribble line (cross product sign).
    const double cross = g.x() * (-to_opponent.y()) - g.y() * (-to_opponent.x());
    side = cross >= 0.0 ? 1 : -1;
  }
  if (side == 0) {
    dodge_side = 0;
    return goal_m;
  }
  if (dodge_side == 0) dodge_side = side;
  const double angle = std::atan2(g.y(), g.x()) + dodge_side * params.dodge_deg * kDegToRad;
  return ball_m + Polar(angle, (goal_m - ball_m).norm());
}

DribblePlan PlanDribble(const DribbleParams& params, MovementPolicy policy, const Pose& self,
                        const Eigen::Vector2d& ball_m, const Eigen::Vector2d& target_m,
                        DribblePhase previous) {
  DribblePlan plan;
  const Eigen::Vector2d g = Unit(target_m - ball_m, Eigen::Vector2d::UnitX());
  const double dribble_heading = std::atan2(g.y(), g.x());
  const Eigen::Vector2d rel = self.position_m - ball_m;
  const double distance = rel.norm();
  const double off_deg = OffLineAngleDeg(self.position_m, ball_m, target_m);
  const double heading_error_deg = std::abs(Wrap(dribble_heading - self.heading_rad)) / kDegToRad;
  const bool pushing = previous == DribblePhase::kPush;
  const bool push = pushing ? off_deg <= params.push_exit_deg &&
                                  distance <= params.push_exit_distance_m &&
                                  heading_error_deg <= params.push_heading_exit_deg
                            : off_deg <= params.push_enter_deg &&
                                  distance <= params.push_distance_m &&
                                  heading_error_deg <= params.push_heading_deg;
  const bool face_ball =
      policy == MovementPolicy::kTurnToward && distance <= params.face_ball_within_m;
  if (push) {
    plan.phase = DribblePhase::kPush;
    plan.goal.target_m = ball_m + params.push_through_m * g;
    plan.goal.final_heading_rad = dribble_heading;
    plan.goal.through = true;
    if (policy == MovementPolicy::kTurnToward) plan.goal.face_point_m = plan.goal.target_m;
    return plan;
  }
  plan.goal.final_heading_rad = dribble_heading;
  if (face_ball) plan.goal.face_point_m = ball_m;
  const double behind_angle = std::atan2(-g.y(), -g.x());  // direction ball -> approach point
  if (off_deg > params.circle_enter_deg) {
    plan.phase = DribblePhase::kCircle;
    const double own_angle = std::atan2(rel.y(), rel.x());
    const double to_go = Wrap(behind_angle - own_angle);  // signed, shorter way round
    if (distance <= params.circle_radius_m + params.near_ball_m) {
      const double step = std::copysign(std::min(std::abs(to_go), params.circle_step_deg * kDegToRad), to_go);
      plan.goal.target_m = ball_m + Polar(own_angle + step, params.circle_radius_m);
    } else {
      // Far on the wrong side: head for the circle's side point on the shorter side.
      const double side_angle = behind_angle - std::copysign(std::numbers::pi / 2, to_go);
      plan.goal.target_m = ball_m + Polar(side_angle, params.circle_radius_m);
    }
    plan.goal.through = true;  // keep moving round the ball
    return plan;
  }
  plan.phase = DribblePhase::kApproach;
  plan.goal.target_m = DribbleApproachPoint(ball_m, target_m, params.behind_m);
  return plan;
}

}  // namespace agent::behavior
