// The 2011 rules and automatic referee driven by scripted robots and ball (no ODE): each test
// states what SimSpark 0.6.5 (with the 2011 trunk fixes) did, as in simspark-2011.md section 4.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/random.h"
#include "referee/field_model.h"
#include "referee/rules.h"
#include "referee/rules_config.h"

namespace {

using agent::PlayMode;
using agent::Side;
using referee::EventKind;
using referee::MoveReason;
using referee::Offence;
using referee::PlayerId;

constexpr Side kL = Side::kLeft;
constexpr Side kR = Side::kRight;

/// A scripted world: robots and ball are wherever the test puts them; the rules' ball
/// placements and robot moves are carried out exactly.
struct Script {
  referee::RulesConfig config = referee::Rules2011();
  referee::FieldModel field = referee::Field2011();
  referee::GameState state = referee::InitialGameState(field);
  core::Rng rng{core::DeriveSeed(2011, "referee")};
  std::vector<referee::RobotObservation> robots;
  Eigen::Vector3d ball = Eigen::Vector3d(0, 0, 0.042);
  Eigen::Vector3d ball_velocity = Eigen::Vector3d::Zero();
  std::vector<PlayerId> touchers;  // for the next step only
  std::vector<std::pair<PlayerId, PlayerId>> contacts;  // persist until changed
  referee::RulesStep last;
  std::vector<referee::RulesEvent> events;
  std::vector<referee::RobotMove> moves;

  void Add(Side side, int unum, double x, double y, double z = 0.35) {
    referee::RobotObservation r;
    r.player = PlayerId{side, unum};
    r.torso_m = Eigen::Vector3d(x, y, z);
    robots.push_back(r);
  }
  referee::RobotObservation& Robot(Side side, int unum) {
    for (auto& r : robots)
      if (r.player == PlayerId{side, unum}) return r;
    FAIL("no robot " << unum);
    return robots.front();
  }
  Eigen::Vector3d& Torso(Side side, int unum) { return Robot(side, unum).torso_m; }

  const referee::RulesStep& Step() {
    referee::RulesObservations obs;
    obs.ball_m = ball;
    obs.ball_velocity_m_s = ball_velocity;
    obs.robots = robots;
    for (auto& r : obs.robots) r.bounds_m = referee::BoundsAround(r.torso_m);
    obs.ball_touchers = touchers;
    obs.robot_contacts = contacts;
    touchers.clear();
    last = referee::StepRules(config, field, state, obs, rng);
    state = last.next;
    if (last.ball_m) {
      ball = *last.ball_m;
      ball_velocity.setZero();
    }
    for (const auto& m : last.moves) Torso(m.player.side, m.player.unum) = m.torso_m;
    events.insert(events.end(), last.events.begin(), last.events.end());
    moves.insert(moves.end(), last.moves.begin(), last.moves.end());
    return last;
  }
  void Run(int cycles) {
    for (int i = 0; i < cycles; ++i) Step();
  }
  /// Steps until the play mode is `mode` (at most `limit` cycles); returns the cycles taken.
  int RunUntil(PlayMode mode, int limit = 40000) {
    for (int i = 1; i <= limit; ++i) {
      Step();
      if (state.play_mode == mode) return i;
    }
    FAIL("play mode " << agent::PlayModeName(mode) << " not reached");
    return -1;
  }
  void Touch(Side side, int unum) { touchers.push_back(PlayerId{side, unum}); }
  /// Puts the game into PlayOn in the first half with `toucher` as the last toucher.
  void PlayOn(PlayerId toucher = PlayerId{kL, 9}) {
    state.play_mode = PlayMode::kPlayOn;
    state.cycle = 2000;
    state.game_cycles = 1900;
    state.mode_start_cycle = 1000;
    state.last_touch = referee::TouchRecord{toucher, 1500};
  }
  int Count(EventKind kind) const {
    return static_cast<int>(std::count_if(events.begin(), events.end(),
                                          [&](const auto& e) { return e.kind == kind; }));
  }
  std::vector<referee::RobotMove> MovesOf(Side side, int unum) const {
    std::vector<referee::RobotMove> out;
    for (const auto& m : moves)
      if (m.player == PlayerId{side, unum}) out.push_back(m);
    return out;
  }
  std::vector<referee::RulesEvent> Offences() const {
    std::vector<referee::RulesEvent> out;
    for (const auto& e : events)
      if (e.kind == EventKind::kOffence) out.push_back(e);
    return out;
  }
};

const Eigen::Vector3d kNoMove(1e9, 1e9, 1e9);

}  // namespace

// --- clock, halves, kick-off ------------------------------------------------------------------

