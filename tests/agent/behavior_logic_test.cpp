// The soccer behaviour on synthetic world states: role assignment, formation, the dribble
// approach, the movement policies' walker commands and Final's set switching.

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "agent/behavior/behavior.h"

using namespace agent::behavior;

namespace {

constexpr double kPi = std::numbers::pi;

BehaviorView PlayOnView(int unum, Eigen::Vector2d self, double heading_rad, Eigen::Vector2d ball) {
  BehaviorView v;
  v.play_mode = agent::PlayMode::kPlayOn;
  v.game_time_s = 10.0;
  v.unum = unum;
  v.self.position_m = self;
  v.self.heading_rad = heading_rad;
  v.ball.known = true;
  v.ball.age_s = 0.0;
  v.ball.position_m = ball;
  return v;
}

void SetMate(BehaviorView& v, int unum, Eigen::Vector2d p, bool fallen = false) {
  PlayerView& m = v.teammates[static_cast<size_t>(unum - 1)];
  m.known = true;
  m.age_s = 0.1;
  m.position_m = p;
  m.fallen = fallen;
}

}  // namespace

TEST_CASE("roles: the closest to the ball goes to it, unum 1 stays goalie", "[behavior]") {
  const FieldGeometry field;
  const RoleParams params;
  BehaviorView v = PlayOnView(5, {2.0, 0.0}, 0.0, {0.0, 0.0});
  for (int u = 1; u <= 9; ++u)
    if (u != 5) SetMate(v, u, {-3.0 - 0.3 * u, 0.5 * u - 2.0});
  SetMate(v, 1, {-10.0, 0.0});
  SetMate(v, 3, {0.5, 0.3});  // closer than the agent itself
  RoleAssignment roles = AssignRoles(field, params, v, false, false);
  CHECK(roles.on_ball_unum == 3);
  CHECK(roles.Of(3) == Role::kOnBall);
  CHECK(roles.Of(1) == Role::kGoalie);
  CHECK(roles.Of(5) != Role::kOnBall);
  // Every supporter role is taken at most once.
  std::array<int, kNumRoles> count{};
  for (int u = 1; u <= 9; ++u) ++count[static_cast<size_t>(roles.Of(u))];
  for (Role r : kSupportPriority) CHECK(count[static_cast<size_t>(r)] <= 1);
  CHECK(count[static_cast<size_t>(Role::kSupporter)] == 1);

  // Hysteresis: the current on-ball player keeps the ball against a slightly closer teammate.
  SetMate(v, 3, {1.8, 0.0});
  CHECK(AssignRoles(field, params, v, /*was_on_ball=*/true, false).on_ball_unum == 5);
  CHECK(AssignRoles(field, params, v, /*was_on_ball=*/false, false).on_ball_unum == 3);
  // A teammate heard fallen does not take the ball.
  SetMate(v, 3, {0.5, 0.3}, /*fallen=*/true);
  CHECK(AssignRoles(field, params, v, false, false).on_ball_unum == 5);
}

TEST_CASE("roles: the goalie takes the ball only near its own penalty area", "[behavior]") {
  const FieldGeometry field;
  const RoleParams params;
  BehaviorView v = PlayOnView(1, {-10.0, 0.0}, 0.0, {-9.5, 0.5});
  SetMate(v, 2, {-7.0, 0.0});
  CHECK(AssignRoles(field, params, v, false, false).on_ball_unum == 1);
  v.ball.position_m = {-5.0, 0.0};
  v.self.position_m = {-5.5, 0.0};  // closest, but the ball is far from its area
  CHECK(AssignRoles(field, params, v, false, false).on_ball_unum == 2);
}

TEST_CASE("formation: kick-off beams in the own half, the kicker at the ball for the own kick-off",
          "[behavior]") {
  const FieldGeometry field;
  for (int u = 1; u <= 9; ++u) {
    for (bool ours : {false, true}) {
      const Pose p = KickOffPose(field, u, ours);
      CAPTURE(u, ours);
      CHECK(p.position_m.x() <= 0.0);
      CHECK(std::abs(p.position_m.y()) < field.half_width_m);
      if (!(u == 2 && ours)) CHECK(p.position_m.norm() > field.free_kick_distance_m);
    }
  }
  CHECK(KickOffPose(field, 2, true).position_m.norm() < 0.5);
  // Supporter spots: on the field, out of the own penalty area, in the own half at kick-offs.
  for (Role r : kSupportPriority) {
    for (const Eigen::Vector2d& ball : {Eigen::Vector2d(-9.0, 2.5), Eigen::Vector2d(9.5, -6.0),
                                       Eigen::Vector2d(0.0, 0.0)}) {
      const Eigen::Vector2d s = RoleSpot(field, r, ball, false);
      CAPTURE(RoleName(r), ball);
      CHECK(std::abs(s.x()) <= field.half_length_m);
      CHECK(std::abs(s.y()) <= field.half_width_m);
      CHECK_FALSE(field.InOwnPenaltyArea(s));
      CHECK(RoleSpot(field, r, ball, true).x() < 0.0);
    }
  }
  // The goalie stays between the ball and the goal centre, inside the posts.
  const Eigen::Vector2d g = GoalieSpot(field, {-6.0, 4.0});
  CHECK(g.x() > -field.half_length_m);
  CHECK(g.y() > 0.0);
  CHECK(g.y() < field.goal_half_width_m);
}

