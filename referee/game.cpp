#include "referee/game.h"

#include "referee/limits.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "agent/set_role_reporter.h"
#include "core/error.h"
#include "core/hash.h"

namespace referee {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

size_t SideIndex(agent::Side side) { return side == agent::Side::kLeft ? 0 : 1; }

const char* SideName(agent::Side side) { return side == agent::Side::kLeft ? "left" : "right"; }

// Times the agent's Think into a shared counter.
class TimedAgent : public agent::Agent, public agent::SetRoleReporter {
 public:
  TimedAgent(std::unique_ptr<agent::Agent> inner, double* seconds)
      : inner_(std::move(inner)), seconds_(seconds) {}
  agent::Action Think(const agent::Percept& percept) override {
    const auto start = Clock::now();
    agent::Action action = inner_->Think(percept);
    *seconds_ += Seconds(Clock::now() - start);
    return action;
  }
  int SetRoleInUse() const override {
    const auto* r = dynamic_cast<const agent::SetRoleReporter*>(inner_.get());
    return r ? r->SetRoleInUse() : -1;
  }

 private:
  std::unique_ptr<agent::Agent> inner_;
  double* seconds_;
};

}  // namespace

RulesAdapter::RulesAdapter(RulesConfig config, FieldModel field, uint64_t run_seed)
    : config_(std::move(config)),
      field_(std::move(field)),
      rng_(core::DeriveSeed(run_seed, "referee")),
      state_(InitialGameState(field_)) {}

RulesObservations RulesAdapter::Observe(const World& world) {
  RulesObservations obs;
  const BallState ball = world.Ball();
  obs.ball_m = ball.position_m;
  obs.ball_velocity_m_s = ball.velocity_m_s;
  const int n = world.num_robots();
  obs.robots.reserve(static_cast<size_t>(n));
  auto player = [&](RobotId id) { return PlayerId{world.side(id), world.unum(id)}; };
  for (int i = 0; i < n; ++i) {
    const RobotId id{i};
    const RobotReadings& r = world.Readings(id);
    RobotObservation o;
    o.player = player(id);
    o.torso_m = r.torso_pose.translation();
    o.up_axis = r.torso_pose.linear().col(2);
    o.bounds_m = RobotBounds(r);
    obs.robots.push_back(o);
  }
  for (const RobotId id : world.BallTouchers()) obs.ball_touchers.push_back(player(id));
  for (const auto& [a, b] : world.RobotContacts()) obs.robot_contacts.emplace_back(player(a), player(b));
  return obs;
}

void RulesAdapter::Apply(World& world, const RulesStep& step) {
  if (step.ball_m) world.SetBall(*step.ball_m, Eigen::Vector3d::Zero());
  for (const RobotMove& move : step.moves) {
    const auto id = world.FindRobot(move.player.side, move.player.unum);
    if (!id) continue;
    // SimSpark's MoveAgent: a rigid translation of the torso to the new place, orientation and
    // joints kept (a fallen robot stays fallen).
    world.TranslateRobot(*id, move.torso_m - world.Readings(*id).torso_pose.translation());
  }
}

void RulesAdapter::AfterStep(World& world, GameStatus& status) {
  const auto start = Clock::now();
  const RulesObservations obs = Observe(world);
  RulesStep step = StepRules(config_, field_, state_, obs, rng_);
  Apply(world, step);
  // The rules hold the ball every cycle before a kick-off and while a free kick waits (as
  // SimSpark's do); a placement is a hold that moved it (by more than a millimetre).
  if (step.ball_m && (*step.ball_m - obs.ball_m).norm() > 1e-3) ++tally_.ball_placements;
  for (const RobotMove& move : step.moves) ++tally_.moves[std::string(MoveReasonName(move.reason))];
  for (const RulesEvent& e : step.events) {
    switch (e.kind) {
      case EventKind::kBallOut: ++tally_.restarts[std::string(agent::PlayModeName(e.mode))]; break;
      case EventKind::kOffence:
        if (e.offence) ++tally_.offences[std::string(OffenceName(*e.offence))];
        break;
      case EventKind::kDropBall: ++tally_.drop_balls; break;
      case EventKind::kGoal:
        if (e.side) goals_.push_back({e.game_time_s, *e.side, e.player});
        break;
      default: break;
    }
  }
  last_events_ = std::move(step.events);
  last_moves_ = std::move(step.moves);
  state_ = std::move(step.next);
  status.play_mode = state_.play_mode;
  status.game_time_s = state_.game_time_s();
  wall_s_ += Seconds(Clock::now() - start);
}

bool RulesAdapter::AllowBeam(const World& /*world*/, const GameStatus& /*status*/,
                             RobotId /*robot*/) const {
  return BeamAllowed(state_.play_mode);
}

RobotPose InitialPlacement(const FieldModel& field, agent::Side side, int unum) {
  // SimSpark: (-L/2 + 0.8, W/2 - 0.8), each next player 1.2 m further in -y, wrapping in x.
  const double y_start = field.half_width_m() - 0.8;
  const int per_column = std::max(1, static_cast<int>(std::floor(2 * y_start / 1.2)) + 1);
  const int i = std::max(0, unum - 1);
  double x = -field.half_length_m() + 0.8 + 1.2 * (i / per_column);
  double y = y_start - 1.2 * (i % per_column);
  double heading = 0.0;
  if (side == agent::Side::kRight) {
    x = -x;
    y = -y;
    heading = std::numbers::pi;
  }
  RobotPose pose;
  pose.torso_position_m = Eigen::Vector3d(x, y, RobotPose::kBeamTorsoHeightM);
  pose.heading_rad = heading;
  return pose;
}