TEST_CASE("the clock stops in BeforeKickOff, kick-offs alternate by half, halves end at 300 and "
          "600 s", "[referee][rules]") {
  Script s;
  s.Add(kL, 9, -3, 0);
  s.Add(kR, 9, 3, 0);
  s.Run(50);
  CHECK(s.state.play_mode == PlayMode::kBeforeKickOff);
  CHECK(s.state.game_time_s() == 0.0);
  CHECK(s.state.time_s() == Approx(1.0));

  // Automatic kick-off (DESIGN 6.5) after WaitBeforeKickOff 2 s: the left team in the first half.
  const int to_kick_off = 50 + s.RunUntil(PlayMode::kKickOffLeft);
  CHECK(to_kick_off == 101);  // mode time must exceed 2.0 s
  s.Run(10);
  CHECK(s.state.game_time_s() == Approx(0.2));
  s.Touch(kR, 9);  // the first touch by anyone starts play
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kPlayOn);

  s.RunUntil(PlayMode::kBeforeKickOff);
  CHECK(s.state.half == 2);
  CHECK(s.state.game_time_s() == Approx(300.0));
  CHECK(s.Count(EventKind::kHalfTime) == 1);
  s.Run(60);
  CHECK(s.state.game_time_s() == Approx(300.0));  // stopped again
  s.RunUntil(PlayMode::kKickOffRight);           // the right team kicks off the second half
  s.Touch(kL, 9);
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kPlayOn);
  s.RunUntil(PlayMode::kGameOver);
  CHECK(s.state.game_time_s() == Approx(600.0));
  s.Run(100);
  CHECK(s.state.game_time_s() == Approx(600.0));
  CHECK(s.state.play_mode == PlayMode::kGameOver);
  CHECK(s.Count(EventKind::kGameOver) == 1);
}

TEST_CASE("the half length is configurable and a single half ends the game", "[referee][rules]") {
  Script s;
  s.config.half_time_s = 10;
  s.config.single_half = true;
  s.Add(kL, 2, -3, 0);
  s.RunUntil(PlayMode::kKickOffLeft);
  s.Touch(kL, 2);
  s.Step();
  s.RunUntil(PlayMode::kGameOver);
  CHECK(s.state.game_time_s() == Approx(10.0));
  CHECK(s.state.half == 1);
}

TEST_CASE("without automatic kick-off the game waits for a manual kick-off", "[referee][rules]") {
  Script s;
  s.config.automatic_kick_off = false;
  s.Add(kL, 2, -3, 0);
  s.Run(500);
  CHECK(s.state.play_mode == PlayMode::kBeforeKickOff);
  s.state = referee::KickOff(s.state, kR);
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kKickOffRight);
}

TEST_CASE("before kick-off the ball is held at the centre and nobody stays in the opponent half",
          "[referee][rules]") {
  Script s;
  s.Add(kL, 5, 2.0, 1.0);
  s.Add(kR, 6, -4.0, -2.0);
  s.Add(kL, 7, -5.0, 0.0);
  s.ball = Eigen::Vector3d(1, 1, 0.042);
  s.Step();
  CHECK(s.ball.isApprox(Eigen::Vector3d(0, 0, 0.042)));
  // Moved to x = -U(1.5, 3.0) (left) and +U(1.5, 3.0) (right), y kept.
  CHECK(s.Torso(kL, 5).x() <= -1.5);
  CHECK(s.Torso(kL, 5).x() >= -3.0);
  CHECK(s.Torso(kL, 5).y() == 1.0);
  CHECK(s.Torso(kR, 6).x() >= 1.5);
  CHECK(s.Torso(kR, 6).x() <= 3.0);
  CHECK(s.MovesOf(kL, 7).empty());
  CHECK(s.last.moves.front().reason == MoveReason::kBeforeKickOffClear);
}

TEST_CASE("kick-off clears halves and the circle, and the first touch starts play",
          "[referee][rules]") {
  Script s;
  s.Add(kL, 2, -3, 0);
  s.RunUntil(PlayMode::kKickOffLeft);
  s.Add(kR, 3, -1.0, 2.0);  // right player in the kicking team's half
  s.Add(kR, 4, 0.5, 0.3);   // right player inside the circle
  s.Add(kL, 5, 2.0, 1.0);   // kicker team in the opponent half, outside the circle
  s.Add(kL, 6, 0.2, 0.0);   // kicker team wholly inside the circle: stays
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kKickOffLeft);
  CHECK(s.Torso(kR, 3).x() >= 1.5);
  CHECK(s.Torso(kR, 3).x() <= 3.5);
  CHECK(s.Torso(kR, 3).y() == 2.0);
  CHECK(s.Torso(kR, 4).x() >= 1.5);  // out of the circle: x = 0 + U(1.5, 3.5)
  CHECK(s.Torso(kR, 4).x() <= 3.5);
  CHECK(s.Torso(kL, 5).x() <= -1.5);
  CHECK(s.Torso(kL, 5).x() >= -3.0);
  CHECK(s.MovesOf(kL, 6).empty());
  CHECK(s.MovesOf(kL, 2).empty());
  for (const auto& m : s.last.moves) CHECK(m.reason == MoveReason::kKickOffClear);

  s.Run(20);
  CHECK(s.state.play_mode == PlayMode::kKickOffLeft);
  s.Touch(kL, 6);
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kPlayOn);
  CHECK(s.state.last_touch->player == PlayerId{kL, 6});
}

