#include "referee/replay_recorder.h"

#include <chrono>
#include <cmath>

#include "agent/set_role_reporter.h"
#include "core/error.h"
#include "referee/game.h"
#include "referee/world.h"

namespace referee {

namespace {

// A monotonic clock for the recorder's own intervals: each lasts microseconds, far below the
// scheduler tick that processor-time clocks advance by, and is rarely preempted.
double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Name(std::string_view v) { return std::string(v); }

ReplayEvent RulesEventToReplay(const RulesEvent& e, double time_s) {
  ReplayEvent out;
  out.time_s = time_s;
  out.game_time_s = e.game_time_s;
  switch (e.kind) {
    case EventKind::kModeChange:
      out.kind = "play_mode";
      out.detail = Name(agent::PlayModeName(e.mode));
      break;
    case EventKind::kGoal:
      out.kind = "goal";
      out.side = e.side;
      if (e.player) {
        out.unum = e.player->unum;
        if (e.side && e.player->side != *e.side) out.detail = "own goal";
      }
      break;
    case EventKind::kBallOut:
      out.kind = "ball_out";
      out.detail = Name(agent::PlayModeName(e.mode));
      break;
    case EventKind::kDropBall: out.kind = "drop_ball"; break;
    case EventKind::kHalfTime: out.kind = "half_time"; break;
    case EventKind::kGameOver: out.kind = "game_over"; break;
    case EventKind::kOffence:
      out.kind = "offence";
      if (e.player) {
        out.side = e.player->side;
        out.unum = e.player->unum;
      }
      if (e.offence) out.detail = Name(OffenceName(*e.offence));
      break;
  }
  return out;
}

}  // namespace

std::vector<ReplayEvent> ReplayEventsOf(const std::vector<RulesEvent>& events, double time_s) {
  std::vector<ReplayEvent> out;
  out.reserve(events.size());
  for (const RulesEvent& e : events) out.push_back(RulesEventToReplay(e, time_s));
  return out;
}

ReplayRecorder::ReplayRecorder(double hz, std::string kind) {
  if (!(hz >= kReplayMinHz && hz <= kReplayMaxHz))
    throw core::UsageError("--replay-hz {} is outside {}..{} (frames per simulated second)", hz,
                           kReplayMinHz, kReplayMaxHz);
  stride_ = std::max(1, static_cast<int>(std::lround(1.0 / (hz * World::kStepS))));
  replay_.kind = std::move(kind);
  replay_.hz = 1.0 / (stride_ * World::kStepS);
}

void ReplayRecorder::StartRun(std::string label) {
  if (!replay_.frames.empty()) time_offset_s_ = replay_.frames.back().time_s + stride_ * World::kStepS;
  begun_ = false;
  last_frame_cycle_ = -1;
  pending_run_ = std::move(label);
  has_pending_run_ = true;
}

void ReplayRecorder::Begin(const Simulation& sim) {
  begun_ = true;
  fallen_.assign(static_cast<size_t>(sim.num_robots()), false);
  if (has_pending_run_) {
    replay_.events.push_back({time_offset_s_, time_offset_s_, "run", std::nullopt, 0, pending_run_});
    has_pending_run_ = false;
  }
  if (!replay_.robots.empty()) return;  // a later run of the same robots
  const FieldModel& field = sim.config().field;
  replay_.field = field;
  replay_.ball_radius_m = sim.config().ball_on_field ? field.ball_radius_m : 0.0;
  for (int i = 0; i < sim.num_robots(); ++i) {
    const RobotSetup& s = sim.setup(RobotId{i});
    replay_.robots.push_back({s.side, s.unum, s.team, ""});
  }
}

void ReplayRecorder::TakeFrame(const Simulation& sim, const RulesAdapter* rules) {
  if (!begun_) Begin(sim);
  if (last_frame_cycle_ == sim.cycle()) return;
  last_frame_cycle_ = sim.cycle();
  const World& world = sim.world();
  ReplayFrame f;
  f.time_s = world.time_s() + time_offset_s_;
  f.game_time_s = sim.status().game_time_s + time_offset_s_;
  f.play_mode = sim.status().play_mode;
  if (rules) {
    f.score_left = rules->state().score_left;
    f.score_right = rules->state().score_right;
  }
  f.ball_m = sim.config().ball_on_field ? world.Ball().position_m : Eigen::Vector3d(0, 0, -1);
  f.robots.reserve(static_cast<size_t>(sim.num_robots()));
  for (int i = 0; i < sim.num_robots(); ++i) {
    const RobotReadings& r = world.Readings(RobotId{i});
    ReplayRobotSample s;
    s.torso_m = r.torso_pose.translation();
    s.torso_rotation = Eigen::Quaterniond(r.torso_pose.linear());
    s.joint_rad = r.joint_rad;
    s.fallen = fallen_[static_cast<size_t>(i)];
    const auto* reporter = dynamic_cast<const agent::SetRoleReporter*>(sim.agent(RobotId{i}));
    s.set_role = reporter ? reporter->SetRoleInUse() : -1;
    f.robots.push_back(std::move(s));
  }
  replay_.frames.push_back(std::move(f));
}

void ReplayRecorder::Observe(const Simulation& sim, const RulesAdapter* rules) {
  const double start = NowSeconds();
  if (!begun_) Begin(sim);
  const World& world = sim.world();
  const double t = world.time_s() + time_offset_s_;
  const double game_t = sim.status().game_time_s + time_offset_s_;
  if (rules)
    for (ReplayEvent& e : ReplayEventsOf(rules->last_events(), t)) replay_.events.push_back(std::move(e));
  if (rules)
    for (const RobotMove& m : rules->last_moves())
      replay_.events.push_back({t, game_t, "referee_move", m.player.side,
                                m.player.unum, Name(MoveReasonName(m.reason))});
  for (int i = 0; i < sim.num_robots(); ++i) {
    const RobotReadings& r = world.Readings(RobotId{i});
    const bool now = IsFallen(r);
    if (now != fallen_[static_cast<size_t>(i)])
      replay_.events.push_back({t, game_t, now ? "fall" : "get_up", r.side,
                                r.unum, ""});
    fallen_[static_cast<size_t>(i)] = now;
  }
  if (sim.cycle() % stride_ == 0) TakeFrame(sim, rules);
  cost_s_ += NowSeconds() - start;
}

void ReplayRecorder::AddEvent(const Simulation& sim, std::string kind, std::string detail) {
  if (!begun_) Begin(sim);
  replay_.events.push_back({sim.world().time_s() + time_offset_s_,
                            sim.status().game_time_s + time_offset_s_, std::move(kind),
                            std::nullopt, 0, std::move(detail)});
}

}  // namespace referee