TEST_CASE("dribble: the approach point lies behind the ball on the goal-ball line", "[behavior]") {
  const Eigen::Vector2d goal(10.5, 0.0);
  const Eigen::Vector2d ball(4.0, 3.0);
  const Eigen::Vector2d p = DribbleApproachPoint(ball, goal, 0.25);
  CHECK((p - ball).norm() == Approx(0.25));
  // Collinear: goal, ball and approach point, the ball between the other two.
  const Eigen::Vector2d a = (goal - ball).normalized(), b = (ball - p).normalized();
  CHECK(a.dot(b) == Approx(1.0).margin(1e-12));
  CHECK(OffLineAngleDeg(p, ball, goal) == Approx(0.0).margin(1e-6));
  CHECK(OffLineAngleDeg(ball + 0.5 * a, ball, goal) == Approx(180.0).margin(1e-6));
}

TEST_CASE("dribble: from the wrong side the agent circles round the ball, never through it",
          "[behavior]") {
  const DribbleParams params;
  const Eigen::Vector2d goal(10.5, 0.0), ball(0.0, 0.0);
  // Between the ball and the goal, facing the ball.
  Pose self{{0.6, 0.1}, kPi};
  for (MovementPolicy policy : {MovementPolicy::kTurnToward, MovementPolicy::kHolonomic}) {
    CAPTURE(MovementPolicyName(policy));
    Pose s = self;
    DribblePhase phase = DribblePhase::kApproach;
    // Follow the waypoints kinematically: the path stays off the ball until behind it.
    for (int i = 0; i < 40; ++i) {
      const DribblePlan plan = PlanDribble(params, policy, s, ball, goal, phase);
      phase = plan.phase;
      if (phase == DribblePhase::kPush) break;
      const Eigen::Vector2d step = plan.goal.target_m - s.position_m;
      s.position_m += step.normalized() * std::min(0.1, step.norm());
      if (plan.goal.face_point_m) s.heading_rad = Direction(s.position_m, *plan.goal.face_point_m);
      else if (plan.goal.final_heading_rad) s.heading_rad = *plan.goal.final_heading_rad;
      CHECK((s.position_m - ball).norm() > 0.2);
      if (i == 0) {
        CHECK(plan.phase == DribblePhase::kCircle);
        if (policy == MovementPolicy::kTurnToward) {
          REQUIRE(plan.goal.face_point_m);
          CHECK((*plan.goal.face_point_m - ball).norm() < 1e-9);  // circles facing the ball
        }
      }
    }
    CHECK(phase == DribblePhase::kPush);
    CHECK(s.position_m.x() < ball.x());  // ended up behind the ball
  }
}

TEST_CASE("dribble: aligned behind the ball, walk through it toward the goal", "[behavior]") {
  const DribbleParams params;
  const Eigen::Vector2d goal(10.5, 0.0), ball(2.0, 0.0);
  const Pose self{{1.75, 0.02}, 0.05};
  const DribblePlan plan =
      PlanDribble(params, MovementPolicy::kTurnToward, self, ball, goal, DribblePhase::kApproach);
  CHECK(plan.phase == DribblePhase::kPush);
  CHECK(plan.goal.through);
  CHECK(plan.goal.target_m.x() > ball.x() + 0.3);
  // Far behind: go to the approach point first.
  const DribblePlan far = PlanDribble(params, MovementPolicy::kTurnToward, Pose{{-2.0, 0.3}, 0.0},
                                      ball, goal, DribblePhase::kApproach);
  CHECK(far.phase == DribblePhase::kApproach);
  CHECK((far.goal.target_m - DribbleApproachPoint(ball, goal, params.behind_m)).norm() < 1e-9);
}

