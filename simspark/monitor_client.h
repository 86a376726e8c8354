#pragma once
// A trainer on a SimSpark server's monitor port: sends trainer commands (simspark/trainer.h)
// and reads the monitor stream into a MonitorScene (simspark/monitor_scene.h).
//
//   auto trainer = simspark::MonitorClient::Open(simspark::ParseEndpoint("localhost:3200", 3200), 5.0);
//   trainer.Send(simspark::MoveAgent(2, agent::Side::kLeft, {0, 0, 0.4}, 0.0));
//   trainer.Poll();                                    // every message queued, without waiting
//   trainer.scene().FindRobot(agent::Side::kLeft, 2);  // the true torso pose
//
// An update that does not match the scene read so far (a message lost to a reconnect, a server
// that changed the scene without a full description) is counted in `resyncs()` and answered
// with (reqfullstate); the scene is current again with the next full description.

#include <string_view>

#include "simspark/monitor_scene.h"
#include "simspark/net.h"
#include "simspark/trainer.h"

namespace simspark {

class MonitorClient {
 public:
  /// Connects to the monitor port and reads the server's first message (the full scene) within
  /// `timeout_s`. Throws core::Error kRuntime when it cannot ("is a server listening?").
  static MonitorClient Open(const Endpoint& server, double timeout_s);

  void Send(const TrainerCommand& command);
  /// Sends several commands in one message (the server applies them in the same cycle).
  void Send(const std::vector<TrainerCommand>& commands);

  /// Reads every message that arrived, without waiting. Returns how many were read.
  int Poll();
  /// Waits at most `timeout_s` for the next message and reads it (and any queued after it);
  /// false on timeout.
  bool Wait(double timeout_s);

  const MonitorScene& scene() const { return scene_; }
  int resyncs() const { return resyncs_; }
  const Endpoint& server() const { return server_; }

 private:
  MonitorClient(Connection connection, Endpoint server)
      : connection_(std::move(connection)), server_(std::move(server)) {}
  void Read(const std::string& message);

  Connection connection_;
  Endpoint server_;
  MonitorScene scene_;
  int resyncs_ = 0;
};

}  // namespace simspark
