#include "app/server_speed.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "agent/walk/trajectories.h"
#include "agent/walker.h"
#include "core/error.h"
#include "protocols/single_robot.h"
#include "simspark/effectors.h"
#include "simspark/monitor_client.h"
#include "simspark/perceptors.h"
#include "simspark/sexp.h"
#include "simspark/trainer.h"

namespace app {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kCycleS = 0.02;
constexpr double kClockSlackS = 1e-3;  ///< the ports print time with 2 (agent) or 6 digits

double WrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

/// A robot on the agent port, stepped by the caller: Next() is the percept of the cycle just
/// simulated, Reply() the action for it.
class AgentPort {
 public:
  AgentPort(const ServerSpeedConfig& config)
      : config_(config), c_(simspark::Connection::Open(config.agent_port, config.timeout_s)) {
    c_.Send(simspark::WriteScene(simspark::Scene{}));
    Receive();  // the first percept comes before init
    c_.Send(simspark::WriteInit(config.unum, config.team) + (config.sync ? "(syn)" : ""));
  }

  agent::Percept Next() { return tracker_.Complete(Receive()); }
  void Reply(const agent::Action& action) {
    c_.Send(simspark::WriteEffectors(action, config_.sync));
  }
  std::optional<agent::Side> side() const { return tracker_.side(); }
  std::optional<int> unum() const { return tracker_.unum(); }

 private:
  simspark::PerceptorMessage Receive() {
    auto m = c_.Receive(config_.timeout_s);
    if (!m)
      throw core::RuntimeError("{} sent no percept for {:g} s; is the server in sync mode and "
                               "still running?",
                               c_.peer(), config_.timeout_s);
    return simspark::ReadPerceptors(*m);
  }

  ServerSpeedConfig config_;
  simspark::Connection c_;
  simspark::PerceptTracker tracker_;
};

/// The true torso pose at a monitor message.
struct TruthSample {
  double time_s = 0;
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
};

}  // namespace

struct ServerSpeedSession::State {
  ServerSpeedConfig config;
  // The monitor connects first: a sync-mode server with an agent connected waits for that
  // agent's (syn) before it accepts a monitor, so connecting it second can deadlock.
  simspark::MonitorClient monitor;
  AgentPort agent;
  agent::Side side = agent::Side::kLeft;
  int unum = 0;
  int last_full = 0;
  int last_updates = -1;

  explicit State(const ServerSpeedConfig& c)
      : config(c), monitor(simspark::MonitorClient::Open(c.monitor_port, c.timeout_s)), agent(c) {}

  /// One cycle: the percept, the walker's action (or standing still before it exists).
  agent::Percept Cycle(agent::Walker* walker) {
    const agent::Percept p = agent.Next();
    monitor.Poll();
    agent.Reply(walker ? walker->Think(p) : agent::Action{});
    return p;
  }

  /// The robot's true pose if a monitor message came since the last call.
  std::optional<TruthSample> NewSample() {
    const auto& s = monitor.scene();
    if (s.full_descriptions() == last_full && s.updates() == last_updates) return std::nullopt;
    last_full = s.full_descriptions();
    last_updates = s.updates();
    const auto robot = s.FindRobot(side, unum);
    if (!robot)
      throw core::RuntimeError("the monitor stream of {} shows no robot {} of the {} team",
                               monitor.server().str(), unum,
                               side == agent::Side::kLeft ? "left" : "right");
    return TruthSample{s.game().time_s, robot->torso};
  }
};

ServerSpeedSession::ServerSpeedSession(const ServerSpeedConfig& config)
    : state_(std::make_unique<State>(config)) {
  // The server names the side and number in the first GS after init.
  for (int i = 0; i < 50 && !(state_->agent.side() && state_->agent.unum()); ++i)
    state_->Cycle(nullptr);
  if (!state_->agent.side() || !state_->agent.unum())
    throw core::RuntimeError("{} did not give the robot a side and number after init",
                             config.agent_port.str());
  state_->side = *state_->agent.side();
  state_->unum = *state_->agent.unum();
}

ServerSpeedSession::~ServerSpeedSession() = default;

std::string ServerSpeedSession::ServerDescription() const {
  const auto& p = state_->monitor.scene().game().parameters;
  const auto length = p.find("FieldLength"), width = p.find("FieldWidth");
  return fmt::format("{} (monitor {}, field {:g} x {:g} m)", state_->config.agent_port.str(),
                     state_->config.monitor_port.str(),
                     length == p.end() ? 0.0 : length->second,
                     width == p.end() ? 0.0 : width->second);
}