TEST_CASE("dribble: an opponent close beyond the ball turns the dribble line away from it",
          "[behavior]") {
  const DribbleParams params;
  const Eigen::Vector2d goal(10.5, 0.0), ball(2.0, 0.0);
  BehaviorView view = PlayOnView(2, {1.8, 0.0}, 0.0, ball);
  auto angle_of = [&](const Eigen::Vector2d& target) {
    return std::atan2(target.y() - ball.y(), target.x() - ball.x()) * 180.0 / kPi;
  };
  // Nobody in the way: straight at the goal.
  int dodge = 0;
  CHECK((DribbleTarget(params, view, ball, goal, dodge) - goal).norm() < 1e-9);
  CHECK(dodge == 0);
  // An opponent 0.4 m beyond the ball, slightly to the right of the line: go left of it.
  PlayerView& opponent = view.opponents[3];
  opponent.known = true;
  opponent.age_s = 0.1;
  opponent.position_m = {2.4, -0.05};
  const Eigen::Vector2d left = DribbleTarget(params, view, ball, goal, dodge);
  CHECK(dodge == 1);
  CHECK(angle_of(left) == Approx(params.dodge_deg).margin(1e-9));
  // The side holds while the opponent stays near, even as it crosses the line (hysteresis).
  opponent.position_m = {2.3, 0.1};
  CHECK(angle_of(DribbleTarget(params, view, ball, goal, dodge)) ==
        Approx(params.dodge_deg).margin(1e-9));
  // Once it is away, the dodge ends; an opponent behind the ball never starts one.
  opponent.position_m = {4.0, 0.0};
  CHECK((DribbleTarget(params, view, ball, goal, dodge) - goal).norm() < 1e-9);
  CHECK(dodge == 0);
  opponent.position_m = {1.6, 0.05};
  CHECK((DribbleTarget(params, view, ball, goal, dodge) - goal).norm() < 1e-9);
  // A stale estimate does not count.
  opponent.position_m = {2.4, 0.05};
  opponent.age_s = 5.0;
  CHECK((DribbleTarget(params, view, ball, goal, dodge) - goal).norm() < 1e-9);
  opponent.age_s = 0.1;
  CHECK(DribbleTarget(params, view, ball, goal, dodge).y() < 0.0);  // ball left of it: go right
  CHECK(dodge == -1);
}

TEST_CASE("movement: turn-toward turns toward the target until 1 m, holonomic keeps its heading",
          "[behavior]") {
  MovementParams params;
  params.max_heading_error_deg = 180.0;  // unclamped: the policies' own headings
  const Pose self{{0.0, 0.0}, 0.0};
  MoveGoal goal;
  goal.target_m = {0.0, 3.0};  // 90 deg to the left, 3 m away
  goal.final_heading_rad = -kPi / 2;
  const auto turn = GoTo(params, MovementPolicy::kTurnToward, self, goal);
  REQUIRE(turn.heading_deg);
  CHECK(*turn.heading_deg == Approx(90.0));
  CHECK(turn.x_m == Approx(0.0).margin(1e-12));
  CHECK(turn.y_m == Approx(3.0));
  // Holonomic: walks there sideways and turns only toward the wanted final orientation.
  const auto holo = GoTo(params, MovementPolicy::kHolonomic, self, goal);
  REQUIRE(holo.heading_deg);
  CHECK(*holo.heading_deg == Approx(-90.0));
  goal.final_heading_rad.reset();
  CHECK_FALSE(GoTo(params, MovementPolicy::kHolonomic, self, goal).heading_deg);
  // Within 1 m: turn-toward walks straight (no turn) ...
  goal.target_m = {0.3, 0.6};
  goal.final_heading_rad = kPi;
  CHECK_FALSE(GoTo(params, MovementPolicy::kTurnToward, self, goal).heading_deg);
  // ... and turns to the wanted orientation once there.
  goal.target_m = {0.05, 0.05};
  const auto there = GoTo(params, MovementPolicy::kTurnToward, self, goal);
  REQUIRE(there.heading_deg);
  CHECK(std::abs(*there.heading_deg) == Approx(180.0));
  // By default the heading error handed to the walker is clamped (fast sets topple otherwise).
  goal.target_m = {0.0, 3.0};
  const auto clamped = GoTo(MovementParams{}, MovementPolicy::kTurnToward, self, goal);
  REQUIRE(clamped.heading_deg);
  CHECK(*clamped.heading_deg == Approx(MovementParams{}.max_heading_error_deg));
  // The target is given in the robot frame.
  const auto rotated = GoTo(params, MovementPolicy::kHolonomic, Pose{{1.0, 1.0}, kPi / 2},
                            MoveGoal{{1.0, 3.0}, std::nullopt, std::nullopt, false});
  CHECK(rotated.x_m == Approx(2.0));
  CHECK(rotated.y_m == Approx(0.0).margin(1e-12));
}

