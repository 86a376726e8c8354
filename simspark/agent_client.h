#pragma once
// One holowalk agent playing in a SimSpark server over the agent port: connect, scene, init,
// then every cycle: perceptors in -> agent::Percept -> Agent::Think -> effectors out (all 22
// joint velocities, beam, say; (syn) in sync mode). Any agent::Agent plays unchanged.
//
//   simspark::ClientConfig config;  config.server = {"localhost", 3100};  config.team = "DR";
//   config.unum = 3;  config.sync = true;
//   simspark::ClientResult r = simspark::RunClient(config, [&](agent::Side side, int unum) {
//     return MakeMyAgent(side, unum);      // called once the server has said side and unum
//   });
//
// The agent is made when the first GS names the side and the uniform number (the server sends
// them after init); until then the client answers with zero velocities. In real-time mode a
// client that fell behind reads every queued message and acts on the newest (the heard
// messages of the skipped ones are kept). The run ends at GameOver (after answering it once),
// after `max_cycles`, when `stop` becomes true, or with an error: refused connection, silence
// longer than `silence_timeout_s`, the server closing the connection ("server gone"), or a
// malformed message (simspark::MessageError, with the cycle in the text).

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "agent/percept.h"
#include "simspark/effectors.h"
#include "simspark/net.h"

namespace simspark {

struct ClientConfig {
  Endpoint server{"localhost", 3100};
  std::string team;
  int unum = 0;                 ///< 0: the server assigns one
  bool sync = false;            ///< send (syn) every cycle (server in sync mode)
  Scene scene;
  double connect_timeout_s = 10.0;
  double silence_timeout_s = 60.0;  ///< no message for this long: the server is considered gone
  int64_t max_cycles = 0;           ///< 0: until GameOver or the server closes
  bool stop_at_game_over = true;
};

struct ClientResult {
  int64_t cycles = 0;            ///< perceptor messages answered
  int64_t skipped_messages = 0;  ///< real-time mode: older messages read past
  agent::Side side = agent::Side::kLeft;
  int unum = 0;
  double time_s = 0.0;           ///< last server time
  double game_time_s = 0.0;
  agent::PlayMode play_mode = agent::PlayMode::kBeforeKickOff;
  int score_left = 0;            ///< from GS (servers since 2014); 0 otherwise
  int score_right = 0;
  bool scores_known = false;
  std::string end;               ///< "game over", "max cycles", "stopped"
  std::set<std::string> skipped_names;  ///< perceptor items not used (once each)
};

/// Makes the agent once side and uniform number are known.
using AgentMaker = std::function<std::unique_ptr<agent::Agent>(agent::Side side, int unum)>;
/// Called after every cycle with the percept and the agent's reply.
using CycleObserver = std::function<void(const agent::Percept& percept, const agent::Action& action)>;

ClientResult RunClient(const ClientConfig& config, const AgentMaker& make_agent,
                       const CycleObserver& observer = {},
                       const std::atomic<bool>* stop = nullptr);

}  // namespace simspark
