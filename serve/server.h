#pragma once
// holowalk's world as a SimSpark server: the thin adapter between the agent protocol
// (simspark/: scene, init, effectors in; perceptors out) and the world (referee/: Simulation,
// the 2011 rules and automatic referee). Any agent that speaks SimSpark, holowalk's over
// `holowalk connect` or another team's, plays in holowalk's world.
//
//   serve::ServeConfig config;  config.agent_port = 3100;  config.agents = 18;
//   serve::Server server(config);            // binds the agent port (0: any free port)
//   server.RunSession();                     // one session: lobby, then the world until the end
//
// A session:
//   1. Lobby. Connections are accepted; each (scene ...) gets a robot slot and each agent is
//      answered with a lobby percept (time, GS BeforeKickOff, joints at 0) so it can send init.
//      (init (unum N) (teamname T)): the first team name gets the left side, the second the
//      right; unum 0 takes the lowest free number. When `agents` agents have sent init (or
//      `lobby_timeout_s` passed with at least one), the world is built with every robot at
//      SimSpark's init placement.
//   2. World. Every cycle: the percept each robot's perceptors built at the end of the last
//      cycle is written (2 decimals, as SimSpark writes it) and sent to every agent at once;
//      in sync mode the server then waits for every agent's message ending with (syn) (the
//      agents think in parallel); in real-time mode it waits until the 20 ms tick and takes
//      what arrived. Then Simulation::Cycle() applies the replies in SimSpark's order (referee/
//      simulation.h). Joint velocities persist until changed; beam and say act once.
//   3. End: GameOver (after it was sent), every agent gone, `max_cycles`, or Stop().
// Agents that connect once the world runs are refused (the world's robots are fixed when it
// starts): they are told nothing and disconnected, with a log line. An agent that disconnects
// leaves its robot in the world with its last commands (as a crashed agent's robot in
// SimSpark stands on its last motor velocities until the server removes it).
//
// Hear labels: the speaker's team for each heard message is found from the say messages the
// server received, by text (two teams saying the same text in the same cycle are told apart
// by the listener's own team first).
//
// The monitor/trainer port is a hook (MonitorHook): the server calls it between cycles with
// write access to the session (world, rules, play mode), so the monitor protocol can live in
// its own component.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "referee/game.h"
#include "referee/physics_profile.h"
#include "referee/rules_config.h"
#include "referee/simulation.h"
#include "simspark/effectors.h"
#include "simspark/net.h"
#include "simspark/perceptors.h"

