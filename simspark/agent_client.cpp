#include "simspark/agent_client.h"

#include <fmt/format.h>

#include "simspark/perceptors.h"
#include "simspark/sexp.h"

namespace simspark {

namespace {

// The next message; a silence longer than the limit is an error.
std::string ReceiveOrFail(Connection& c, const ClientConfig& config, int64_t cycle) {
  auto message = c.Receive(config.silence_timeout_s);
  if (!message) {
    throw core::RuntimeError("{} sent nothing for {:g} s (cycle {}); the server is stalled or gone",
                             c.peer(), config.silence_timeout_s, cycle);
  }
  return std::move(*message);
}

PerceptorMessage Parse(const std::string& message, const Connection& c, int64_t cycle) {
  try {
    return ReadPerceptors(message);
  } catch (const MessageError& e) {
    throw MessageError(e.offset(), fmt::format("bad perceptor message from {} (cycle {}, {} bytes): {}",
                                               c.peer(), cycle, message.size(), e.what()));
  }
}

}  // namespace

ClientResult RunClient(const ClientConfig& config, const AgentMaker& make_agent,
                       const CycleObserver& observer, const std::atomic<bool>* stop) {
  if (config.team.empty() || !IsBareAtom(config.team))
    throw core::UsageError("team name `{}` must be one word (no spaces or parentheses)", config.team);
  Connection c = Connection::Open(config.server, config.connect_timeout_s);
  ClientResult result;
  PerceptTracker tracker;
  std::unique_ptr<agent::Agent> mind;
  try {
    // In sync mode the server waits for every connected agent's (syn) before each cycle, also
    // for one whose robot is not built yet: the scene message carries one too.
    c.Send(WriteScene(config.scene) + (config.sync ? "(syn)" : ""));
    // The server builds the robot, then sends its first percept; init follows it.
    Parse(ReceiveOrFail(c, config, 0), c, 0);
    c.Send(WriteInit(config.unum, config.team) + (config.sync ? "(syn)" : ""));
    for (;;) {
      if (stop && stop->load()) {
        result.end = "stopped";
        break;
      }
      PerceptorMessage m = Parse(ReceiveOrFail(c, config, result.cycles), c, result.cycles);
      // Real time: act on the newest message, keeping what the older ones heard.
      while (!config.sync && c.HasMessage()) {
        PerceptorMessage newer = Parse(ReceiveOrFail(c, config, result.cycles), c, result.cycles);
        tracker.Complete(m);
        newer.percept.heard.insert(newer.percept.heard.begin(), m.percept.heard.begin(),
                                   m.percept.heard.end());
        m = std::move(newer);
        ++result.skipped_messages;
      }
      for (const std::string& name : m.skipped) result.skipped_names.insert(name);
      const agent::Percept percept = tracker.Complete(m);
      if (!mind && tracker.side() && tracker.unum()) mind = make_agent(*tracker.side(), *tracker.unum());
      agent::Action action;
      if (mind) action = mind->Think(percept);
      c.Send(WriteEffectors(action, config.sync));
      ++result.cycles;
      result.time_s = percept.time_s;
      result.game_time_s = percept.game_time_s;
      result.play_mode = percept.play_mode;
      result.scores_known = result.scores_known || m.score_left.has_value();
      if (observer) observer(percept, action);
      if (config.stop_at_game_over && percept.play_mode == agent::PlayMode::kGameOver && mind) {
        result.end = "game over";
        break;
      }
      if (config.max_cycles > 0 && result.cycles >= config.max_cycles) {
        result.end = "max cycles";
        break;
      }
    }
  } catch (const ConnectionClosed& e) {
    throw core::RuntimeError("server gone: {} after {} cycles (server time {:.2f} s, {})", e.what(),
                             result.cycles, result.time_s, agent::PlayModeName(result.play_mode));
  }
  result.side = tracker.side().value_or(agent::Side::kLeft);
  result.unum = tracker.unum().value_or(0);
  result.score_left = tracker.score_left();
  result.score_right = tracker.score_right();
  return result;
}

}  // namespace simspark