TEST_CASE("an untouched kick-off becomes a drop ball after 15 s", "[referee][rules]") {
  Script s;
  s.Add(kL, 2, -3, 0);
  s.RunUntil(PlayMode::kKickOffLeft);
  s.Add(kL, 6, 0.3, 0.0);  // allowed inside the circle at kick-off; cleared by the drop ball
  s.Run(750);
  CHECK(s.state.mode_time_s() == Approx(15.0));
  CHECK(s.state.play_mode == PlayMode::kKickOffLeft);
  CHECK(s.MovesOf(kL, 6).empty());
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kPlayOn);
  CHECK(s.Count(EventKind::kDropBall) == 1);
  // Moved 1.5-3.5 m toward its own side.
  CHECK(s.Torso(kL, 6).x() <= -1.5);
  CHECK(s.Torso(kL, 6).x() >= -3.5);
  CHECK(s.MovesOf(kL, 6).back().reason == MoveReason::kDropBallClear);
}

// --- goals ----------------------------------------------------------------------------------

TEST_CASE("a goal scores, pauses 3 s in Goal mode, then the conceding team kicks off",
          "[referee][rules]") {
  Script s;
  s.Add(kL, 9, 5, 0);
  s.Add(kR, 2, 9, 3);
  s.PlayOn(PlayerId{kL, 9});
  s.ball = Eigen::Vector3d(10.52, 0.3, 0.042);  // centre over the line, between the posts
  s.ball_velocity = Eigen::Vector3d(3, 0, 0);
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kGoalLeft);
  CHECK(s.state.score_left == 1);
  CHECK(s.state.score_right == 0);
  REQUIRE(s.Count(EventKind::kGoal) == 1);
  const auto goal = *std::find_if(s.events.begin(), s.events.end(),
                                  [](const auto& e) { return e.kind == EventKind::kGoal; });
  CHECK(goal.side == kL);
  CHECK(goal.player == PlayerId{kL, 9});
  CHECK(goal.game_time_s == Approx(s.state.game_time_s()));
  CHECK(referee::BeamAllowed(s.state.play_mode));

  s.ball = Eigen::Vector3d(10.9, 0.3, 0.042);  // rests in the net
  s.ball_velocity.setZero();
  s.Run(149);
  CHECK(s.state.play_mode == PlayMode::kGoalLeft);
  CHECK(s.state.score_left == 1);
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kKickOffRight);
  CHECK(s.ball.isApprox(Eigen::Vector3d(0, 0, 0.042)));

  // And the other way: the right team scores into the left goal, the left team kicks off.
  s.Touch(kR, 2);
  s.Step();
  REQUIRE(s.state.play_mode == PlayMode::kPlayOn);
  s.ball = Eigen::Vector3d(-10.6, -0.5, 0.2);
  s.ball_velocity = Eigen::Vector3d(-4, 0, 0);
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kGoalRight);
  CHECK(s.state.score_right == 1);
  s.RunUntil(PlayMode::kKickOffLeft);
}

TEST_CASE("a ball crossing the end line beside the goal is not a goal (the 0.6.5 bug)",
          "[referee][rules]") {
  const auto field = referee::Field2011();
  // Beside the post, wholly over the line, coming from the field.
  CHECK_FALSE(referee::GoalEntered(field, Eigen::Vector3d(10.56, 1.5, 0.042),
                                   Eigen::Vector3d(2, 0, 0)));
  CHECK_FALSE(referee::GoalEntered(field, Eigen::Vector3d(-10.6, -2.5, 0.042),
                                   Eigen::Vector3d(-1, -0.3, 0)));
  // Over the goal (no crossbar in 2011, but the goal height counts).
  CHECK_FALSE(referee::GoalEntered(field, Eigen::Vector3d(10.6, 0.0, 1.2),
                                   Eigen::Vector3d(3, 0, 0)));
  // A ball that skipped the sensor box is still caught by the analytic check.
  CHECK(referee::GoalEntered(field, Eigen::Vector3d(11.2, 0.2, 0.3), Eigen::Vector3d(5, 0, 0)) ==
        kR);
  CHECK(referee::GoalEntered(field, Eigen::Vector3d(-11.2, 0.2, 0.3),
                             Eigen::Vector3d(-5, 0, 0)) == kL);
  // The analytic check projects back to the line: there the ball was beside the post.
  CHECK_FALSE(referee::GoalEntered(field, Eigen::Vector3d(11.2, 0.9, 0.3),
                                   Eigen::Vector3d(5, -5, 0)));
  CHECK_FALSE(referee::GoalEntered(field, Eigen::Vector3d(-11.2, 0.9, 0.3),
                                   Eigen::Vector3d(-5, -5, 0)));

  Script s;
  s.Add(kL, 9, 5, 0);
  s.PlayOn(PlayerId{kL, 9});
  s.ball = Eigen::Vector3d(10.56, 1.5, 0.042);
  s.ball_velocity = Eigen::Vector3d(2, 0, 0);
  s.Step();
  CHECK(s.Count(EventKind::kGoal) == 0);
  CHECK(s.state.score_left == 0);
  CHECK(s.state.play_mode == PlayMode::kGoalKickRight);
}

