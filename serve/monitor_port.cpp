#include "serve/monitor_port.h"

#include <sys/socket.h>

#include <cerrno>
#include <cmath>
#include <numbers>
#include <type_traits>

#include <fmt/format.h>

#include "agent/body_pose.h"
#include "simspark/framing.h"
#include "simspark/monitor_log.h"
#include "simspark/sexp.h"

namespace serve {

namespace {

constexpr int kCyclesPerMonitorMessage = 2;     ///< SimSpark's $monitorStep 0.04 s
constexpr size_t kPauseBytes = size_t{1} << 20;  ///< waiting for a monitor that does not read
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kCycleS = 0.02;

std::optional<agent::Side> SideOf(simspark::TrainerTeam team) {
  if (team == simspark::TrainerTeam::kLeft) return agent::Side::kLeft;
  if (team == simspark::TrainerTeam::kRight) return agent::Side::kRight;
  return std::nullopt;
}

/// The monitor header's parameters for the session's field and rules.
simspark::MonitorParameters ParametersOf(const ServeConfig& config) {
  const referee::FieldModel& f = config.field;
  return {{"FieldLength", f.length_m},
          {"FieldWidth", f.width_m},
          {"FieldHeight", 40.0},
          {"GoalWidth", f.goal_width_m},
          {"GoalDepth", f.goal_depth_m},
          {"GoalHeight", f.goal_height_m},
          {"BorderSize", 0.0},
          {"FreeKickDistance", f.free_kick_distance_m},
          {"WaitBeforeKickOff", 2.0},
          {"AgentRadius", 0.4},
          {"BallRadius", f.ball_radius_m},
          {"BallMass", f.ball_mass_kg},
          {"RuleGoalPauseTime", 3.0},
          {"RuleKickInPauseTime", 1.0},
          {"RuleHalfTime", config.half_seconds}};
}

}  // namespace

struct MonitorPort::Client {
  explicit Client(const simspark::MonitorParameters& parameters) : writer(parameters) {}
  simspark::Connection connection;
  simspark::MonitorStreamWriter writer;
  std::string pending;  ///< framed bytes not yet taken by the socket
  bool gone = false;
};

MonitorPort::MonitorPort(uint16_t port, const std::string& bind_host)
    : listener_(port, bind_host) {}

MonitorPort::~MonitorPort() = default;

void MonitorPort::SessionStarted(Server& server) {
  cycles_ = 0;
  parameters_ = ParametersOf(server.config());
}

void MonitorPort::SessionEnded(Server&, const SessionResult&) {}

void MonitorPort::BetweenCycles(Server& server) {
  AcceptNew();
  ReadCommands(server);
  if (++cycles_ % kCyclesPerMonitorMessage == 0) SendStream(server);
  std::erase_if(clients_, [](const auto& c) { return c->gone; });
}

void MonitorPort::AcceptNew() {
  while (auto c = listener_.Accept(0.0)) {
    auto client = std::make_unique<Client>(parameters_);
    client->connection = std::move(*c);
    clients_.push_back(std::move(client));
    ++stats_.connections;
  }
}

void MonitorPort::Skip(const std::string& what) {
  ++stats_.skipped;
  if (logged_.insert(what.substr(0, 60)).second)
    fmt::print(stderr, "serve: monitor port: {}\n", what);
}

void MonitorPort::ReadCommands(Server& server) {
  for (auto& client : clients_) {
    try {
      while (client->connection.HasMessage()) {
        const auto message = client->connection.Receive(0.0);
        if (!message) break;
        const simspark::TrainerParse parse = simspark::ReadTrainerCommands(*message);
        for (const auto& e : parse.errors) Skip(e);
        for (const auto& command : parse.commands) {
          if (std::holds_alternative<simspark::RequestFullStateCommand>(command)) {
            client->writer.RequestFullState();
            ++stats_.commands;
            continue;
          }
          Apply(server, command);
        }
      }
    } catch (const simspark::ConnectionClosed&) {
      client->gone = true;
    } catch (const simspark::MessageError& e) {
      Skip(fmt::format("closing a monitor connection that broke the framing: {}", e.what()));
      client->gone = true;
    }
  }
}

void MonitorPort::Apply(Server& server, const simspark::TrainerCommand& command) {
  referee::Simulation& sim = *server.simulation();
  referee::World& world = sim.mutable_world();
  referee::RulesAdapter* rules = server.rules();
  bool done = true;
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, simspark::AgentCommand>) {
          const auto side = SideOf(c.team);
          const auto robot = side ? world.FindRobot(*side, c.unum) : std::nullopt;
          if (!robot) {
            Skip(fmt::format("(agent (unum {}) (team {})): no such robot in the world", c.unum,
                             simspark::TrainerTeamName(c.team)));
            done = false;
            return;
          }
          if (c.pos_m)
            world.TranslateRobot(*robot,
                                 *c.pos_m - world.Readings(*robot).torso_pose.translation());
          if (c.move_pos_m)
            world.MoveRobot(*robot, referee::RobotPose{*c.move_pos_m,
                                                       (c.move_yaw_deg + 90.0) * kDegToRad});
          if (c.battery || c.temperature) Skip("(agent (battery|temperature)): not simulated");
        } else if constexpr (std::is_same_v<T, simspark::BallCommand>) {
          const referee::BallState ball = world.Ball();
          world.SetBall(c.pos_m.value_or(ball.position_m), c.vel_m_s.value_or(ball.velocity_m_s));
        } else if constexpr (std::is_same_v<T, simspark::PlayModeCommand>) {
          const auto mode = simspark::ToPlayMode(c.name);
          if (!mode) {
            Skip(fmt::format("(playMode {}): a play mode holowalk's 2011 rules do not have", c.name));
            done = false;
          } else if (rules) {
            referee::GameState& state = rules->mutable_state();
            state.play_mode = *mode;
            state.mode_start_cycle = state.cycle;
          } else {
            referee::GameStatus status = sim.status();
            status.play_mode = *mode;
            sim.SetStatus(status);
          }
        } else if constexpr (std::is_same_v<T, simspark::TimeCommand>) {
          if (rules) {
            rules->mutable_state().game_cycles = std::llround(c.time_s / kCycleS);
          } else {
            referee::GameStatus status = sim.status();
            status.game_time_s = c.time_s;
            sim.SetStatus(status);
          }
        } else if constexpr (std::is_same_v<T, simspark::ScoreCommand>) {
          if (rules) {
            rules->mutable_state().score_left = c.left;
            rules->mutable_state().score_right = c.right;
          } else {
            Skip("(score ...): the session runs without rules and keeps no score");
            done = false;
          }
        } else if constexpr (std::is_same_v<T, simspark::KillSimCommand>) {
          server.Stop();
        } else if constexpr (std::is_same_v<T, simspark::GetAckCommand>) {
          // SparkMonitor sends no acknowledgement either (only the older SexpMonitor did).
        } else {
          Skip(fmt::format("`{}`: not carried out by holowalk serve",
                           simspark::WriteTrainerCommand(c)));
          done = false;
        }
      },
      command);
  if (done) ++stats_.commands;
}

