#include "serve/server.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "simspark/effectors.h"
#include "simspark/sexp.h"

namespace serve {

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

const char* SideName(agent::Side side) { return side == agent::Side::kLeft ? "left" : "right"; }

// The robot's mind in the Simulation: the commands its remote agent sent, collected by the
// server before the cycle. Beam and say act once.
class SlotAgent : public agent::Agent {
 public:
  explicit SlotAgent(AgentSlot* slot) : slot_(slot) {}
  agent::Action Think(const agent::Percept&) override {
    agent::Action a = slot_->action;
    slot_->action.beam.reset();
    slot_->action.say.reset();
    return a;
  }

 private:
  AgentSlot* slot_;
};

// What an agent sees before the world starts: time 0, BeforeKickOff, the zero pose.
agent::Percept LobbyPercept(const AgentSlot& slot) {
  agent::Percept p;
  p.side = slot.side;
  p.unum = slot.unum;
  p.accel_m_s2 = Eigen::Vector3d(0, 0, 9.81);
  return p;
}

constexpr size_t kRecentSays = 64;

}  // namespace

Server::Server(ServeConfig config)
    : config_(std::move(config)), listener_(config_.agent_port, config_.bind_host) {
  if (config_.agents < 1 || config_.agents > 22)
    throw core::UsageError("--agents {} is outside 1..22", config_.agents);
}

Server::~Server() = default;

void Server::Drop(AgentSlot& slot, const std::string& why) {
  if (slot.gone) return;
  slot.gone = true;
  slot.end = why;
  slot.connection.Close();
  fmt::print(stderr, "serve: agent {} {} #{} ({}) left: {}\n", slot.connection.peer(),
             slot.team.value_or("?"), slot.unum, SideName(slot.side), why);
}

void Server::AcceptNew(bool refuse) {
  while (auto c = listener_.Accept(0.0)) {
    if (refuse) {
      fmt::print(stderr, "serve: refused {}: the world of this session is running with a fixed set "
                         "of robots (start serve with --agents N)\n",
                 c->peer());
      continue;
    }
    auto slot = std::make_unique<AgentSlot>();
    slot->connection = std::move(*c);
    fmt::print(stderr, "serve: agent connected from {}\n", slot->connection.peer());
    slots_.push_back(std::move(slot));
  }
}

void Server::ReadLobbyMessage(AgentSlot& slot, const std::string& message) {
  const simspark::EffectorMessage m = simspark::ReadEffectors(message);
  if (m.scene) slot.scene = m.scene;
  if ((m.init_team || m.init_unum) && !slot.inited) {
    if (!slot.scene) throw core::RuntimeError("init before scene");
    const std::string team = m.init_team.value_or("");
    if (team.empty()) throw core::RuntimeError("(init ...) without (teamname ...)");
    auto known = std::find(team_names_.begin(), team_names_.end(), team);
    if (known == team_names_.end()) {
      if (team_names_.size() == 2)
        throw core::RuntimeError("a third team `{}` (this session has `{}` and `{}`)", team,
                                 team_names_[0], team_names_[1]);
      team_names_.push_back(team);
      known = team_names_.end() - 1;
    }
    slot.side = known == team_names_.begin() ? agent::Side::kLeft : agent::Side::kRight;
    auto taken = [&](int unum) {
      for (const auto& s : slots_)
        if (s.get() != &slot && s->inited && !s->gone && s->side == slot.side && s->unum == unum) return true;
      return false;
    };
    int unum = m.init_unum.value_or(0);
    if (unum == 0) {
      for (unum = 1; unum <= referee::kMaxUnum && taken(unum); ++unum) {
      }
    }
    if (unum < 1 || unum > referee::kMaxUnum)
      throw core::RuntimeError("uniform number {} is outside 1..{} (or every number is taken)", unum,
                               referee::kMaxUnum);
    if (taken(unum)) throw core::RuntimeError("uniform number {} of team `{}` is taken", unum, team);
    slot.team = team;
    slot.unum = unum;
    slot.inited = true;
    fmt::print(stderr, "serve: {} is {} #{} ({})\n", slot.connection.peer(), team, unum, SideName(slot.side));
  }
  for (int j = 0; j < agent::kNumJoints; ++j)
    if (m.joint_velocity_rad_s[j]) slot.action.joint_velocity_rad_s[j] = *m.joint_velocity_rad_s[j];
  if (m.syn) slot.unanswered = std::max(0, slot.unanswered - 1);
  slot.lobby_reply_due = slot.scene.has_value();
}