// --- ball out -------------------------------------------------------------------------------

TEST_CASE("over a touch line: kick-in for the other team at the last valid x", "[referee][rules]") {
  for (const double side_y : {1.0, -1.0}) {
    Script s;
    s.Add(kL, 9, 2, 6.0 * side_y);
    s.Add(kR, 4, 2.5, 6.5 * side_y);  // opponent of the kick-in team near the spot
    const Side toucher = side_y > 0 ? kL : kR;
    s.PlayOn(PlayerId{toucher, 9});
    s.ball = Eigen::Vector3d(2.0, 6.9 * side_y, 0.042);
    s.Step();  // still on the field: last valid position
    REQUIRE(s.state.play_mode == PlayMode::kPlayOn);
    s.ball = Eigen::Vector3d(2.2, 7.1 * side_y, 0.042);
    s.Step();
    const PlayMode kick_in = side_y > 0 ? PlayMode::kKickInRight : PlayMode::kKickInLeft;
    REQUIRE(s.state.play_mode == kick_in);
    REQUIRE(s.Count(EventKind::kBallOut) == 1);
    const Eigen::Vector3d spot(2.0, (7.0 - 0.042) * side_y, 0.042);
    CHECK(s.events.back().mode == kick_in);
    CHECK(s.state.free_kick_m.isApprox(spot));

    // Nothing happens during the 1 s pause: the ball lies where it went out, and a touch
    // then does not count.
    const Side kicker = toucher == kL ? kR : kL;
    const int kicker_unum = toucher == kL ? 4 : 9;
    s.Run(10);
    s.Touch(kicker, kicker_unum);
    s.Run(39);
    CHECK(s.ball.isApprox(Eigen::Vector3d(2.2, 7.1 * side_y, 0.042)));
    CHECK(s.moves.empty());
    s.Step();  // 1 s: ball placed, opponents within 1.3 m cleared
    CHECK(s.ball.isApprox(spot));
    const Side opponent = side_y > 0 ? kL : kR;
    const int opp_unum = side_y > 0 ? 9 : 4;
    REQUIRE(s.MovesOf(opponent, opp_unum).size() == 1);
    CHECK(s.MovesOf(opponent, opp_unum)[0].reason == MoveReason::kFreeKickClear);
    CHECK(s.state.play_mode == kick_in);
    // The ball is re-placed until a touch after the pause.
    s.ball = Eigen::Vector3d(2.3, 6.5 * side_y, 0.042);
    s.Step();
    CHECK(s.ball.isApprox(spot));
    s.ball = Eigen::Vector3d(2.3, 6.5 * side_y, 0.042);
    s.Touch(kicker, kicker_unum);
    s.Step();
    CHECK(s.state.play_mode == PlayMode::kPlayOn);
    CHECK(s.ball.isApprox(Eigen::Vector3d(2.3, 6.5 * side_y, 0.042)));
  }
}

