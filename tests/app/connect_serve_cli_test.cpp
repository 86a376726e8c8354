// holowalk connect and holowalk serve as a user runs them: usage errors, a refused connection,
// and one agent process playing in a serve process.

#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/app/run_command.h"
#include "simspark/net.h"

namespace {

// A port nobody listens on (bound, then released).
uint16_t FreePort() { return simspark::Listener(0, "127.0.0.1").port(); }

}  // namespace

TEST_CASE("connect: usage errors name the flag and the value", "[app][simspark]") {
  const std::string agent = " --agent params/agents/final.toml";
  auto r = RunHolowalk("connect --team T --team-size 12" + agent);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--team-size 12 is outside 1..11"));
  r = RunHolowalk("connect --team 'two words'" + agent);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--team `two words` must be one word"));
  r = RunHolowalk("connect --team T --server host:0" + agent);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--server `host:0`: the port `0` is not an integer in 1..65535"));
  r = RunHolowalk("connect --team T --unum 8 --team-size 9" + agent);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--unum 8 with --team-size 9"));
  r = RunHolowalk("serve --agents 0");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--agents 0 is outside 1..22"));
  r = RunHolowalk("serve --port 70000");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--port 70000 is outside 0..65535"));
}

TEST_CASE("connect: a refused connection is a clear error", "[app][simspark]") {
  const uint16_t port = FreePort();
  const auto r = RunHolowalk("connect --team T --agent params/agents/final.toml --server 127.0.0.1:" +
                             std::to_string(port));
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("cannot connect to 127.0.0.1:" + std::to_string(port)) &&
                        Catch::Contains("refused"));
  const auto json = nlohmann::json::parse(r.out);
  CHECK(json["failed_players"] == 1);
}

TEST_CASE("connect: an agent process plays in a serve process", "[app][simspark]") {
  const std::string port = std::to_string(FreePort());
  const auto dir = std::filesystem::temp_directory_path() / ("holowalk-serve-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string serve_out = (dir / "serve.json").string();
  const std::string serve = std::string("cd ") + HOLOWALK_SOURCE_DIR + " && " + HOLOWALK_BINARY +
                            " serve --profile fast --port " + port +
                            " --agents 1 --no-rules --sessions 1 >" + serve_out + " 2>" +
                            (dir / "serve.log").string() + " </dev/null & echo $! >" +
                            (dir / "pid").string();
  REQUIRE(std::system(serve.c_str()) == 0);
  // The server is up once its port answers.
  for (int i = 0; i < 100; ++i) {
    try {
      simspark::Connection::Open({"127.0.0.1", static_cast<uint16_t>(std::stoi(port))}, 1.0).Close();
      break;
    } catch (const core::Error&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  // The probe above was an agent that left in the lobby; the next one plays.
  const auto r = RunHolowalk("connect --team Probe --agent params/agents/final.toml --unum 3 --sync "
                             "--max-seconds 3 --server 127.0.0.1:" + port);
  CHECK(r.status == 0);
  const auto c = nlohmann::json::parse(r.out);
  CHECK(c["failed_players"] == 0);
  CHECK(c["side"] == "left");
  CHECK(c["score"]["left"] == 0);
  CHECK(c["players"][0]["cycles"] == 150);
  CHECK(c["players"][0]["end"] == "max cycles");
  // serve ends its one session when the agent left, with a record of it.
  std::string served;
  for (int i = 0; i < 100 && served.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    served = ReadWhole(serve_out);
  }
  REQUIRE(!served.empty());
  const auto s = nlohmann::json::parse(served);
  CHECK(s["format"] == "holowalk-serve/1");
  CHECK(s["agents"] == 1);
  CHECK(s["end"] == "agents gone");
  CHECK(s["cycles"].get<int>() >= 150);
  std::system(("kill $(cat " + (dir / "pid").string() + ") 2>/dev/null").c_str());
  std::filesystem::remove_all(dir);
}