void Server::SendLobbyPercept(AgentSlot& slot) {
  simspark::PerceptorExtras extras;
  extras.announce_side_unum = slot.inited && !slot.announced;
  slot.announced = slot.announced || slot.inited;
  slot.connection.Send(simspark::WritePerceptors(LobbyPercept(slot), config_.style, extras));
  ++slot.unanswered;
  slot.lobby_reply_due = false;
}

void Server::Lobby() {
  const auto start = Clock::now();
  auto tick = Clock::now();
  for (;;) {
    if (stop_.load()) return;
    AcceptNew(/*refuse=*/false);
    int inited = 0;
    for (const auto& s : slots_) inited += s->inited && !s->gone;
    if (inited >= config_.agents) return;
    if (config_.lobby_timeout_s > 0 && inited > 0 && Since(start) > config_.lobby_timeout_s) return;
    std::vector<pollfd> fds{{listener_.fd(), POLLIN, 0}};
    for (const auto& s : slots_)
      if (!s->gone) fds.push_back({s->connection.fd(), POLLIN, 0});
    ::poll(fds.data(), fds.size(), 20);
    for (const auto& s : slots_) {
      if (s->gone) continue;
      try {
        while (s->connection.HasMessage()) {
          auto message = s->connection.Receive(0.0);
          if (!message) break;
          ++s->messages;
          ReadLobbyMessage(*s, *message);
        }
      } catch (const core::Error& e) {
        Drop(*s, e.what());
      }
    }
    if (Since(tick) < referee::World::kStepS) continue;
    tick = Clock::now();
    for (const auto& s : slots_) {
      if (s->gone || !s->lobby_reply_due) continue;
      try {
        SendLobbyPercept(*s);
      } catch (const core::Error& e) {
        Drop(*s, e.what());
      }
    }
  }
}

void Server::BuildWorld() {
  referee::SimulationConfig sim_config;
  sim_config.profile = config_.profile;
  sim_config.seed = config_.seed;
  sim_config.protocol = referee::SimulationProtocol::kGame;
  sim_config.field = config_.field;
  sim_config.initial_status.play_mode = config_.initial_play_mode;
  sim_ = std::make_unique<referee::Simulation>(sim_config);
  if (config_.use_rules) {
    referee::RulesConfig rules = config_.rules;
    rules.half_time_s = config_.half_seconds;
    rules_ = std::make_unique<referee::RulesAdapter>(rules, sim_config.field, config_.seed);
    sim_->SetRules(rules_.get());
  }
  for (const auto& s : slots_) {
    if (!s->inited || s->gone) continue;
    referee::RobotSetup setup{*s->team, s->side, s->unum,
                              referee::InitialPlacement(sim_config.field, s->side, s->unum)};
    s->robot = sim_->AddRobot(setup, std::make_unique<SlotAgent>(s.get()));
    s->announced = false;
  }
}

std::vector<std::string> Server::HearTeams(const AgentSlot& listener, const agent::Percept& p) const {
  std::vector<std::string> teams;
  for (const agent::HeardMessage& h : p.heard) {
    std::string team = h.self ? *listener.team : "unknown";
    if (!h.self) {
      for (auto it = recent_says_.rbegin(); it != recent_says_.rend(); ++it) {
        if (it->first != h.message) continue;
        team = it->second;
        if (team == *listener.team) break;  // own team first when both said it
      }
    }
    teams.push_back(team);
  }
  return teams;
}

simspark::PerceptorExtras::SeeTruth Server::SeeTruthOf(referee::RobotId robot,
                                                      agent::Side side) const {
  // In the agent's team frame: the right team's is turned by 180 deg (SoccerBase::FlipView).
  const double flip = side == agent::Side::kLeft ? 1.0 : -1.0;
  const auto team_frame = [flip](Eigen::Vector3d v) {
    v.x() *= flip;
    v.y() *= flip;
    return v;
  };
  const referee::RobotReadings& r = sim_->world().Readings(robot);
  const Eigen::Vector3d facing = team_frame(r.head_pose.linear() * Eigen::Vector3d::UnitY());
  simspark::PerceptorExtras::SeeTruth t;
  t.my_pos_m = team_frame(r.head_pose.translation());
  t.my_orien_deg = std::atan2(facing.y(), facing.x()) * 180.0 / std::numbers::pi;
  t.ball_pos_m = team_frame(sim_->world().Ball().position_m);
  return t;
}

void Server::SendPercepts() {
  const int score_left = rules_ ? rules_->state().score_left : 0;
  const int score_right = rules_ ? rules_->state().score_right : 0;
  for (const auto& s : slots_) {
    if (s->gone || !s->robot) continue;
    const agent::Percept& p = sim_->PendingPercept(*s->robot);
    simspark::PerceptorExtras extras;
    extras.announce_side_unum = !s->announced;
    extras.score_left = score_left;
    extras.score_right = score_right;
    if (config_.style.label_hear) extras.hear_teams = HearTeams(*s, p);
    if (config_.ground_truth && p.vision) extras.see_truth = SeeTruthOf(*s->robot, s->side);
    try {
      s->connection.Send(simspark::WritePerceptors(p, config_.style, extras));
      s->announced = true;
      ++s->unanswered;
    } catch (const core::Error& e) {
      Drop(*s, e.what());
    }
  }
}

