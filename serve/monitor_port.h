#pragma once
// holowalk serve's monitor/trainer port (SimSpark's 3200): the serve::MonitorHook that answers
// trainers and monitors the way rcssserver3d does, over holowalk's world.
//
//   serve::MonitorPort monitor(3200);       // binds at once: trainers may connect before a
//   server.SetMonitorHook(&monitor);        // session starts (UT's agents do, at start-up)
//
// Between two cycles it accepts monitors, reads their trainer commands (simspark/trainer.h) and
// applies them to the session:
//   (agent (unum N) (team T) (move x y z yaw))  World::MoveRobot (upright, yaw + 90 = heading)
//   (agent (unum N) (team T) (pos x y z))       World::TranslateRobot (orientation kept)
//   (ball (pos ..) (vel ..))                    World::SetBall
//   (playMode NAME) (time T) (score (left N) (right M))   the rules' game state (or, without
//                                                 rules, the simulation's status)
//   (reqfullstate)                              the next message is a full description
//   (killsim)                                   ends the session
// and, every second cycle (SimSpark's monitor step, 0.04 s), sends each monitor the monitor
// stream of simspark/monitor_writer.h (every robot's meshed bodies, the ball, the game state). Commands it
// cannot carry out (kickOff, dropBall, select, kill, repos, battery, temperature) and malformed
// ones are logged once per kind and skipped, as the real server skips what it cannot parse.
// Sends never block the world: a monitor that does not read (UT Austin Villa's agents only
// write to this port) has its stream paused while more than 1 MiB waits for it, and gets a full
// description when it reads again.

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "serve/server.h"
#include "simspark/monitor_writer.h"
#include "simspark/net.h"
#include "simspark/trainer.h"

namespace serve {

struct MonitorPortStats {
  int64_t connections = 0;
  int64_t commands = 0;         ///< trainer commands carried out
  int64_t skipped = 0;          ///< commands not carried out (unsupported or malformed)
  int64_t messages_sent = 0;    ///< monitor stream messages queued
  int64_t messages_paused = 0;  ///< skipped for a monitor that did not read
};

class MonitorPort : public MonitorHook {
 public:
  /// Binds the port (0: any free port). Throws core::Error when it cannot.
  explicit MonitorPort(uint16_t port, const std::string& bind_host = "0.0.0.0");
  ~MonitorPort() override;

  uint16_t port() const { return listener_.port(); }
  const MonitorPortStats& stats() const { return stats_; }

  void SessionStarted(Server& server) override;
  void BetweenCycles(Server& server) override;
  void SessionEnded(Server& server, const SessionResult& result) override;

 private:
  struct Client;
  void AcceptNew();
  void ReadCommands(Server& server);
  void Apply(Server& server, const simspark::TrainerCommand& command);
  void Skip(const std::string& what);
  void SendStream(Server& server);
  simspark::MonitorSnapshot Snapshot(Server& server) const;

  simspark::Listener listener_;
  simspark::MonitorParameters parameters_ = simspark::Field2011Parameters();
  std::vector<std::unique_ptr<Client>> clients_;
  std::set<std::string> logged_;
  MonitorPortStats stats_;
  int64_t cycles_ = 0;
};

}  // namespace serve
