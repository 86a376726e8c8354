#include "simspark/net.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "simspark/sexp.h"

namespace simspark {

namespace {

std::string SystemError(int error) { return std::strerror(error); }

int PollMs(double timeout_s) {
  if (timeout_s < 0) return -1;
  return static_cast<int>(std::min(timeout_s * 1000.0, 2.0e9));
}

// Waits for `events` on `fd`; false on timeout. Retries on EINTR.
bool WaitFor(int fd, short events, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(std::max(0.0, timeout_s));
  for (;;) {
    pollfd p{fd, events, 0};
    double left_s = timeout_s;
    if (timeout_s >= 0)
      left_s = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    const int r = ::poll(&p, 1, timeout_s < 0 ? -1 : PollMs(std::max(0.0, left_s)));
    if (r > 0) return true;
    if (r == 0) return false;
    if (errno != EINTR) throw core::RuntimeError("poll failed: {}", SystemError(errno));
  }
}

void NoDelay(int fd) {
  int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

}  // namespace

std::string Endpoint::str() const { return fmt::format("{}:{}", host, port); }

Endpoint ParseEndpoint(std::string_view text, uint16_t default_port, std::string_view flag) {
  Endpoint e;
  const size_t colon = text.rfind(':');
  e.host = std::string(colon == std::string_view::npos ? text : text.substr(0, colon));
  if (e.host.empty()) e.host = "localhost";
  e.port = default_port;
  if (colon != std::string_view::npos) {
    const std::string_view p = text.substr(colon + 1);
    int port = 0;
    const auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), port);
    if (p.empty() || ec != std::errc() || ptr != p.data() + p.size() || port < 1 || port > 65535)
      throw core::UsageError("{} `{}`: the port `{}` is not an integer in 1..65535 (expected "
                             "HOST[:PORT])",
                             flag, text, p);
    e.port = static_cast<uint16_t>(port);
  }
  if (text.empty()) throw core::UsageError("{} is empty (expected HOST[:PORT])", flag);
  return e;
}

Connection Connection::Open(const Endpoint& server, double timeout_s) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(server.port);
  if (const int r = ::getaddrinfo(server.host.c_str(), port.c_str(), &hints, &found); r != 0)
    throw core::RuntimeError("cannot resolve host `{}`: {}", server.host, ::gai_strerror(r));
  std::string last_error = "no address";
  for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int flags = ::fcntl(fd, F_GETFL);
    ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    int r = ::connect(fd, a->ai_addr, a->ai_addrlen);
    int error = r == 0 ? 0 : errno;
    if (r != 0 && errno == EINPROGRESS) {
      if (!WaitFor(fd, POLLOUT, timeout_s)) {
        error = ETIMEDOUT;
      } else {
        socklen_t len = sizeof error;
        ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &len);
      }
    }
    if (error == 0) {
      ::fcntl(fd, F_SETFL, flags);
      NoDelay(fd);
      ::freeaddrinfo(found);
      return Connection(fd, server.str());
    }
    last_error = SystemError(error);
    ::close(fd);
  }
  ::freeaddrinfo(found);
  throw core::RuntimeError("cannot connect to {}: {} (is a SimSpark server listening there?)",
                           server.str(), last_error);
}

Connection::Connection(int fd, std::string peer, uint32_t max_frame_bytes)
    : fd_(fd), peer_(std::move(peer)), reader_(max_frame_bytes) {}

Connection::~Connection() { Close(); }

Connection::Connection(Connection&& other) noexcept
    : fd_(other.fd_),
      peer_(std::move(other.peer_)),
      reader_(std::move(other.reader_)),
      bytes_sent_(other.bytes_sent_),
      bytes_received_(other.bytes_received_) {
  other.fd_ = -1;
}

Connection& Connection::operator=(Connection&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = other.fd_;
    peer_ = std::move(other.peer_);
    reader_ = std::move(other.reader_);
    bytes_sent_ = other.bytes_sent_;
    bytes_received_ = other.bytes_received_;
    other.fd_ = -1;
  }
  return *this;
}

void Connection::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void Connection::Send(std::string_view payload) {
  if (fd_ < 0) throw ConnectionClosed(fmt::format("connection to {} is closed", peer_));
  const std::string bytes = Frame(payload);
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      if (error == EPIPE || error == ECONNRESET)
        throw ConnectionClosed(fmt::format("{} closed the connection ({})", peer_, SystemError(error)));
      throw core::RuntimeError("sending to {} failed: {}", peer_, SystemError(error));
    }
    sent += static_cast<size_t>(n);
  }
  bytes_sent_ += bytes.size();
}

bool Connection::Fill(double timeout_s) {
  if (fd_ < 0) throw ConnectionClosed(fmt::format("connection to {} is closed", peer_));
  if (!WaitFor(fd_, POLLIN, timeout_s)) return false;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n > 0) {
      reader_.Append(std::string_view(buffer, static_cast<size_t>(n)));
      bytes_received_ += static_cast<uint64_t>(n);
      return true;
    }
    if (n < 0 && errno == EINTR) continue;
    const int error = n == 0 ? 0 : errno;
    const size_t cut = reader_.pending_bytes();
    Close();
    throw ConnectionClosed(fmt::format(
        "{} closed the connection{}{}", peer_, error ? fmt::format(" ({})", SystemError(error)) : "",
        cut ? fmt::format(" in the middle of a message ({} bytes of it received)", cut) : ""));
  }
}

std::optional<std::string> Connection::Receive(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(std::max(0.0, timeout_s));
  for (;;) {
    if (auto message = reader_.Next()) return message;
    double left_s = -1.0;
    if (timeout_s >= 0) {
      left_s = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left_s <= 0 && !WaitFor(fd_, POLLIN, 0.0)) return std::nullopt;
      left_s = std::max(0.0, left_s);
    }
    if (!Fill(left_s)) return std::nullopt;
  }
}

bool Connection::HasMessage() {
  for (;;) {
    if (reader_.HasFrame()) return true;
    if (fd_ < 0 || !WaitFor(fd_, POLLIN, 0.0)) return false;
    Fill(0.0);
  }
}

Listener::Listener(uint16_t port, const std::string& bind_host) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw core::RuntimeError("cannot create a socket: {}", SystemError(errno));
  int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  if (::inet_pton(AF_INET, bind_host.c_str(), &address.sin_addr) != 1) {
    ::close(fd_);
    throw core::UsageError("bind address `{}` is not an IPv4 address", bind_host);
  }
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(fd_, 64) != 0) {
    const int error = errno;
    ::close(fd_);
    throw core::RuntimeError("cannot listen on {}:{}: {}{}", bind_host, port, SystemError(error),
                             error == EADDRINUSE ? " (another server is using the port?)" : "");
  }
  socklen_t len = sizeof address;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &len);
  port_ = ntohs(address.sin_port);
}

Listener::~Listener() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<Connection> Listener::Accept(double timeout_s) {
  if (!WaitFor(fd_, POLLIN, timeout_s)) return std::nullopt;
  sockaddr_in peer{};
  socklen_t len = sizeof peer;
  const int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_CLOEXEC);
  if (fd < 0) {
    if (errno == EINTR || errno == EAGAIN || errno == ECONNABORTED) return std::nullopt;
    throw core::RuntimeError("accept on port {} failed: {}", port_, SystemError(errno));
  }
  NoDelay(fd);
  char host[INET_ADDRSTRLEN] = "?";
  ::inet_ntop(AF_INET, &peer.sin_addr, host, sizeof host);
  return Connection(fd, fmt::format("{}:{}", host, ntohs(peer.sin_port)));
}

}  // namespace simspark