void Server::Apply(AgentSlot& slot, const std::string& message) {
  const simspark::EffectorMessage m = simspark::ReadEffectors(message);
  for (int j = 0; j < agent::kNumJoints; ++j)
    if (m.joint_velocity_rad_s[j]) slot.action.joint_velocity_rad_s[j] = *m.joint_velocity_rad_s[j];
  if (m.beam) slot.action.beam = m.beam;
  if (m.say) {
    slot.action.say = m.say;
    recent_says_.emplace_back(*m.say, *slot.team);
    if (recent_says_.size() > kRecentSays) recent_says_.erase(recent_says_.begin());
  }
  if (m.syn) slot.unanswered = std::max(0, slot.unanswered - 1);
}

void Server::CollectReplies() {
  const auto start = Clock::now();
  const double tick_s = referee::World::kStepS;
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<AgentSlot*> waiting;
    for (const auto& s : slots_) {
      if (s->gone || !s->robot) continue;
      try {
        while (s->connection.HasMessage()) {
          auto message = s->connection.Receive(0.0);
          if (!message) break;
          ++s->messages;
          Apply(*s, *message);
        }
      } catch (const core::Error& e) {
        Drop(*s, e.what());
        continue;
      }
      if (s->unanswered > 0 || !config_.sync) {
        fds.push_back({s->connection.fd(), POLLIN, 0});
        waiting.push_back(s.get());
      }
    }
    const double elapsed_s = Since(start);
    if (config_.sync) {
      if (waiting.empty() || stop_.load()) return;
      if (elapsed_s > config_.silence_timeout_s) {
        for (AgentSlot* s : waiting)
          Drop(*s, fmt::format("no (syn) for {:g} s in sync mode", config_.silence_timeout_s));
        return;
      }
      ::poll(fds.data(), fds.size(), 100);
    } else {
      if (elapsed_s >= tick_s || fds.empty()) {
        if (elapsed_s < tick_s) std::this_thread::sleep_for(std::chrono::duration<double>(tick_s - elapsed_s));
        return;
      }
      ::poll(fds.data(), fds.size(), std::max(1, static_cast<int>((tick_s - elapsed_s) * 1000)));
    }
  }
}

bool Server::AnyAgentLeft() const {
  return std::any_of(slots_.begin(), slots_.end(), [](const auto& s) { return s->robot && !s->gone; });
}

SessionResult Server::RunSession() {
  stop_.store(false);
  slots_.clear();
  team_names_.clear();
  recent_says_.clear();
  sim_.reset();
  rules_.reset();
  SessionResult result;
  Lobby();
  const auto start = Clock::now();
  BuildWorld();
  result.agents = sim_->num_robots();
  if (result.agents == 0) {
    result.end = stop_.load() ? "stopped" : "no agents";
    return result;
  }
  fmt::print(stderr, "serve: session with {} robots ({} profile, {} mode)\n", result.agents,
             referee::ProfileName(config_.profile), config_.sync ? "sync" : "real-time");
  if (monitor_) monitor_->SessionStarted(*this);
  sim_->Cycle();  // builds the initial percepts (agents saw lobby percepts until now)
  for (;;) {
    AcceptNew(/*refuse=*/true);
    if (stop_.load()) {
      result.end = "stopped";
      break;
    }
    if (!AnyAgentLeft()) {
      result.end = "agents gone";
      break;
    }
    const bool over = sim_->status().play_mode == agent::PlayMode::kGameOver;
    SendPercepts();  // the GameOver percept goes out before the session ends
    if (over) {
      result.end = "game over";
      break;
    }
    CollectReplies();
    sim_->Cycle();
    if (monitor_) monitor_->BetweenCycles(*this);
    if (config_.max_cycles > 0 && sim_->cycle() >= config_.max_cycles) {
      result.end = "max cycles";
      break;
    }
  }
  result.cycles = sim_->cycle();
  result.simulated_s = sim_->world().time_s();
  result.wall_s = Since(start);
  result.play_mode = sim_->status().play_mode;
  if (rules_) {
    result.score_left = rules_->state().score_left;
    result.score_right = rules_->state().score_right;
  }
  if (monitor_) monitor_->SessionEnded(*this, result);
  for (const auto& s : slots_) s->connection.Close();
  return result;
}

}  // namespace serve