simspark::MonitorSnapshot MonitorPort::Snapshot(Server& server) const {
  const referee::Simulation& sim = *server.simulation();
  simspark::MonitorSnapshot s;
  s.time_s = sim.status().game_time_s;
  s.play_mode = std::string(agent::PlayModeName(sim.status().play_mode));
  if (const referee::RulesAdapter* rules = server.rules()) {
    s.half = rules->state().half;
    s.score_left = rules->state().score_left;
    s.score_right = rules->state().score_right;
  }
  for (const auto& slot : server.slots()) {
    if (!slot->robot) continue;
    simspark::MonitorRobotSnapshot r;
    r.side = slot->side;
    r.unum = slot->unum;
    r.robot_type = slot->scene && slot->scene->robot_type ? *slot->scene->robot_type : 0;
    const referee::RobotReadings& readings = sim.world().Readings(*slot->robot);
    r.torso = readings.torso_pose;
    // Every meshed body, as a real server's stream and holowalk's monitor logs show them.
    r.parts = simspark::NaoMonitorParts(agent::BodyPoses(readings.torso_pose, readings.joint_rad),
                                        r.side, r.unum);
    s.robots.push_back(r);
    if (slot->team) (slot->side == agent::Side::kLeft ? s.team_left : s.team_right) = *slot->team;
  }
  s.ball_m = sim.world().Ball().position_m;
  return s;
}

void MonitorPort::SendStream(Server& server) {
  if (clients_.empty()) return;
  const simspark::MonitorSnapshot snapshot = Snapshot(server);
  for (auto& client : clients_) {
    if (client->gone) continue;
    if (client->pending.size() > kPauseBytes) {
      client->writer.RequestFullState();  // updates are relative: resume with a full one
      ++stats_.messages_paused;
    } else {
      client->pending += simspark::Frame(client->writer.Next(snapshot));
      ++stats_.messages_sent;
    }
    // Whatever the socket takes now; the rest waits for the next message.
    while (!client->pending.empty()) {
      const ssize_t n = ::send(client->connection.fd(), client->pending.data(),
                               client->pending.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      if (n > 0) {
        client->pending.erase(0, static_cast<size_t>(n));
        continue;
      }
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) break;
      client->gone = true;  // the monitor went away
      break;
    }
  }
}

}  // namespace serve