GameResult RunGame(const GameConfig& config, const TeamSetup& left, const TeamSetup& right) {
  if (auto p = core::RangeProblem("half length", config.half_seconds, kHalfSecondsRange))
    throw core::UsageError("{}", *p);
  if (config.team_size < 1 || config.team_size > kMaxUnum)
    throw core::UsageError("team size {} is outside 1..{}", config.team_size, kMaxUnum);
  if (left.team_name == right.team_name)
    throw core::UsageError("both teams are named `{}`; vision tells teams apart by name",
                           left.team_name);
  const auto wall_start = Clock::now();
  GameResult result;

  SimulationConfig sim_config;
  sim_config.field = config.field;
  sim_config.profile = config.profile;
  sim_config.seed = config.seed;
  sim_config.protocol = SimulationProtocol::kGame;
  Simulation sim(sim_config);

  RulesConfig rules_config = config.rules;
  rules_config.half_time_s = config.half_seconds;
  RulesAdapter rules(rules_config, config.field, config.seed);
  sim.SetRules(&rules);

  GameTelemetry& t = result.telemetry;
  for (const TeamSetup* team : {&left, &right}) {
    const agent::Side side = team == &left ? agent::Side::kLeft : agent::Side::kRight;
    for (int unum = 1; unum <= config.team_size; ++unum) {
      const uint64_t seed =
          core::DeriveSeed(config.seed, fmt::format("agent/{}/{}", SideName(side), unum));
      auto inner = team->make_agent(side, unum, seed);
      HOLOWALK_CHECK(inner != nullptr, "no agent for {} {}", SideName(side), unum);
      sim.AddRobot(RobotSetup{team->team_name, side, unum, InitialPlacement(config.field, side, unum)},
                   std::make_unique<TimedAgent>(std::move(inner), &t.agents_s));
    }
  }

  const double limit_s = config.max_simulated_s > 0 ? config.max_simulated_s
                                                    : 2 * config.half_seconds + 60.0;
  const auto max_cycles = static_cast<int64_t>(std::llround(limit_s / World::kStepS));
  std::vector<bool> fallen(static_cast<size_t>(sim.num_robots()), false);
  const auto loop_start = Clock::now();
  try {
    for (int64_t c = 0; c < max_cycles; ++c) {
      if (rules.state().play_mode == agent::PlayMode::kGameOver) break;
      sim.Cycle();
      // Telemetry from the world (not from the agents).
      const World& world = sim.world();
      for (int i = 0; i < sim.num_robots(); ++i) {
        const RobotId id{i};
        const RobotReadings& r = world.Readings(id);
        const bool now = IsFallen(r);
        TeamTelemetry& team = t.teams[SideIndex(world.side(id))];
        if (now && !fallen[static_cast<size_t>(i)]) {
          ++team.falls;
          const Eigen::Vector2d at = r.torso_pose.translation().head<2>();
          double nearest_m = std::numeric_limits<double>::infinity();
          for (int j = 0; j < sim.num_robots(); ++j)
            if (j != i)
              nearest_m = std::min(
                  nearest_m, (world.Readings(RobotId{j}).torso_pose.translation().head<2>() - at).norm());
          if (nearest_m <= kFallContactRadiusM) ++team.falls_near_robot;
          if ((world.Ball().position_m.head<2>() - at).norm() <= kFallBallRadiusM) ++team.falls_near_ball;
        }
        if (now) team.time_fallen_s += World::kStepS;
        fallen[static_cast<size_t>(i)] = now;
      }
      const GameState& s = rules.state();
      if (s.play_mode == agent::PlayMode::kPlayOn && s.last_touch)
        t.teams[SideIndex(s.last_touch->player.side)].possession_s += World::kStepS;
      if (config.observer) config.observer(sim, rules);
    }
  } catch (const core::Error& e) {
    if (e.kind() != core::ErrorKind::kPhysics) throw;
    result.aborted = true;
    result.error = e.what();
  }
  t.loop_s = Seconds(Clock::now() - loop_start);
  t.rules_s = rules.wall_s();
  t.physics_s = std::max(0.0, t.loop_s - t.agents_s - t.rules_s);

  const GameState& s = rules.state();
  result.score_left = s.score_left;
  result.score_right = s.score_right;
  result.simulated_s = sim.world().time_s();
  result.game_time_s = s.game_time_s();
  result.world_hash = sim.world().StateHash();
  result.result_hash = core::Hasher()
                           .Add(result.world_hash)
                           .Add(HashGameState(s))
                           .Add(static_cast<uint64_t>(s.score_left))
                           .Add(static_cast<uint64_t>(s.score_right))
                           .digest();
  t.rules = rules.tally();
  t.goals = rules.goals();
  result.wall_s = Seconds(Clock::now() - wall_start);
  return result;
}

}  // namespace referee