namespace serve {

struct ServeConfig {
  referee::PhysicsProfileKind profile = referee::PhysicsProfileKind::kFaithful;
  uint16_t agent_port = 3100;             ///< 0: any free port (tests)
  std::string bind_host = "0.0.0.0";
  uint16_t monitor_port = 3200;           ///< handed to the MonitorHook; 0: none
  int agents = 1;                         ///< start the world when this many agents sent init
  double lobby_timeout_s = 0.0;           ///< > 0: start with fewer after this long (at least 1)
  bool sync = true;                       ///< wait for every agent's (syn) each cycle
  referee::RulesConfig rules = referee::Rules2011();
  double half_seconds = 300.0;
  bool use_rules = true;                  ///< false: no referee (play mode as set, clock runs)
  agent::PlayMode initial_play_mode = agent::PlayMode::kBeforeKickOff;  ///< without rules
  uint64_t seed = 1;
  simspark::PerceptorStyle style{/*label_hear=*/true, /*score=*/true};  ///< rcssserver3d 0.7.0
  int64_t max_cycles = 0;                 ///< 0: until GameOver or every agent left
  double silence_timeout_s = 30.0;        ///< sync mode: an agent silent this long is dropped
  /// Ground truth in every vision message ((mypos) (myorien) (ballpos), as rcssserver3d with
  /// naoneckhead.rsg's setSenseMyPos/MyOrien/BallPos true: the set-up UT Austin Villa's
  /// optimisation agents need).
  bool ground_truth = false;
  /// The field (2011: 21 x 14 m; 2012: 30 x 20 m, the size of rcssserver3d 0.6.6 on, which
  /// agents written for later servers, UT Austin Villa's included, expect).
  referee::FieldModel field = referee::Field2011();
};

/// One agent connection of a session.
struct AgentSlot {
  simspark::Connection connection;
  std::optional<simspark::Scene> scene;
  std::optional<std::string> team;
  int unum = 0;
  agent::Side side = agent::Side::kLeft;
  bool inited = false;
  bool gone = false;
  bool announced = false;       ///< the GS with unum and team was sent
  std::optional<referee::RobotId> robot;
  agent::Action action;         ///< the commands in force (velocities persist)
  /// Percepts sent that no (syn) answered yet (sync mode waits until it is 0: an agent that had
  /// a lobby percept in flight when the world started answers both, in order).
  int unanswered = 0;
  bool lobby_reply_due = false; ///< lobby: a message came since the last lobby percept
  int64_t messages = 0;
  std::string end;              ///< why it left
};

/// What a session ended with.
struct SessionResult {
  int64_t cycles = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  int score_left = 0;
  int score_right = 0;
  agent::PlayMode play_mode = agent::PlayMode::kBeforeKickOff;
  int agents = 0;
  std::string end;  ///< "game over", "agents gone", "max cycles", "stopped", "no agents"
};

class Server;

/// The monitor/trainer side's hook into a session (the other component fills it).
class MonitorHook {
 public:
  virtual ~MonitorHook() = default;
  /// The session's world was built (robots placed); `server` gives access to it.
  virtual void SessionStarted(Server& server) = 0;
  /// Between two cycles: read or change the world, the rules' play mode, robots, the ball.
  virtual void BetweenCycles(Server& server) = 0;
  /// The session ended.
  virtual void SessionEnded(Server& server, const SessionResult& result) = 0;
};

class Server {
 public:
  /// Binds the agent port. Throws core::Error when it cannot.
  explicit Server(ServeConfig config);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  uint16_t agent_port() const { return listener_.port(); }
  const ServeConfig& config() const { return config_; }
  void SetMonitorHook(MonitorHook* hook) { monitor_ = hook; }
  /// Ends the running session after the cycle in flight (any thread, signal handlers).
  void Stop() { stop_.store(true); }

  /// Runs one session (lobby, world, end). Returns when it ends.
  SessionResult RunSession();

  // --- the running session, for the monitor hook and tests ------------------------------
  /// nullptr outside a session's world phase.
  referee::Simulation* simulation() { return sim_.get(); }
  referee::RulesAdapter* rules() { return rules_.get(); }
  const std::vector<std::unique_ptr<AgentSlot>>& slots() const { return slots_; }

 private:
  void Lobby();
  void AcceptNew(bool refuse);
  void ReadLobbyMessage(AgentSlot& slot, const std::string& message);
  void SendLobbyPercept(AgentSlot& slot);
  void BuildWorld();
  void SendPercepts();
  void CollectReplies();
  void Apply(AgentSlot& slot, const std::string& message);
  void Drop(AgentSlot& slot, const std::string& why);
  bool AnyAgentLeft() const;
  std::vector<std::string> HearTeams(const AgentSlot& listener, const agent::Percept& p) const;
  simspark::PerceptorExtras::SeeTruth SeeTruthOf(referee::RobotId robot, agent::Side side) const;

  ServeConfig config_;
  simspark::Listener listener_;
  MonitorHook* monitor_ = nullptr;
  std::atomic<bool> stop_{false};
  std::vector<std::unique_ptr<AgentSlot>> slots_;
  std::vector<std::string> team_names_;  ///< left, right (in init order)
  std::unique_ptr<referee::Simulation> sim_;
  std::unique_ptr<referee::RulesAdapter> rules_;
  /// Say texts of the last cycles and the team that said them (hear labels).
  std::vector<std::pair<std::string, std::string>> recent_says_;
  double lobby_time_s_ = 0.0;
};

}  // namespace serve
