#include "simspark/monitor_client.h"

#include "simspark/sexp.h"

namespace simspark {

MonitorClient MonitorClient::Open(const Endpoint& server, double timeout_s) {
  MonitorClient client(Connection::Open(server, timeout_s), server);
  if (!client.Wait(timeout_s) || !client.scene_.has_scene())
    throw core::RuntimeError(
        "the monitor port {} sent no scene within {:g} s (is it a SimSpark server's monitor "
        "port, --monitor-port?)",
        server.str(), timeout_s);
  return client;
}

void MonitorClient::Send(const TrainerCommand& command) {
  connection_.Send(WriteTrainerCommand(command));
}

void MonitorClient::Send(const std::vector<TrainerCommand>& commands) {
  std::string message;
  for (const auto& c : commands) message += WriteTrainerCommand(c);
  connection_.Send(message);
}

void MonitorClient::Read(const std::string& message) {
  try {
    scene_.Read(message);
  } catch (const MessageError&) {
    // Out of step with the server's scene: ask for a full description and read on. A full
    // description that does not read is the server's fault and ends the connection.
    if (message.find("(RSG 0 1)") != std::string::npos) throw;
    ++resyncs_;
    connection_.Send(WriteTrainerCommand(RequestFullStateCommand{}));
  }
}

int MonitorClient::Poll() {
  int n = 0;
  while (connection_.HasMessage()) {
    if (auto m = connection_.Receive(0.0)) {
      Read(*m);
      ++n;
    }
  }
  return n;
}

bool MonitorClient::Wait(double timeout_s) {
  auto m = connection_.Receive(timeout_s);
  if (!m) return false;
  Read(*m);
  Poll();
  return true;
}

}  // namespace simspark