TEST_CASE("over the own goal line: corner kick at the 2011 corner spots", "[referee][rules]") {
  SECTION("left team over its own line: corner for the right team") {
    Script s;
    s.Add(kL, 3, -8, -3);
    s.PlayOn(PlayerId{kL, 3});
    s.ball = Eigen::Vector3d(-10.6, -3.5, 0.042);
    s.Step();
    CHECK(s.state.play_mode == PlayMode::kCornerKickRight);
    CHECK(s.state.free_kick_m.isApprox(Eigen::Vector3d(-10.5 + 0.042, -(7.0 - 0.05), 0.042)));
    s.Run(50);
    CHECK(s.ball.isApprox(s.state.free_kick_m));
    s.Touch(kR, 7);
    s.Step();
    CHECK(s.state.play_mode == PlayMode::kPlayOn);
  }
  SECTION("right team over its own line: corner for the left team") {
    Script s;
    s.Add(kR, 3, 8, 3);
    s.PlayOn(PlayerId{kR, 3});
    s.ball = Eigen::Vector3d(10.6, 2.0, 0.3);
    s.Step();
    CHECK(s.state.play_mode == PlayMode::kCornerKickLeft);
    CHECK(s.state.free_kick_m.isApprox(Eigen::Vector3d(10.5 - 0.042, 7.0 - 0.042, 0.042)));
  }
  SECTION("2012: the corner spot moves to the midpoint between post and corner") {
    Script s;
    s.config = referee::Rules2012();
    s.field = referee::Field2012();
    s.Add(kR, 3, 12, 3);
    s.PlayOn(PlayerId{kR, 3});
    s.ball = Eigen::Vector3d(15.1, -4.0, 0.042);
    s.Step();
    CHECK(s.state.play_mode == PlayMode::kCornerKickLeft);
    CHECK(s.state.free_kick_m.y() == Approx(-((20.0 + 2.1) / 4 - 0.042)));
  }
}

TEST_CASE("over the goal line by the attackers: goal kick, penalty area cleared, play on once "
          "the ball leaves the area", "[referee][rules]") {
  Script s;
  s.Add(kR, 9, -9.5, 1.0);   // attacker inside the left penalty area
  s.Add(kL, 1, -10.2, 0.0);  // goalie
  s.PlayOn(PlayerId{kR, 9});
  s.ball = Eigen::Vector3d(-10.6, 2.0, 0.042);
  s.Step();
  REQUIRE(s.state.play_mode == PlayMode::kGoalKickLeft);
  CHECK(s.state.free_kick_m.isApprox(Eigen::Vector3d(-9.5, 0, 0.042)));
  s.Run(50);
  CHECK(s.ball.isApprox(Eigen::Vector3d(-9.5, 0, 0.042)));
  // Out of the whole area: x = -8.7 + U(1.5, 3.0).
  CHECK(s.Torso(kR, 9).x() >= -8.7 + 1.5);
  CHECK(s.Torso(kR, 9).x() <= -8.7 + 3.0);
  CHECK(s.MovesOf(kR, 9).back().reason == MoveReason::kGoalKickClear);
  CHECK(s.MovesOf(kL, 1).empty());
  // Touched, still inside the area: the goal kick goes on (and the ball is no longer re-placed).
  s.Touch(kL, 1);
  s.ball = Eigen::Vector3d(-9.2, 0.1, 0.042);
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kGoalKickLeft);
  CHECK(s.ball.isApprox(Eigen::Vector3d(-9.2, 0.1, 0.042)));
  s.ball = Eigen::Vector3d(-8.5, 0.2, 0.042);
  s.Step();
  CHECK(s.state.play_mode == PlayMode::kPlayOn);
}

TEST_CASE("an untouched goal kick drops the ball at the penalty area's front corner",
          "[referee][rules]") {
  Script s;
  s.Add(kL, 1, -10.2, 0.0);
  s.PlayOn(PlayerId{kR, 9});
  s.ball = Eigen::Vector3d(-10.6, -2.0, 0.042);
  s.Step();
  REQUIRE(s.state.play_mode == PlayMode::kGoalKickLeft);
  s.RunUntil(PlayMode::kPlayOn);
  CHECK(s.state.game_time_s() == Approx(38.0 + 15.02 + 0.02));
  CHECK(s.Count(EventKind::kDropBall) == 1);
  CHECK(s.ball.isApprox(Eigen::Vector3d(-8.7, 3.0, 0.042)));
}

// --- beam -----------------------------------------------------------------------------------