protocols::SpeedTrialResult ServerSpeedSession::RunTrial(const protocols::SpeedTrialConfig& trial,
                                                       const agent::walk::WalkParams& walk) {
  const auto wall_start = std::chrono::steady_clock::now();
  State& s = *state_;
  protocols::SpeedTrialResult result;
  result.seed = trial.seed;
  result.direction_deg = trial.direction_deg;

  // Placement: the trainer's move puts the torso upright at the start pose with every body at
  // rest; the ball goes 1 m inside the touch line on the far side of the field.
  const referee::RobotPose pose = protocols::JitteredCentrePose(
      trial.seed, "speed/start-jitter", trial.jitter_position_m, trial.jitter_heading_deg);
  const auto& params = s.monitor.scene().game().parameters;
  const double half_width =
      params.count("FieldWidth") ? params.at("FieldWidth") / 2.0 : 7.0;
  s.monitor.Send(std::vector<simspark::TrainerCommand>{
      simspark::TimeCommand{0.0}, simspark::PlayModeCommand{"PlayOn"},
      simspark::BallCommand{Eigen::Vector3d(0, -(half_width - 1.0), 0.042),
                            Eigen::Vector3d::Zero()},
      simspark::MoveAgent(s.unum, s.side, pose.torso_position_m, pose.heading_rad / kDegToRad)});

  agent::Walker walker(walk);
  walker.Stand();
  const auto stand_cycles = static_cast<int64_t>(std::llround(trial.stand_s / kCycleS));
  const auto walk_cycles = static_cast<int64_t>(std::llround(trial.walk_s / kCycleS));

  bool was_fallen = false;
  std::optional<TruthSample> last;
  auto track = [&](const TruthSample& t) {
    const bool fallen = referee::IsFallen(t.torso.translation().z(),
                                          simspark::TorsoUprightness(t.torso));
    if (fallen && !was_fallen) ++result.falls;
    if (fallen && last) result.time_fallen_s += t.time_s - last->time_s;
    was_fallen = fallen;
    last = t;
  };

  // The placement lands with the first percept whose game clock restarted.
  agent::Percept p = s.Cycle(&walker);
  for (int i = 0; i < 25 && p.game_time_s > 0.1; ++i) p = s.Cycle(&walker);
  // Monitor messages from before the clock was set back are not this trial's.
  auto sample = [&]() -> std::optional<TruthSample> {
    auto t = s.NewSample();
    if (t && t->time_s > p.game_time_s + 0.1) return std::nullopt;
    return t;
  };
  for (int64_t i = 0; i < stand_cycles; ++i) {
    p = s.Cycle(&walker);
    if (auto t = sample()) track(*t);
  }
  // The walk starts from the newest true pose (a monitor message at most one cycle old).
  if (!last || last->time_s < p.game_time_s - kCycleS - kClockSlackS) {
    for (int i = 0; i < 10 && (!last || last->time_s < p.game_time_s - kClockSlackS); ++i)
      if (s.monitor.Wait(1.0))
        if (auto t = sample()) track(*t);
  }
  if (!last) throw core::RuntimeError("no monitor message during the stand phase");
  const TruthSample start = *last;
  const double start_heading = simspark::TorsoHeadingRad(start.torso);

  agent::WalkCommand command;
  if (trial.turn) {
    command.turn_deg = walk.max_step_turn_rad / kDegToRad;
  } else {
    const auto step = agent::walk::DirectionalStep(walk, trial.direction_deg);
    command.forward_mm = step.x_mm;
    command.left_mm = step.y_mm;
  }
  walker.SetCommand(command);
  const double d_world = start_heading + trial.direction_deg * kDegToRad;
  double previous_heading = start_heading;
  auto steer = [&] {
    const double heading = simspark::TorsoHeadingRad(last->torso);
    const double bearing = WrapPi(d_world - heading);
    agent::TargetCommand target;
    target.x_m = 10.0 * std::cos(bearing);
    target.y_m = 10.0 * std::sin(bearing);
    target.heading_deg = WrapPi(start_heading - heading) / kDegToRad;
    walker.SetTarget(target);
  };
  const double end_time = start.time_s + trial.walk_s;
  for (int64_t i = 0; i < walk_cycles + 10 && last->time_s < end_time - kClockSlackS; ++i) {
    if (trial.hold_heading && !trial.turn) steer();
    p = s.Cycle(&walker);
    if (auto t = sample()) {
      track(*t);
      const double heading = simspark::TorsoHeadingRad(t->torso);
      result.turned_deg += WrapPi(heading - previous_heading) / kDegToRad;
      previous_heading = heading;
    }
  }
  if (last->time_s < end_time - kClockSlackS)
    throw core::RuntimeError("the monitor stream stopped at game time {:.2f} s before the walk's end "
                             "at {:.2f} s",
                             last->time_s, end_time);
  const Eigen::Vector3d moved = last->torso.translation() - start.torso.translation();
  const Eigen::Vector2d along(std::cos(d_world), std::sin(d_world));
  const Eigen::Vector2d across(-std::sin(d_world), std::cos(d_world));
  result.distance_m = along.dot(moved.head<2>());
  result.drift_m = across.dot(moved.head<2>());
  result.simulated_s = p.game_time_s;
  result.speed_m_s = result.distance_m / trial.walk_s;
  result.turn_rate_deg_s = result.turned_deg / trial.walk_s;
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace app
