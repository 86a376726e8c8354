#pragma once
// TCP connections speaking SimSpark's framing (simspark/framing.h): a client connection to a
// server's agent or monitor port, and a listening socket for holowalk's own server. POSIX
// sockets, blocking with poll() timeouts, TCP_NODELAY (sync mode is one small message each way
// per cycle). Errors are core::Error kRuntime naming the peer and what the system said;
// a peer that closed the connection gives ConnectionClosed.
//
//   simspark::Connection c = simspark::Connection::Open(simspark::ParseEndpoint("localhost:3100", 3100), 5.0);
//   c.Send("(scene rsg/agent/nao/nao.rsg)");
//   std::optional<std::string> message = c.Receive(10.0);   // nullopt after 10 s of silence

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "simspark/framing.h"

namespace simspark {

/// A host and a port.
struct Endpoint {
  std::string host;
  uint16_t port = 0;
  std::string str() const;
};

/// "HOST", "HOST:PORT" or ":PORT" (localhost). Throws a usage error naming `flag` and the value
/// for an empty host or a port outside 1..65535.
Endpoint ParseEndpoint(std::string_view text, uint16_t default_port, std::string_view flag = "--server");

/// The peer closed the connection (or reset it).
class ConnectionClosed : public core::Error {
 public:
  explicit ConnectionClosed(const std::string& message)
      : core::Error(core::ErrorKind::kRuntime, message) {}
};

class Connection {
 public:
  /// Connects within `timeout_s`. Throws core::Error kRuntime for an unknown host, a refused
  /// connection ("is a server listening on HOST:PORT?") or a timeout.
  static Connection Open(const Endpoint& server, double timeout_s);
  /// A closed connection.
  Connection() = default;
  /// Takes ownership of a connected socket.
  Connection(int fd, std::string peer, uint32_t max_frame_bytes = kDefaultMaxFrameBytes);
  ~Connection();
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// Frames and sends one payload. Throws ConnectionClosed when the peer is gone.
  void Send(std::string_view payload);
  /// The next payload, waiting at most `timeout_s` (< 0: forever); nullopt on timeout. Throws
  /// ConnectionClosed at end of stream (with the bytes of a cut message, if any) and
  /// simspark::MessageError for a broken length prefix.
  std::optional<std::string> Receive(double timeout_s);
  /// Whether a whole payload can be read without waiting.
  bool HasMessage();
  /// Closes the socket now (idempotent).
  void Close();

  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  const std::string& peer() const { return peer_; }
  uint64_t bytes_sent() const { return bytes_sent_; }
  uint64_t bytes_received() const { return bytes_received_; }

 private:
  /// Reads what the socket has (waiting at most `timeout_s`); false on timeout.
  bool Fill(double timeout_s);

  int fd_ = -1;
  std::string peer_;
  FrameReader reader_;
  uint64_t bytes_sent_ = 0;
  uint64_t bytes_received_ = 0;
};

/// A listening TCP socket. Port 0 picks a free port (tests).
class Listener {
 public:
  /// Throws core::Error kRuntime when the port cannot be bound ("already in use by another
  /// server?").
  Listener(uint16_t port, const std::string& bind_host = "0.0.0.0");
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  /// The bound port.
  uint16_t port() const { return port_; }
  int fd() const { return fd_; }
  /// A new connection, waiting at most `timeout_s` (< 0: forever); nullopt on timeout.
  std::optional<Connection> Accept(double timeout_s);

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

}  // namespace simspark