TEST_CASE("beam acts only before kick-off and after goals, clamped to the own half",
          "[referee][rules]") {
  const auto config = referee::Rules2011();
  const auto field = referee::Field2011();
  for (int m = 0; m <= static_cast<int>(PlayMode::kFreeKickRight); ++m) {
    const auto mode = static_cast<PlayMode>(m);
    const bool allowed = mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft ||
                         mode == PlayMode::kGoalRight;
    CHECK(referee::BeamAllowed(mode) == allowed);
    CHECK(referee::ResolveBeam(config, field, mode, kL, agent::Beam{-3, 1, 0}).has_value() ==
          allowed);
  }
  const auto bko = PlayMode::kBeforeKickOff;
  // Left team: own coordinates are field coordinates; clamp x to [-10.5, 0], y to [-7, 7].
  auto t = referee::ResolveBeam(config, field, bko, kL, agent::Beam{3, 9, 0});
  REQUIRE(t);
  CHECK(t->torso_m.isApprox(Eigen::Vector3d(0, 7, 0.4)));
  CHECK(t->heading_rad == Approx(0.0).margin(1e-12));  // rot 0 faces the opponent goal (+x)
  CHECK(t->model_yaw_rad == Approx(-std::numbers::pi / 2));
  t = referee::ResolveBeam(config, field, bko, kL, agent::Beam{-20, -3, 90});
  CHECK(t->torso_m.isApprox(Eigen::Vector3d(-10.5, -3, 0.4)));
  CHECK(t->heading_rad == Approx(std::numbers::pi / 2));
  // Right team: mirrored (x, y -> -x, -y), rot 0 faces -x.
  t = referee::ResolveBeam(config, field, bko, kR, agent::Beam{-4, 2, 30});
  CHECK(t->torso_m.isApprox(Eigen::Vector3d(4, -2, 0.4)));
  CHECK(t->heading_rad == Approx(-150.0 * std::numbers::pi / 180));
  CHECK(t->model_yaw_rad == Approx(120.0 * std::numbers::pi / 180));
  t = referee::ResolveBeam(config, field, PlayMode::kGoalLeft, kR, agent::Beam{5, -20, 0});
  CHECK(t->torso_m.isApprox(Eigen::Vector3d(0, 7, 0.4)));
  CHECK(std::abs(t->heading_rad) == Approx(std::numbers::pi));
  // Non-finite beams are ignored.
  CHECK_FALSE(referee::ResolveBeam(config, field, bko, kL, agent::Beam{NAN, 0, 0}));
  CHECK_FALSE(referee::ResolveBeam(config, field, bko, kL, agent::Beam{0, 0, INFINITY}));
}

// --- automatic referee ----------------------------------------------------------------------

TEST_CASE("a fallen field player is moved after 15 s on the ground or 30 s not standing",
          "[referee][rules]") {
  SECTION("on the ground") {
    Script s;
    s.Add(kL, 5, -2, 1, 0.10);
    s.ball = Eigen::Vector3d(3, 2, 0.042);
    s.PlayOn();
    s.Run(750);
    CHECK(s.moves.empty());
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].offence == Offence::kFallenGround);
    CHECK(s.Offences()[0].player == PlayerId{kL, 5});
    // Beside the field, opposite the ball's side of y, dropped from 1 m.
    CHECK(s.Torso(kL, 5).isApprox(Eigen::Vector3d(-0.6 * (7 - 5), -7.5, 1.0)));
    CHECK(s.MovesOf(kL, 5).back().reason == MoveReason::kReferee);
  }
  SECTION("not standing") {
    Script s;
    s.Add(kR, 8, 2, 1, 0.20);
    s.ball = Eigen::Vector3d(3, -2, 0.042);
    s.PlayOn();
    s.Run(1500);
    CHECK(s.moves.empty());
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].offence == Offence::kNotStanding);
    CHECK(s.Torso(kR, 8).isApprox(Eigen::Vector3d(0.6 * (7 - 8), 7.5, 1.0)));
  }
  SECTION("standing 0.5 s resets not standing") {
    Script s;
    s.Add(kR, 8, 2, 1, 0.20);
    s.PlayOn();
    s.Run(1000);
    s.Torso(kR, 8).z() = 0.30;
    s.Run(26);
    s.Torso(kR, 8).z() = 0.20;
    s.Run(1000);
    CHECK(s.moves.empty());
  }
  SECTION("only while inside |y| < W/2 + 0.1") {
    Script s;
    s.Add(kL, 4, -2, 7.2, 0.10);
    s.PlayOn();
    s.Run(2000);
    CHECK(s.moves.empty());
  }
}

TEST_CASE("the goalie may lie 30 s on the ground and 60 s not standing", "[referee][rules]") {
  SECTION("on the ground") {
    Script s;
    s.Add(kL, 1, -10, 0, 0.10);
    s.PlayOn();
    s.Run(1500);
    CHECK(s.moves.empty());
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].offence == Offence::kFallenGround);
    CHECK(s.Torso(kL, 1).isApprox(Eigen::Vector3d(-0.6 * 6, -7.5, 1.0)));
  }
  SECTION("not standing") {
    Script s;
    s.Add(kL, 1, -10, 0, 0.20);
    s.PlayOn();
    s.Run(3000);
    CHECK(s.moves.empty());
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].offence == Offence::kNotStanding);
  }
}

