#pragma once
// Table 2's speed protocol (DESIGN 6.2, protocols/speed_run.h) in a real SimSpark server: one
// holowalk walker connected to the agent port, placed and measured through the monitor/trainer
// port (simspark/monitor_client.h).
//
// Each trial: (time 0), (playMode PlayOn) (the game clock then runs, and it is the clock both
// ports share), the ball placed 1 m inside the touch line away from the robot, the robot moved
// by the trainer to the seeded start pose (field centre facing +x, jittered by +-0.05 m and
// +-10 deg as in DESIGN 6.1; torso at 0.4 m, upright, every body at rest: the trainer's move),
// a fresh walker standing `stand_s`, then walking `walk_s` exactly as in the world's trials
// (one command, or the heading held from the true pose). Distance, drift and turn come from the
// true torso pose of the monitor stream at the walk's start and at the first monitor message at
// or after its end (the stream comes every second cycle). Falls are counted on the true pose as
// the world counts them (torso below 0.25 m or its up axis' z below 0.6), at each monitor
// message; time fallen adds the interval between messages.
//
//   app::ServerSpeedSession session(config);               // connects both ports
//   protocols::SpeedTrialResult r = session.RunTrial(trial, walk);

#include <memory>
#include <string>

#include "agent/walk/walk_params.h"
#include "protocols/speed_run.h"
#include "simspark/net.h"

namespace app {

struct ServerSpeedConfig {
  simspark::Endpoint agent_port{"localhost", 3100};
  simspark::Endpoint monitor_port{"localhost", 3200};
  std::string team = "holowalk";
  int unum = 2;
  bool sync = true;  ///< send (syn) every cycle (the server runs in sync mode)
  double timeout_s = 30.0;
};

class ServerSpeedSession {
 public:
  /// Connects to both ports and brings the robot in (scene, init). Throws core::Error.
  explicit ServerSpeedSession(const ServerSpeedConfig& config);
  ~ServerSpeedSession();
  ServerSpeedSession(const ServerSpeedSession&) = delete;
  ServerSpeedSession& operator=(const ServerSpeedSession&) = delete;

  /// One trial of `trial` (its seed, direction, turn, hold_heading, stand_s, walk_s, jitter;
  /// the field and profile are the server's own).
  protocols::SpeedTrialResult RunTrial(const protocols::SpeedTrialConfig& trial,
                                     const agent::walk::WalkParams& walk);

  /// What the server says it is: "<host:port> rcssserver3d" plus the field size it reports
  /// (FieldLength x FieldWidth), e.g. "localhost:3100 (SimSpark, field 30x20 m)".
  std::string ServerDescription() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace app
