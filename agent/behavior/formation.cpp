#include "agent/behavior/formation.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace agent::behavior {

std::string_view RoleName(Role role) {
  switch (role) {
    case Role::kGoalie: return "goalie";
    case Role::kOnBall: return "on-ball";
    case Role::kSupporter: return "supporter";
    case Role::kMidLeft: return "mid-left";
    case Role::kMidRight: return "mid-right";
    case Role::kBackLeft: return "back-left";
    case Role::kBackRight: return "back-right";
    case Role::kForwardLeft: return "forward-left";
    case Role::kForwardRight: return "forward-right";
    case Role::kWingLeft: return "wing-left";
    case Role::kWingRight: return "wing-right";
  }
  return "?";
}

Pose KickOffPose(const FieldGeometry& field, int unum, bool our_kick_off) {
  // Team frame, facing the opponent goal. Unum 1 guards the goal; 2 takes the kick-off.
  struct Spot {
    double x, y;
  };
  static constexpr std::array<Spot, kMaxTeamSize> kSpots = {{
      {-10.0, 0.0},  // 1 goalie (replaced below by the goal-line spot)
      {-1.6, 0.0},   // 2 kicker (moved to the ball for the own kick-off)
      {-2.5, 1.8},   // 3
      {-2.5, -1.8},  // 4
      {-5.0, 3.5},   // 5
      {-5.0, -3.5},  // 6
      {-6.5, 1.2},   // 7
      {-6.5, -1.2},  // 8
      {-1.5, 4.5},   // 9
      {-1.5, -4.5},  // 10
      {-4.0, 0.0},   // 11
  }};
  Pose pose;
  const int index = std::clamp(unum, 1, kMaxTeamSize) - 1;
  pose.position_m = {kSpots[index].x, kSpots[index].y};
  if (unum == 1) pose.position_m = {-field.half_length_m + 0.5, 0.0};
  if (unum == 2 && our_kick_off) pose.position_m = {-0.3, 0.0};
  return pose;
}

Eigen::Vector2d RoleSpot(const FieldGeometry& field, Role role, const Eigen::Vector2d& ball_m,
                         bool own_half_only) {
  // Offsets from the ball: UT's 30 x 20 spots scaled by 0.7 (the 21 x 14 field), the backs'
  // depth shortened so they are not parked on the penalty line.
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  switch (role) {
    case Role::kSupporter: offset = {-1.5, 0.0}; break;
    case Role::kMidLeft: offset = {-1.0, 1.8}; break;
    case Role::kMidRight: offset = {-1.0, -1.8}; break;
    case Role::kBackLeft: offset = {-6.0, 2.2}; break;
    case Role::kBackRight: offset = {-6.0, -2.2}; break;
    case Role::kForwardLeft: offset = {3.5, 2.2}; break;
    case Role::kForwardRight: offset = {3.5, -2.2}; break;
    case Role::kWingLeft: offset = {0.0, 5.0}; break;
    case Role::kWingRight: offset = {0.0, -5.0}; break;
    case Role::kGoalie:
    case Role::kOnBall: return ball_m;
  }
  Eigen::Vector2d spot = ball_m + offset;
  const double max_x = field.half_length_m - field.spot_margin_m;
  const double max_y = field.half_width_m - field.spot_margin_m;
  spot.x() = std::clamp(spot.x(), -max_x, own_half_only ? -0.3 : max_x);
  spot.y() = std::clamp(spot.y(), -max_y, max_y);
  // Field players keep out of the own penalty area (illegal defence).
  const double area_front = -field.half_length_m + field.penalty_depth_m + 0.4;
  if (field.InOwnPenaltyArea(spot, 0.4)) spot.x() = area_front;
  return spot;
}

Eigen::Vector2d GoalieSpot(const FieldGeometry& field, const Eigen::Vector2d& ball_m,
                           double depth_m) {
  const Eigen::Vector2d goal = field.OwnGoal();
  Eigen::Vector2d to_ball = ball_m - goal;
  if (to_ball.x() < 0.1) to_ball.x() = 0.1;  // ball behind the goal line: stay in front
  const double y = std::clamp(to_ball.y() / to_ball.x() * depth_m, -field.goal_half_width_m + 0.2,
                              field.goal_half_width_m - 0.2);
  return {goal.x() + depth_m, y};
}

}  // namespace agent::behavior
