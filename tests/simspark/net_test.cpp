#include "simspark/net.h"

#include <catch2/catch.hpp>

#include <sys/socket.h>

#include <thread>

#include "simspark/framing.h"
#include "simspark/sexp.h"

TEST_CASE("framing: 4-byte big-endian lengths, reassembled from any cut", "[simspark]") {
  const std::string bytes = simspark::Frame("(syn)") + simspark::Frame("") + simspark::Frame(std::string(300, 'x'));
  CHECK(bytes.substr(0, 4) == std::string("\0\0\0\x05", 4));
  CHECK(bytes.substr(9, 4) == std::string("\0\0\0\0", 4));
  CHECK(bytes.substr(13, 4) == std::string("\0\0\x01\x2c", 4));
  for (size_t cut = 1; cut < bytes.size(); cut += 7) {
    simspark::FrameReader reader;
    std::vector<std::string> got;
    for (size_t at = 0; at < bytes.size(); at += cut) {
      reader.Append(std::string_view(bytes).substr(at, cut));
      while (auto m = reader.Next()) got.push_back(*m);
    }
    REQUIRE(got.size() == 3);
    CHECK(got[0] == "(syn)");
    CHECK(got[1].empty());
    CHECK(got[2].size() == 300);
    CHECK(reader.pending_bytes() == 0);
  }
}

TEST_CASE("framing: a length over the limit is refused, naming its bytes", "[simspark]") {
  simspark::FrameReader reader(1000);
  reader.Append(simspark::Frame("(a)"));
  reader.Append("GET / HTTP/1.1\r\n");
  CHECK(reader.Next() == std::optional<std::string>("(a)"));
  CHECK(reader.HasFrame());
  CHECK_THROWS_WITH(reader.Next(), Catch::Contains("length prefix 47 45 54 20 at stream byte 7") &&
                                       Catch::Contains("more than the 1000 accepted"));
}

TEST_CASE("endpoints: HOST[:PORT] with clear errors", "[simspark]") {
  CHECK(simspark::ParseEndpoint("example.org", 3100).str() == "example.org:3100");
  CHECK(simspark::ParseEndpoint("10.0.0.2:3110", 3100).port == 3110);
  CHECK(simspark::ParseEndpoint(":3200", 3100).host == "localhost");
  CHECK_THROWS_WITH(simspark::ParseEndpoint("host:0", 3100), Catch::Contains("--server `host:0`: the port `0`"));
  CHECK_THROWS_WITH(simspark::ParseEndpoint("host:99999", 3100), Catch::Contains("1..65535"));
  CHECK_THROWS_WITH(simspark::ParseEndpoint("host:", 3100, "--monitor"), Catch::Contains("--monitor"));
  CHECK_THROWS_WITH(simspark::ParseEndpoint("", 3100), Catch::Contains("empty"));
}

TEST_CASE("connections: messages both ways, timeouts, refused and closed peers", "[simspark]") {
  simspark::Listener listener(0, "127.0.0.1");
  const uint16_t port = listener.port();
  REQUIRE(port > 0);
  std::thread server([&] {
    auto c = listener.Accept(5.0);
    REQUIRE(c);
    auto m = c->Receive(5.0);
    REQUIRE(m);
    c->Send("echo " + *m);
    c->Send(std::string(100'000, 'y'));
    // Closes in the middle of a message.
    const std::string half = simspark::Frame("(cut short)").substr(0, 7);
    ::send(c->fd(), half.data(), half.size(), 0);
  });
  simspark::Connection client = simspark::Connection::Open({"127.0.0.1", port}, 5.0);
  CHECK_FALSE(client.Receive(0.05));  // nothing yet: a timeout, not an error
  client.Send("(scene x)");
  CHECK(client.Receive(5.0) == std::optional<std::string>("echo (scene x)"));
  CHECK(client.Receive(5.0)->size() == 100'000);
  server.join();
  CHECK_THROWS_AS(client.Receive(5.0), simspark::ConnectionClosed);
  CHECK_FALSE(client.is_open());
  CHECK_THROWS_WITH(client.Send("(syn)"), Catch::Contains("is closed"));

  // Nobody listens on a port just released.
  uint16_t free_port = 0;
  { free_port = simspark::Listener(0, "127.0.0.1").port(); }
  CHECK_THROWS_WITH(simspark::Connection::Open({"127.0.0.1", free_port}, 2.0),
                    Catch::Contains("cannot connect to 127.0.0.1:" + std::to_string(free_port)) &&
                        Catch::Contains("refused"));
  CHECK_THROWS_WITH(simspark::Listener(port == 0 ? 1 : listener.port(), "127.0.0.1"),
                    Catch::Contains("cannot listen on 127.0.0.1"));
  CHECK_THROWS_WITH(simspark::Connection::Open({"no-such-host.invalid", 3100}, 2.0),
                    Catch::Contains("cannot resolve host `no-such-host.invalid`"));
}
