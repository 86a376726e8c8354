#include "referee/rules.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "core/error.h"
#include "core/hash.h"

// Sources: rcssserver3d 0.6.5 (R065) plugin/soccer/soccerruleaspect/soccerruleaspect.cpp,
// gamestateaspect.cpp, ballstateaspect.cpp, beameffector.cpp, soccerbase.cpp, and the 2011
// trunk (TR11) for the fixed goal and touch-group checks, as described in simspark-2011.md 4.

namespace referee {
namespace {

using agent::PlayMode;
using agent::Side;

int SideIndex(Side side) { return side == Side::kLeft ? 0 : 1; }
Side Opponent(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }

/// A duration in whole rules cycles (rounded, so 15 s is exactly 750 cycles).
int64_t Cycles(double seconds) { return std::llround(seconds / kRulesCycleS); }

double NormaliseAngle(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

/// The halves used for clearing, oversized by 10 m toward the sides and ends so that nobody
/// sneaks up from behind (R065 UpdateCachedInternal).
Eigen::AlignedBox2d Half(const FieldModel& field, Side side) {
  const double x = field.half_length_m() + 10, y = field.half_width_m() + 10;
  return side == Side::kLeft ? Eigen::AlignedBox2d(Eigen::Vector2d(-x, -y), Eigen::Vector2d(0, y))
                             : Eigen::AlignedBox2d(Eigen::Vector2d(0, -y), Eigen::Vector2d(x, y));
}

Eigen::AlignedBox2d Rect(const Eigen::AlignedBox3d& box) {
  return Eigen::AlignedBox2d(box.min().head<2>(), box.max().head<2>());
}

/// One cycle's working copy: SimSpark moved bodies and the ball in place, so later checks of a
/// cycle see earlier moves.
struct Work {
  const RulesConfig& config;
  const FieldModel& field;
  core::Rng& rng;
  GameState s;
  std::vector<RobotObservation> robots;
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_velocity = Eigen::Vector3d::Zero();
  RulesStep out;

  int64_t ModeCycles() const { return s.cycle - s.mode_start_cycle; }

  void Event(EventKind kind, PlayMode mode, std::optional<Side> side = std::nullopt,
             std::optional<PlayerId> player = std::nullopt,
             std::optional<Offence> offence = std::nullopt,
             const Eigen::Vector3d& position = Eigen::Vector3d::Zero()) {
    out.events.push_back(RulesEvent{kind, s.game_time_s(), mode, side, player, offence, position});
  }

  /// GameStateAspect::SetPlayMode: a change restarts the mode time; the same mode is no change.
  void SetMode(PlayMode mode) {
    if (mode == s.play_mode) return;
    s.play_mode = mode;
    s.mode_start_cycle = s.cycle;
    Event(EventKind::kModeChange, mode);
  }

  void MoveBall(const Eigen::Vector3d& position) {
    ball = position;
    ball_velocity.setZero();
    out.ball_m = position;
  }

  void MoveRobot(RobotObservation& robot, const Eigen::Vector3d& torso, MoveReason reason) {
    const Eigen::Vector3d shift = torso - robot.torso_m;
    robot.torso_m = torso;
    robot.bounds_m.translate(shift);
    for (auto& move : out.moves) {
      if (move.player == robot.player) {
        move.torso_m = torso;
        move.reason = reason;
        return;
      }
    }
    out.moves.push_back(RobotMove{robot.player, torso, reason});
  }

  double FreeKickDistance() const { return field.free_kick_distance_m; }
  double MoveDistance() const { return field.free_kick_move_distance_m; }
};

// --- clearing (R065 ClearPlayers, ClearPlayersBeforeKickOff) ---------------------------------

/// Players of `team` whose box touches the sphere go U(d, d + 2) from its centre toward their
/// own goal (sideways near the goal line).
void ClearSphere(Work& w, const Eigen::Vector3d& centre, double radius, double min_dist, Side team,
                 MoveReason reason) {
  for (auto& robot : w.robots) {
    if (robot.player.side != team) continue;
    if (robot.bounds_m.squaredExteriorDistance(centre) > radius * radius) continue;
    const double dist = w.rng.Uniform(min_dist, min_dist + 2.0);
    Eigen::Vector3d target = robot.torso_m;
    const double sign = team == Side::kLeft ? -1.0 : 1.0;
    const bool past_goal_line = team == Side::kLeft ? centre.x() - dist < -w.field.half_length_m()
                                                    : centre.x() + dist > w.field.half_length_m();
    if (past_goal_line) {
      target.y() = centre.y() < 0 ? centre.y() + dist : centre.y() - dist;
    } else {
      target.x() = centre.x() + sign * dist;
    }
    w.MoveRobot(robot, target, reason);
  }
}

/// Players of `team` whose rectangle touches `box` go U(d, 2d) beyond its edge on their side.
void ClearBox(Work& w, const Eigen::AlignedBox2d& box, double min_dist, Side team,
              MoveReason reason) {
  for (auto& robot : w.robots) {
    if (robot.player.side != team || !box.intersects(Rect(robot.bounds_m))) continue;
    Eigen::Vector3d target = robot.torso_m;
    const double dist = w.rng.Uniform(min_dist, 2.0 * min_dist);
    target.x() = team == Side::kLeft ? box.min().x() - dist : box.max().x() + dist;
    w.MoveRobot(robot, target, reason);
  }
}

bool InsideCircle(const Eigen::AlignedBox2d& rect, double radius) {
  const double r2 = radius * radius;
  using C = Eigen::AlignedBox2d;
  for (const auto corner : {C::BottomLeft, C::BottomRight, C::TopLeft, C::TopRight}) {
    if (rect.corner(corner).squaredNorm() >= r2) return false;
  }
  return true;
}

void ClearBeforeKickOff(Work& w, Side kicker) {
  const Side opp = Opponent(kicker);
  // The other team: out of the kicking team's half and out of the centre circle.
  ClearBox(w, Half(w.field, kicker), w.MoveDistance(), opp, MoveReason::kKickOffClear);
  ClearSphere(w, Eigen::Vector3d::Zero(), w.FreeKickDistance(), w.MoveDistance(), opp,
              MoveReason::kKickOffClear);
  // The kicking team: out of the opponent half, except players wholly inside the circle.
  const Eigen::AlignedBox2d box = Half(w.field, opp);
  for (auto& robot : w.robots) {
    if (robot.player.side != kicker) continue;
    const Eigen::AlignedBox2d rect = Rect(robot.bounds_m);
    if (!box.intersects(rect) || InsideCircle(rect, w.FreeKickDistance())) continue;
    Eigen::Vector3d target = robot.torso_m;
    const double dist = w.rng.Uniform(w.MoveDistance(), 2.0 * w.MoveDistance());
    target.x() = kicker == Side::kLeft ? box.min().x() - dist : box.max().x() + dist;
    w.MoveRobot(robot, target, MoveReason::kKickOffClear);
  }
}

// --- play modes ---------------------------------------------------------------------------

void StartKickOff(Work& w, Side side) {
  w.SetMode(side == Side::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight);
}

/// Drop ball (R065 DropBall): never inside a penalty area (moved to its front corner), never
/// outside the touch lines; both teams cleared from it; PlayOn.
void DropBall(Work& w, Eigen::Vector3d position) {
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const Eigen::AlignedBox2d area = PenaltyArea(w.field, side);
    if (!area.contains(position.head<2>())) continue;
    position.x() = side == Side::kLeft ? area.max().x() : area.min().x();
    position.y() = position.y() < 0 ? area.min().y() : area.max().y();
    break;
  }
  const double w2 = w.field.half_width_m(), r = w.field.ball_radius_m;
  if (position.y() <= -w2) position.y() = -w2 + r;
  else if (position.y() >= w2) position.y() = w2 - r;
  w.MoveBall(position);
  ClearSphere(w, position, w.FreeKickDistance(), w.MoveDistance(), Side::kLeft,
              MoveReason::kDropBallClear);
  ClearSphere(w, position, w.FreeKickDistance(), w.MoveDistance(), Side::kRight,
              MoveReason::kDropBallClear);
  w.Event(EventKind::kDropBall, PlayMode::kPlayOn, std::nullopt, std::nullopt, std::nullopt,
          position);
  w.SetMode(PlayMode::kPlayOn);
}

bool DropBallDue(const Work& w) {
  return w.config.drop_ball_time_s > 0 && w.ModeCycles() > Cycles(w.config.drop_ball_time_s);
}

void UpdateBeforeKickOff(Work& w) {
  if (w.robots.empty()) return;  // SimSpark acts only once an agent is connected
  w.MoveBall(Eigen::Vector3d(0, 0, w.field.ball_radius_m));
  ClearBox(w, Half(w.field, Side::kRight), w.MoveDistance(), Side::kLeft,
           MoveReason::kBeforeKickOffClear);
  ClearBox(w, Half(w.field, Side::kLeft), w.MoveDistance(), Side::kRight,
           MoveReason::kBeforeKickOffClear);
  if (w.config.automatic_kick_off && w.ModeCycles() > Cycles(w.config.wait_before_kick_off_s))
    StartKickOff(w, AutomaticKickOffSide(w.s));
}

void UpdateKickOff(Work& w, Side kicker) {
  ClearBeforeKickOff(w, kicker);
  if (DropBallDue(w)) {
    DropBall(w, w.ball);
    return;
  }
  // The first touch by anyone after the mode change starts play.
  if (w.s.last_touch && w.s.last_touch->cycle > w.s.mode_start_cycle) w.SetMode(PlayMode::kPlayOn);
}

/// Kick-in and corner kick (UpdateKickIn, UpdateCornerKick).
void UpdateFreeKick(Work& w, Side kicker) {
  const int64_t pause = Cycles(w.config.kick_in_pause_s);
  if (w.ModeCycles() < pause) return;
  ClearSphere(w, w.s.free_kick_m, w.FreeKickDistance(), w.MoveDistance(), Opponent(kicker),
              MoveReason::kFreeKickClear);
  if (DropBallDue(w)) {
    DropBall(w, w.s.free_kick_m);
    return;
  }
  if (!w.s.last_touch) return;
  if (w.s.last_touch->cycle > w.s.mode_start_cycle + pause) {
    w.SetMode(PlayMode::kPlayOn);
  } else {
    w.MoveBall(w.s.free_kick_m);
  }
}

void UpdateGoalKick(Work& w, Side kicker) {
  const int64_t pause = Cycles(w.config.kick_in_pause_s);
  if (w.ModeCycles() < pause) return;
  const Eigen::AlignedBox2d area = PenaltyArea(w.field, kicker);
  ClearBox(w, area, w.MoveDistance(), Opponent(kicker), MoveReason::kGoalKickClear);
  if (DropBallDue(w)) {
    DropBall(w, w.s.free_kick_m);
    return;
  }
  if (!w.s.last_touch) return;
  if (w.s.last_touch->cycle > w.s.mode_start_cycle + pause) {
    // Touched: play on once the ball has left the penalty area.
    if (!area.contains(w.ball.head<2>())) w.SetMode(PlayMode::kPlayOn);
    return;
  }
  w.MoveBall(w.s.free_kick_m);
}

void UpdateGoal(Work& w) {
  if (w.ModeCycles() < Cycles(w.config.goal_pause_s)) return;
  w.MoveBall(Eigen::Vector3d(0, 0, w.field.ball_radius_m));
  // The team that conceded kicks off.
  StartKickOff(w, w.s.play_mode == PlayMode::kGoalLeft ? Side::kRight : Side::kLeft);
}

bool CheckGoal(Work& w) {
  const auto goal = GoalEntered(w.field, w.ball, w.ball_velocity);
  if (!goal) return false;
  const Side scorer = Opponent(*goal);
  if (scorer == Side::kLeft) ++w.s.score_left;
  else ++w.s.score_right;
  std::optional<PlayerId> toucher;
  if (w.s.last_touch) toucher = w.s.last_touch->player;
  const PlayMode mode = scorer == Side::kLeft ? PlayMode::kGoalLeft : PlayMode::kGoalRight;
  w.Event(EventKind::kGoal, mode, scorer, toucher, std::nullopt, w.ball);
  w.SetMode(mode);
  return true;
}

/// Ball wholly over a line (CheckBallLeftField, 2011 positions).
void CheckBallLeftField(Work& w) {
  if (BallOnField(w.field, w.ball)) {
    w.s.free_kick_m = w.s.last_valid_ball_m;
    return;
  }
  if (!w.s.last_touch) {
    // Nobody ever touched it (SimSpark left the ball out); put it back where it left.
    w.MoveBall(w.s.last_valid_ball_m);
    return;
  }
  const double l2 = w.field.half_length_m(), w2 = w.field.half_width_m(),
               r = w.field.ball_radius_m;
  const bool last_touch_left = w.s.last_touch->player.side == Side::kLeft;
  const bool ball_left = w.ball.x() < 0;
  const double corner_y = (w.field.width_m + w.field.goal_width_m) / 4.0 - r;
  Eigen::Vector3d spot(0, 0, r);
  PlayMode mode;
  if (std::abs(w.ball.x()) >= l2) {
    if (last_touch_left != ball_left) {
      // Over the goal line by the attackers: goal kick for the defenders.
      spot.x() = ball_left ? -l2 + w.field.goal_kick_distance_m : l2 - w.field.goal_kick_distance_m;
      mode = ball_left ? PlayMode::kGoalKickLeft : PlayMode::kGoalKickRight;
    } else if (ball_left) {
      // The left team put it over its own goal line: corner for the right team.
      spot.x() = -l2 + r;
      const double y = w.config.corner_kick_at_midpoint ? corner_y : w2 - 0.05;
      spot.y() = w.ball.y() > 0 ? y : -y;
      mode = PlayMode::kCornerKickRight;
    } else {
      spot.x() = l2 - r;
      const double y = w.config.corner_kick_at_midpoint ? corner_y : w2 - r;
      spot.y() = w.ball.y() > 0 ? y : -y;
      mode = PlayMode::kCornerKickLeft;
    }
  } else if (std::abs(w.ball.y()) >= w2) {
    spot.x() = w.s.last_valid_ball_m.x();
    spot.y() = w.s.last_valid_ball_m.y() > 0 ? w2 - r : -w2 + r;
    mode = last_touch_left ? PlayMode::kKickInRight : PlayMode::kKickInLeft;
  } else {
    // Off the field yet inside its lines (through the floor?): put it back.
    w.MoveBall(w.s.last_valid_ball_m);
    return;
  }
  w.s.free_kick_m = spot;
  w.Event(EventKind::kBallOut, mode, std::nullopt, w.s.last_touch->player, std::nullopt, spot);
  w.SetMode(mode);
}

void UpdatePlayOn(Work& w) {
  if (CheckGoal(w)) return;
  CheckBallLeftField(w);
}

/// Half time and the end of the game (CheckTime).
void CheckTime(Work& w) {
  const int64_t half = Cycles(w.config.half_time_s);
  if (w.s.half == 1 && w.s.game_cycles >= half) {
    if (w.config.single_half) {
      if (w.s.play_mode != PlayMode::kGameOver) w.Event(EventKind::kGameOver, PlayMode::kGameOver);
      w.SetMode(PlayMode::kGameOver);
    } else {
      w.Event(EventKind::kHalfTime, PlayMode::kBeforeKickOff);
      w.SetMode(PlayMode::kBeforeKickOff);
      w.s.half = 2;
    }
  } else if (w.s.half == 2 && w.s.game_cycles >= 2 * half) {
    if (w.s.play_mode != PlayMode::kGameOver) w.Event(EventKind::kGameOver, PlayMode::kGameOver);
    w.SetMode(PlayMode::kGameOver);
  }
}

// --- automatic referee (AutomaticSimpleReferee) --------------------------------------------

void ResetCounters(PlayerCounters& c) {
  const int prev_group = c.prev_touch_group_size;
  c = PlayerCounters{};
  c.prev_touch_group_size = prev_group;
}

/// Per-team distances and ranks (CalculateDistanceArrays, SimpleOrder).
struct TeamTable {
  std::array<double, kMaxUnum + 1> ball_dist{};
  std::array<double, kMaxUnum + 1> goal_dist{};
  std::array<int, kMaxUnum + 1> ball_rank{};
  std::array<int, kMaxUnum + 1> goal_rank{};
  double closest_m = 1000.0;
  int inside_own_area = 0;
};

void Rank(const std::array<double, kMaxUnum + 1>& dist, std::array<int, kMaxUnum + 1>& rank) {
  rank.fill(1);
  for (int a = 1; a < kMaxUnum; ++a)
    for (int b = a + 1; b <= kMaxUnum; ++b) ++rank[dist[a] >= dist[b] ? a : b];
}

/// Standing, not standing and on-the-ground counters (ProcessAgentState).
void CountPosture(const RulesConfig& config, const FieldModel& field, const Eigen::Vector3d& torso,
                  PlayerCounters& c) {
  const bool in_field = std::abs(torso.y()) < field.half_width_m() + config.fallen_y_margin_m;
  if (torso.z() < config.not_standing_height_m && in_field) {
    ++c.not_standing_cycles;
    c.standing_cycles = 0;
  }
  if (torso.z() < config.ground_height_m && in_field) ++c.ground_cycles;
  if (torso.z() >= config.not_standing_height_m) {
    ++c.standing_cycles;
    c.ground_cycles = 0;
  }
  if (c.standing_cycles > Cycles(config.standing_reset_s)) c.not_standing_cycles = 0;
}

TeamTable Tabulate(Work& w, Side side) {
  TeamTable t;
  t.ball_dist.fill(1000.0);
  t.goal_dist.fill(1000.0);
  const Eigen::Vector2d goal(side == Side::kLeft ? -w.field.half_length_m()
                                                 : w.field.half_length_m(),
                             0.0);
  const Eigen::AlignedBox2d area = PenaltyArea(w.field, side);
  for (const auto& robot : w.robots) {
    if (robot.player.side != side) continue;
    const int u = robot.player.unum;
    const Eigen::Vector2d p = robot.torso_m.head<2>();
    t.ball_dist[u] = (p - w.ball.head<2>()).norm();
    t.goal_dist[u] = (p - goal).norm();
    t.closest_m = std::min(t.closest_m, t.ball_dist[u]);
    PlayerCounters& c = w.s.Counters(robot.player);
    c.prev_inside_own_area = c.inside_own_area;
    c.inside_own_area = area.contains(p);
    if (c.inside_own_area) {
      ++t.inside_own_area;
      if (u == kGoalieUnum) t.goal_dist[u] = 0.0;  // the goalie is not moved from its area
    }
    CountPosture(w.config, w.field, robot.torso_m, c);
  }
  Rank(t.ball_dist, t.ball_rank);
  Rank(t.goal_dist, t.goal_rank);
  return t;
}

using OffenceTable = std::array<std::array<std::optional<Offence>, kMaxUnum + 1>, 2>;

/// One team's positional and fallen offences (AnalyseFaults); the first that applies counts.
void AnalyseFaults(Work& w, Side side, const TeamTable& own, const TeamTable& opp,
                   OffenceTable& offences) {
  const RulesConfig& k = w.config;
  const PlayerCounters& goalie = w.s.Counters(PlayerId{side, kGoalieUnum});
  for (int u = 1; u <= kMaxUnum; ++u) {
    PlayerCounters& c = w.s.Counters(PlayerId{side, u});
    const bool field_player = u != kGoalieUnum;
    const bool crowded = field_player && opp.closest_m < k.min_opp_distance_m;
    std::optional<Offence> offence;
    if (crowded && own.ball_dist[u] <= k.min_3pl_distance_m + 0.01 && own.ball_rank[u] == 3) {
      offence = Offence::kCrowding;
    } else if (crowded && own.ball_dist[u] <= k.min_2pl_distance_m + 0.01 &&
               own.ball_rank[u] == 2) {
      offence = Offence::kCrowding;
    } else if (own.inside_own_area > k.max_players_in_own_area && field_player &&
               c.inside_own_area &&
               (!c.prev_inside_own_area ||
                (!goalie.prev_inside_own_area && goalie.inside_own_area &&
                 own.goal_rank[u] == k.max_players_in_own_area + 1))) {
      offence = Offence::kIllegalDefence;
    } else if (field_player && c.ground_cycles > Cycles(k.ground_max_s)) {
      offence = Offence::kFallenGround;
    } else if (field_player && c.not_standing_cycles > Cycles(k.not_standing_max_s)) {
      offence = Offence::kNotStanding;
    } else if (!field_player && c.ground_cycles > Cycles(k.goalie_ground_max_s)) {
      offence = Offence::kFallenGround;
    } else if (!field_player && c.not_standing_cycles > Cycles(k.goalie_not_standing_max_s)) {
      offence = Offence::kNotStanding;
    }
    if (offence) {
      ++c.fault_cycles;
      offences[SideIndex(side)][u] = offence;
    } else {
      c.fault_cycles = 0;
    }
  }
}

/// Touch groups (AnalyseTouchGroups with the June 2011 fix): the connected components of this
/// step's robot contacts. A robot that was alone in the previous step and is now in a group
/// larger than the limit is moved, unless opponents outnumber its team there: then the last
/// opponent is. A punished robot leaves the group, so at most the excess is punished.
void AnalyseTouchGroups(Work& w, const RulesObservations& obs, bool judge,
                        OffenceTable& offences) {
  const int n = static_cast<int>(w.robots.size());
  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto index_of = [&](const PlayerId& p) {
    for (int i = 0; i < n; ++i)
      if (w.robots[i].player == p) return i;
    return -1;
  };
  for (const auto& [a, b] : obs.robot_contacts) {
    const int ia = index_of(a), ib = index_of(b);
    if (ia >= 0 && ib >= 0) parent[find(ia)] = find(ib);
  }
  std::vector<std::set<PlayerId>> groups(n);
  std::vector<int> group_of(n);
  for (int i = 0; i < n; ++i) {
    group_of[i] = find(i);
    groups[group_of[i]].insert(w.robots[i].player);
  }

  if (judge && w.config.touch_group_rule) {
    const size_t limit = static_cast<size_t>(w.config.max_touch_group_size);
    for (const Side side : {Side::kLeft, Side::kRight}) {
      std::vector<int> order;
      for (int i = 0; i < n; ++i)
        if (w.robots[i].player.side == side) order.push_back(i);
      for (size_t i = order.size(); i > 1; --i)  // SimSpark shuffled the team's agents
        std::swap(order[i - 1], order[w.rng.Below(i)]);
      for (const int i : order) {
        const PlayerId me = w.robots[i].player;
        std::set<PlayerId>& group = groups[group_of[i]];
        if (w.s.Counters(me).prev_touch_group_size != 1 || group.size() <= limit) continue;
        size_t mates = 0;
        std::optional<PlayerId> last_opponent;
        for (const auto& p : group) {
          if (p.side == side) ++mates;
          else last_opponent = p;
        }
        const PlayerId punished = mates >= group.size() - mates ? me : *last_opponent;
        ++w.s.Counters(punished).fault_cycles;
        auto& slot = offences[SideIndex(punished.side)][punished.unum];
        if (!slot) slot = Offence::kTouchGroup;
        group.erase(punished);
      }
    }
  }
  for (auto& side : w.s.counters)
    for (auto& c : side) c.prev_touch_group_size = 1;
  for (int i = 0; i < n; ++i)
    w.s.Counters(w.robots[i].player).prev_touch_group_size =
        static_cast<int>(groups[group_of[i]].size());
}

void AutomaticReferee(Work& w, PlayMode mode, const RulesObservations& obs) {
  if (mode == PlayMode::kBeforeKickOff) {
    for (auto& side : w.s.counters)
      for (auto& c : side) ResetCounters(c);
    OffenceTable ignored{};
    AnalyseTouchGroups(w, obs, false, ignored);
    return;
  }
  const TeamTable left = Tabulate(w, Side::kLeft), right = Tabulate(w, Side::kRight);
  OffenceTable offences{};
  AnalyseFaults(w, Side::kLeft, left, right, offences);
  AnalyseFaults(w, Side::kRight, right, left, offences);
  AnalyseTouchGroups(w, obs, true, offences);
  // 2011: only in PlayOn, which leaves the agents time to sort it out themselves.
  if (w.config.referee_moves_in_play_on_only && mode != PlayMode::kPlayOn) return;
  for (const Side side : {Side::kLeft, Side::kRight}) {
    for (auto& robot : w.robots) {
      if (robot.player.side != side) continue;
      PlayerCounters& c = w.s.Counters(robot.player);
      if (c.fault_cycles <= 0) continue;  // MaxFaultTime 0: moved on the first offence cycle
      const Eigen::Vector3d target = RepositionOutside(w.config, w.field, robot.player, w.ball);
      w.MoveRobot(robot, target, MoveReason::kReferee);
      const auto offence = offences[SideIndex(side)][robot.player.unum];
      w.Event(EventKind::kOffence, mode, side, robot.player,
              offence.value_or(Offence::kTouchGroup), target);
      ResetCounters(c);
    }
  }
}

}  // namespace

// --- public --------------------------------------------------------------------------------

PlayerCounters& GameState::Counters(PlayerId player) {
  HOLOWALK_CHECK(player.unum >= 1 && player.unum <= kMaxUnum, "unum {}", player.unum);
  return counters[SideIndex(player.side)][player.unum];
}

const PlayerCounters& GameState::Counters(PlayerId player) const {
  HOLOWALK_CHECK(player.unum >= 1 && player.unum <= kMaxUnum, "unum {}", player.unum);
  return counters[SideIndex(player.side)][player.unum];
}

std::string_view MoveReasonName(MoveReason reason) {
  switch (reason) {
    case MoveReason::kBeforeKickOffClear: return "before_kick_off_clear";
    case MoveReason::kKickOffClear: return "kick_off_clear";
    case MoveReason::kFreeKickClear: return "free_kick_clear";
    case MoveReason::kGoalKickClear: return "goal_kick_clear";
    case MoveReason::kDropBallClear: return "drop_ball_clear";
    case MoveReason::kReferee: return "referee";
  }
  return "?";
}

std::string_view OffenceName(Offence offence) {
  switch (offence) {
    case Offence::kCrowding: return "crowding";
    case Offence::kIllegalDefence: return "illegal_defence";
    case Offence::kFallenGround: return "fallen_ground";
    case Offence::kNotStanding: return "not_standing";
    case Offence::kTouchGroup: return "touch_group";
  }
  return "?";
}

std::string_view EventKindName(EventKind kind) {
  switch (kind) {
    case EventKind::kModeChange: return "mode_change";
    case EventKind::kGoal: return "goal";
    case EventKind::kBallOut: return "ball_out";
    case EventKind::kDropBall: return "drop_ball";
    case EventKind::kHalfTime: return "half_time";
    case EventKind::kGameOver: return "game_over";
    case EventKind::kOffence: return "offence";
  }
  return "?";
}

GameState InitialGameState(const FieldModel& field) {
  GameState s;
  s.last_valid_ball_m = Eigen::Vector3d(0, 0, field.ball_radius_m);
  s.free_kick_m = s.last_valid_ball_m;
  return s;
}

uint64_t HashGameState(const GameState& s) {
  core::Hasher h;
  auto add_int = [&](int64_t v) { h.Add(static_cast<uint64_t>(v)); };
  auto add_vec = [&](const Eigen::Vector3d& v) { h.Add(v.x()).Add(v.y()).Add(v.z()); };
  add_int(s.cycle);
  add_int(s.game_cycles);
  add_int(s.half);
  add_int(static_cast<int>(s.play_mode));
  add_int(s.mode_start_cycle);
  add_int(s.score_left);
  add_int(s.score_right);
  add_int(s.last_touch ? 1 : 0);
  if (s.last_touch) {
    add_int(SideIndex(s.last_touch->player.side));
    add_int(s.last_touch->player.unum);
    add_int(s.last_touch->cycle);
  }
  add_vec(s.last_valid_ball_m);
  add_vec(s.free_kick_m);
  for (const auto& side : s.counters) {
    for (const auto& c : side) {
      add_int(c.not_standing_cycles);
      add_int(c.ground_cycles);
      add_int(c.standing_cycles);
      add_int(c.inside_own_area);
      add_int(c.prev_inside_own_area);
      add_int(c.fault_cycles);
      add_int(c.prev_touch_group_size);
    }
  }
  return h.digest();
}

RulesStep StepRules(const RulesConfig& config, const FieldModel& field, const GameState& state,
                    const RulesObservations& obs, core::Rng& rng) {
  Work w{config, field, rng, state, obs.robots, obs.ball_m, obs.ball_velocity_m_s, {}};
  for (auto& robot : w.robots) {
    HOLOWALK_CHECK(robot.player.unum >= 1 && robot.player.unum <= kMaxUnum,
                   "robot unum {} (accepted 1..{})", robot.player.unum, kMaxUnum);
    if (robot.bounds_m.isEmpty()) robot.bounds_m = BoundsAround(robot.torso_m);
  }
  // The clock (GameStateAspect::UpdateTime) and the ball's bookkeeping (BallStateAspect).
  ++w.s.cycle;
  if (state.play_mode != PlayMode::kBeforeKickOff && state.play_mode != PlayMode::kGameOver)
    ++w.s.game_cycles;
  if (!obs.ball_touchers.empty()) w.s.last_touch = TouchRecord{obs.ball_touchers.back(), w.s.cycle};
  if (BallOnField(field, w.ball)) w.s.last_valid_ball_m = w.ball;

  CheckTime(w);
  const PlayMode mode = w.s.play_mode;
  switch (mode) {
    case PlayMode::kBeforeKickOff: UpdateBeforeKickOff(w); break;
    case PlayMode::kKickOffLeft: UpdateKickOff(w, agent::Side::kLeft); break;
    case PlayMode::kKickOffRight: UpdateKickOff(w, agent::Side::kRight); break;
    case PlayMode::kPlayOn: UpdatePlayOn(w); break;
    case PlayMode::kKickInLeft:
    case PlayMode::kCornerKickLeft: UpdateFreeKick(w, agent::Side::kLeft); break;
    case PlayMode::kKickInRight:
    case PlayMode::kCornerKickRight: UpdateFreeKick(w, agent::Side::kRight); break;
    case PlayMode::kGoalKickLeft: UpdateGoalKick(w, agent::Side::kLeft); break;
    case PlayMode::kGoalKickRight: UpdateGoalKick(w, agent::Side::kRight); break;
    case PlayMode::kGoalLeft:
    case PlayMode::kGoalRight: UpdateGoal(w); break;
    case PlayMode::kGameOver:
    // Offside and free kicks: the 2011 server never entered them by itself.
    case PlayMode::kOffsideLeft:
    case PlayMode::kOffsideRight:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kFreeKickRight: break;
  }
  AutomaticReferee(w, mode, obs);
  w.out.next = w.s;
  return w.out;
}

GameState KickOff(const GameState& state, agent::Side side) {
  GameState s = state;
  const PlayMode mode = side == Side::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight;
  if (s.play_mode != mode) {
    s.play_mode = mode;
    s.mode_start_cycle = s.cycle;
  }
  return s;
}

agent::Side AutomaticKickOffSide(const GameState& state) {
  return state.half == 1 ? Side::kLeft : Side::kRight;
}

bool BeamAllowed(agent::PlayMode mode) {
  return mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft ||
         mode == PlayMode::kGoalRight;
}

std::optional<BeamTarget> ResolveBeam(const RulesConfig& config, const FieldModel& field,
                                      agent::PlayMode mode, agent::Side side,
                                      const agent::Beam& beam) {
  if (!BeamAllowed(mode)) return std::nullopt;
  if (!std::isfinite(beam.x_m) || !std::isfinite(beam.y_m) || !std::isfinite(beam.rot_deg))
    return std::nullopt;
  double x = std::clamp(beam.x_m, -field.half_length_m(), 0.0);
  double y = std::clamp(beam.y_m, -field.half_width_m(), field.half_width_m());
  double heading = beam.rot_deg * std::numbers::pi / 180.0;
  if (side == Side::kRight) {
    x = -x;
    y = -y;
    heading += std::numbers::pi;
  }
  BeamTarget target;
  target.torso_m = Eigen::Vector3d(x, y, config.agent_radius_m);
  target.heading_rad = NormaliseAngle(heading);
  target.model_yaw_rad = NormaliseAngle(heading - std::numbers::pi / 2);
  return target;
}

Eigen::AlignedBox3d RobotBounds(const RobotReadings& readings, double pad_m) {
  Eigen::AlignedBox3d box(readings.torso_pose.translation());
  for (const auto& p : readings.part_positions_m) box.extend(p);
  box.min().array() -= pad_m;
  box.max().array() += pad_m;
  return box;
}

Eigen::AlignedBox3d BoundsAround(const Eigen::Vector3d& torso_m, double half_x_m,
                                 double half_y_m) {
  return Eigen::AlignedBox3d(Eigen::Vector3d(torso_m.x() - half_x_m, torso_m.y() - half_y_m, 0.0),
                             Eigen::Vector3d(torso_m.x() + half_x_m, torso_m.y() + half_y_m,
                                             std::max(torso_m.z() + 0.15, 0.05)));
}

bool BallOnField(const FieldModel& field, const Eigen::Vector3d& ball_m) {
  const double r = field.ball_radius_m;
  return std::abs(ball_m.x()) < field.half_length_m() + r + 0.001 &&
         std::abs(ball_m.y()) < field.half_width_m() + r + 0.001;
}

std::optional<agent::Side> GoalEntered(const FieldModel& field, const Eigen::Vector3d& ball_m,
                                       const Eigen::Vector3d& ball_velocity_m_s) {
  const double r = field.ball_radius_m, l2 = field.half_length_m();
  // The goal sensor: a box of the goal less one ball diameter in depth and width, spanning
  // the goal height; it reports the ball when the ball touches it (goal.rsg RecorderHandler).
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const double s = side == Side::kLeft ? -1.0 : 1.0;
    const double x0 = s * (l2 + r), x1 = s * (l2 + field.goal_depth_m - r);
    const double hw = field.goal_width_m / 2 - r;
    const Eigen::AlignedBox3d sensor(Eigen::Vector3d(std::min(x0, x1), -hw, 0.0),
                                     Eigen::Vector3d(std::max(x0, x1), hw, field.goal_height_m));
    if (sensor.squaredExteriorDistance(ball_m) <= r * r) return side;
  }
  // The analytic check for a missed sensor report, with the May 2011 fix: the ball must be
  // wholly over the goal line, must have been inside a second ago, and its path must have
  // crossed the goal line between the posts and under the goal height.
  const double line = l2 + r;
  const double beyond = std::abs(ball_m.x()) - line;
  if (beyond < 0) return std::nullopt;
  if (std::abs(ball_m.x() - ball_velocity_m_s.x() * 1.0) > line) return std::nullopt;
  Eigen::Vector3d crossing = ball_m;
  if (ball_velocity_m_s.x() != 0.0)
    crossing = ball_m - ball_velocity_m_s * (beyond / std::abs(ball_velocity_m_s.x()));
  if (std::abs(crossing.y()) < field.goal_width_m / 2 && crossing.z() < field.goal_height_m)
    return ball_m.x() < 0 ? Side::kLeft : Side::kRight;
  return std::nullopt;
}

Eigen::AlignedBox2d PenaltyArea(const FieldModel& field, agent::Side side) {
  const double l2 = field.half_length_m(), hw = field.penalty_width_m / 2;
  return side == Side::kLeft
             ? Eigen::AlignedBox2d(Eigen::Vector2d(-l2, -hw),
                                   Eigen::Vector2d(-l2 + field.penalty_depth_m, hw))
             : Eigen::AlignedBox2d(Eigen::Vector2d(l2 - field.penalty_depth_m, -hw),
                                   Eigen::Vector2d(l2, hw));
}

Eigen::Vector3d RepositionOutside(const RulesConfig& config, const FieldModel& field,
                                  PlayerId player, const Eigen::Vector3d& ball_m) {
  const double x_sign = player.side == Side::kLeft ? -1.0 : 1.0;
  const double y_sign = ball_m.y() < 0 ? 1.0 : -1.0;  // the touch line away from the ball
  return Eigen::Vector3d(x_sign * config.reposition_x_step_m * (7 - player.unum),
                         y_sign * (field.half_width_m() + config.reposition_y_margin_m),
                         config.reposition_z_m);
}

}  // namespace referee