TEST_CASE("crowding: our 2nd and 3rd closest are moved when an opponent is near the ball",
          "[referee][rules]") {
  Script s;
  s.ball = Eigen::Vector3d(3, -1, 0.042);
  s.Add(kR, 4, 3.5, -1.0);  // opponent 0.5 m from the ball
  s.Add(kL, 5, 3.0, -0.8);  // closest: allowed
  s.Add(kL, 6, 2.7, -1.0);  // 2nd closest, 0.3 m <= 0.4: offence
  s.Add(kL, 7, 3.0, 0.0);   // 3rd closest, 1.0 m <= 1.0: offence
  s.Add(kL, 8, 3.0, 1.0);   // 4th: no limit
  s.PlayOn();
  s.Step();
  const auto offences = s.Offences();
  REQUIRE(offences.size() == 2);
  for (const auto& e : offences) CHECK(e.offence == Offence::kCrowding);
  CHECK(s.Torso(kL, 6).isApprox(Eigen::Vector3d(-0.6, 7.5, 1.0)));
  CHECK(s.Torso(kL, 7).isApprox(Eigen::Vector3d(0.0, 7.5, 1.0)));
  CHECK(s.MovesOf(kL, 5).empty());
  CHECK(s.MovesOf(kL, 8).empty());
  CHECK(s.MovesOf(kR, 4).empty());

  SECTION("no opponent within 0.8 m: no crowding") {
    Script t;
    t.ball = Eigen::Vector3d(3, -1, 0.042);
    t.Add(kR, 4, 4.0, -1.0);
    t.Add(kL, 5, 3.0, -0.8);
    t.Add(kL, 6, 2.7, -1.0);
    t.PlayOn();
    t.Run(5);
    CHECK(t.moves.empty());
  }
  SECTION("the goalie is exempt") {
    Script t;
    t.ball = Eigen::Vector3d(-9, 0, 0.042);
    t.Add(kR, 4, -8.5, 0.0);
    t.Add(kL, 5, -9.0, 0.1);
    t.Add(kL, 1, -9.3, 0.0);
    t.PlayOn();
    t.Run(5);
    CHECK(t.moves.empty());
  }
}

TEST_CASE("illegal defence: a fourth player entering the own area is moved", "[referee][rules]") {
  SECTION("a field player entered last") {
    Script s;
    s.Add(kL, 1, -10.2, 0.0);
    s.Add(kL, 2, -9.5, 1.0);
    s.Add(kL, 3, -9.5, -1.0);
    s.Add(kL, 4, -8.0, 2.0);
    s.ball = Eigen::Vector3d(0, 3, 0.042);
    s.PlayOn();
    s.Run(10);
    CHECK(s.moves.empty());
    s.Torso(kL, 4).x() = -9.0;  // enters
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].player == PlayerId{kL, 4});
    CHECK(s.Offences()[0].offence == Offence::kIllegalDefence);
    CHECK(s.Torso(kL, 4).isApprox(Eigen::Vector3d(-0.6 * 3, -7.5, 1.0)));
  }
  SECTION("the goalie entered last: the field player farthest from the goal is moved") {
    Script s;
    s.Add(kR, 2, 10.0, 0.0);
    s.Add(kR, 3, 9.5, 1.0);
    s.Add(kR, 4, 9.0, 2.0);
    s.Add(kR, 5, 0.0, 0.0);
    s.Add(kR, 1, 8.0, 0.0);
    s.ball = Eigen::Vector3d(0, -3, 0.042);
    s.PlayOn();
    s.Run(10);
    CHECK(s.moves.empty());
    s.Torso(kR, 1).x() = 10.2;
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].player == PlayerId{kR, 4});
    CHECK(s.Torso(kR, 4).isApprox(Eigen::Vector3d(0.6 * 3, 7.5, 1.0)));
  }
}

TEST_CASE("touch groups: joining a touching pair is punished (fixed trunk semantics)",
          "[referee][rules]") {
  const PlayerId l2{kL, 2}, r3{kR, 3}, l4{kL, 4}, r5{kR, 5};
  SECTION("the newcomer's team is not outnumbered: the newcomer is moved") {
    Script s;
    s.Add(kL, 2, 1, 1);
    s.Add(kR, 3, 1.3, 1);
    s.Add(kL, 4, 1.6, 1);
    s.ball = Eigen::Vector3d(-4, -3, 0.042);
    s.PlayOn();
    s.contacts = {{l2, r3}};
    s.Run(3);
    CHECK(s.moves.empty());
    s.contacts = {{l2, r3}, {r3, l4}};
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].player == l4);
    CHECK(s.Offences()[0].offence == Offence::kTouchGroup);
    CHECK(s.Torso(kL, 4).isApprox(Eigen::Vector3d(-0.6 * 3, 7.5, 1.0)));
  }
  SECTION("opponents outnumber the newcomer's team: the last opponent is moved") {
    Script s;
    s.Add(kR, 3, 1.3, 1);
    s.Add(kR, 5, 1.0, 1);
    s.Add(kL, 4, 1.6, 1);
    s.PlayOn();
    s.contacts = {{r3, r5}};
    s.Run(3);
    s.contacts = {{r3, r5}, {r3, l4}};
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].player == r5);
  }
  SECTION("three robots meeting at once: one is moved") {
    Script s;
    s.Add(kL, 2, 1, 1);
    s.Add(kR, 3, 1.3, 1);
    s.Add(kL, 4, 1.6, 1);
    s.PlayOn();
    s.contacts = {{l2, r3}, {r3, l4}};
    s.Step();
    REQUIRE(s.Offences().size() == 1);
    CHECK(s.Offences()[0].player->side == kL);
  }
  SECTION("a pair is allowed, and the 0.6.5 tag's check never fires") {
    Script s;
    s.Add(kL, 2, 1, 1);
    s.Add(kR, 3, 1.3, 1);
    s.Add(kL, 4, 1.6, 1);
    s.PlayOn();
    s.contacts = {{l2, r3}};
    s.Run(5);
    CHECK(s.moves.empty());
    s.config.touch_group_rule = false;
    s.contacts = {{l2, r3}, {r3, l4}};
    s.Run(5);
    CHECK(s.moves.empty());
  }
}