TEST_CASE("set switching: Final's positioning near the ball, sprint within 15 deg, hysteresis",
          "[behavior]") {
  const SwitchingParams p;
  using R = SetRole;
  CHECK(ChooseSet(p, SwitchingRule::kSingle, R::kWalk, 0.1, 0.0) == R::kWalk);
  CHECK(ChooseSet(p, SwitchingRule::kFinal, R::kGoToTarget, 0.7, 0.0) == R::kPositioning);
  CHECK(ChooseSet(p, SwitchingRule::kFinal, R::kGoToTarget, 0.85, 0.0) == R::kSprint);
  CHECK(ChooseSet(p, SwitchingRule::kFinal, R::kPositioning, 0.85, 0.0) == R::kPositioning);
  CHECK(ChooseSet(p, SwitchingRule::kFinal, R::kPositioning, 1.0, 40.0) == R::kGoToTarget);
  CHECK(ChooseSet(p, SwitchingRule::kFinal, R::kGoToTarget, 5.0, 14.0) == R::kSprint);
  CHECK(ChooseSet(p, SwitchingRule::kFinal, R::kGoToTarget, 5.0, -17.0) == R::kGoToTarget);
  CHECK(ChooseSet(p, SwitchingRule::kFinal, R::kSprint, 5.0, -17.0) == R::kSprint);
  CHECK(ChooseSet(p, SwitchingRule::kFinal, R::kSprint, 5.0, 21.0) == R::kGoToTarget);
  // The Sprint agent has no positioning set.
  CHECK(ChooseSet(p, SwitchingRule::kSprint, R::kGoToTarget, 0.3, 5.0) == R::kSprint);
}

TEST_CASE("behaviour: beam once per beam mode, to the own half, stand while fallen", "[behavior]") {
  Behavior b(BehaviorConfig{});
  BehaviorView v = PlayOnView(4, {-9.0, 5.0}, 0.0, {0.0, 0.0});
  v.play_mode = agent::PlayMode::kBeforeKickOff;
  v.game_time_s = 0.0;
  const Decision first = b.Decide(v);
  REQUIRE(first.beam);
  CHECK(first.beam->x_m < 0.0);
  CHECK(first.stand);
  CHECK_FALSE(b.Decide(v).beam);  // once
  v.play_mode = agent::PlayMode::kKickOffLeft;
  CHECK_FALSE(b.Decide(v).beam);
  v.play_mode = agent::PlayMode::kGoalRight;  // the right team scored: we kick off
  const Decision after_goal = b.Decide(v);
  REQUIRE(after_goal.beam);
  CHECK(OurKickOffNext(v));
  v.fallen = true;
  v.play_mode = agent::PlayMode::kPlayOn;
  CHECK(b.Decide(v).stand);
}

TEST_CASE("behaviour: at the opponents' restart the on-ball player keeps its distance",
          "[behavior]") {
  Behavior b(BehaviorConfig{});
  BehaviorView v = PlayOnView(3, {1.0, 0.0}, kPi, {0.0, 0.0});
  v.play_mode = agent::PlayMode::kKickInRight;  // we are left: their kick-in
  const Decision d = b.Decide(v);
  CHECK(d.role == Role::kOnBall);
  CHECK_FALSE(d.dribble);
  // The walk target (robot frame, facing -x) is 1.6 m from the ball toward the own goal.
  const Eigen::Vector2d target_team(v.self.position_m.x() - d.target.x_m,
                                    v.self.position_m.y() - d.target.y_m);
  CHECK((target_team - v.ball.position_m).norm() == Approx(1.6).margin(1e-6));
  v.play_mode = agent::PlayMode::kKickInLeft;  // our kick-in: go and play it
  CHECK(b.Decide(v).dribble);
}

TEST_CASE("avoidance: a teammate in the way shifts the target sideways", "[behavior]") {
  const AvoidParams params;
  BehaviorView v = PlayOnView(4, {0.0, 0.0}, 0.0, {5.0, 0.0});
  const Eigen::Vector2d target(3.0, 0.0);
  CHECK((AvoidTeammates(params, v, target) - target).norm() < 1e-12);
  SetMate(v, 6, {0.5, 0.05});
  const Eigen::Vector2d shifted = AvoidTeammates(params, v, target);
  CHECK(std::abs(shifted.y()) >= 0.5);
  CHECK(shifted.y() < 0.0);  // away from the teammate, who is slightly to the left
}