TEST_CASE("offences count in every mode but BeforeKickOff and are punished in PlayOn only",
          "[referee][rules]") {
  // A crowding offence during a kick-in pause: counted, not punished; 2012 punishes at once.
  for (const bool rules_2012 : {false, true}) {
    Script s;
    if (rules_2012) s.config.referee_moves_in_play_on_only = false;
    s.Add(kR, 5, 2.5, 6.6);   // opponent near the ball
    s.Add(kL, 2, 2.0, 6.9);   // closest
    s.Add(kL, 3, 2.2, 5.0);
    s.PlayOn(PlayerId{kL, 2});
    s.ball = Eigen::Vector3d(2.1, 7.1, 0.042);
    s.Step();
    REQUIRE(s.state.play_mode == PlayMode::kKickInRight);
    s.Torso(kL, 3) = Eigen::Vector3d(2.3, 6.8, 0.35);  // now 2nd closest, 0.36 m: offence
    s.Run(10);
    if (rules_2012) {
      REQUIRE(s.Offences().size() == 1);
      CHECK(s.Offences()[0].player == PlayerId{kL, 3});
    } else {
      CHECK(s.Offences().empty());
      CHECK(s.state.Counters(PlayerId{kL, 3}).fault_cycles == 10);
    }
  }
  // Before the kick-off nothing is counted: 20 s on the ground, then play.
  Script s;
  s.config.automatic_kick_off = false;
  s.Add(kL, 5, -2, 1, 0.10);
  s.Run(1000);
  CHECK(s.state.Counters(PlayerId{kL, 5}).ground_cycles == 0);
  s.state = referee::KickOff(s.state, kL);
  s.Touch(kL, 5);
  s.Step();
  REQUIRE(s.state.play_mode == PlayMode::kPlayOn);
  s.Run(740);
  CHECK(s.Offences().empty());
  s.Run(20);
  CHECK(s.Offences().size() == 1);
}

TEST_CASE("the same seed and observations repeat the same game state", "[referee][rules]") {
  auto run = [](uint64_t seed) {
    Script s;
    s.rng = core::Rng(seed);
    s.Add(kL, 5, 2.0, 1.0);
    s.Add(kR, 6, -4.0, -2.0);
    s.Run(300);
    return std::make_pair(s.state, s.moves);
  };
  const auto a = run(1), b = run(1), c = run(2);
  CHECK(a.first == b.first);
  CHECK(referee::HashGameState(a.first) == referee::HashGameState(b.first));
  auto later = a.first;
  ++later.counters[1][6].ground_cycles;
  CHECK(referee::HashGameState(later) != referee::HashGameState(a.first));
  CHECK(a.second == b.second);
  CHECK_FALSE(a.second == c.second);
}

// --- configuration --------------------------------------------------------------------------

TEST_CASE("rule configurations: 2011 defaults, 2012, load, save and validation",
          "[referee][rules]") {
  const auto r2011 = referee::Rules2011();
  CHECK(r2011.half_time_s == 300.0);
  CHECK(r2011.automatic_kick_off);
  CHECK(referee::ValidateRules(r2011).empty());
  const auto r2012 = referee::RulesByName("2012");
  CHECK(r2012.field == "2012");
  CHECK_FALSE(r2012.referee_moves_in_play_on_only);
  CHECK(referee::ValidateRules(r2012).empty());
  CHECK_THROWS_AS(referee::RulesByName("2010"), core::Error);

  const std::string text =
      "[rules]\n" + core::SaveStruct<referee::RulesConfig>(r2012, referee::RulesConfigFields());
  const auto doc = core::Document::ParseToml(text, "rules.toml");
  CHECK(referee::LoadRulesConfig(doc) == r2012);

  auto bad = r2011;
  bad.field = "2013";
  bad.ground_height_m = 0.3;
  bad.half_time_s = -1;
  CHECK(referee::ValidateRules(bad).size() == 3);
}
