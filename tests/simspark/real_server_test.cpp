// Against a real rcssserver3d: started with scripts/simspark-local from the install prefix in
// HOLOWALK_SIMSPARK_PREFIX (default /usr/local) on test ports 3130/3230, stopped by PID after.
// Where no server is installed there the cases say SKIPPED and pass. Test processes share a
// lock file, so their servers (fixed ports) never overlap.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "simspark/effectors.h"
#include "simspark/monitor_client.h"
#include "simspark/net.h"
#include "simspark/perceptors.h"

namespace fs = std::filesystem;

namespace {

constexpr uint16_t kAgentPort = 3130;
constexpr uint16_t kMonitorPort = 3230;

std::string Prefix() {
  const char* p = std::getenv("HOLOWALK_SIMSPARK_PREFIX");
  return p ? p : "/usr/local";
}

std::string Script() { return std::string(HOLOWALK_SOURCE_DIR) + "/scripts/simspark-local"; }

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int Run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

// One server for the life of this test process.
class RealServer {
 public:
  RealServer() {
    lock_fd_ = ::open("/tmp/holowalk-simspark-test.lock", O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (lock_fd_ >= 0) ::flock(lock_fd_, LOCK_EX);
    dir_ = fs::temp_directory_path() / ("holowalk-simspark-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    status_ = Run(Script() + " version " + Prefix() + " >" + (dir_ / "version").string() +
                  " 2>" + (dir_ / "start.err").string());
    if (status_ != 0) return;
    version_ = ReadAll(dir_ / "version");
    while (!version_.empty() && std::isspace(static_cast<unsigned char>(version_.back())))
      version_.pop_back();
    status_ = Run(Script() + " start " + Prefix() + " " + std::to_string(kAgentPort) + " " +
                  std::to_string(kMonitorPort) + " >/dev/null 2>" + (dir_ / "start.err").string());
  }
  ~RealServer() {
    if (status_ != 77)
      Run(Script() + " stop " + Prefix() + " " + std::to_string(kAgentPort) + " >/dev/null 2>&1");
    if (lock_fd_ >= 0) ::close(lock_fd_);
    fs::remove_all(dir_);
  }
  bool up() const { return status_ == 0; }
  bool missing() const { return status_ == 77; }
  std::string log() const { return ReadAll(dir_ / "start.err"); }
  const std::string& version() const { return version_; }

 private:
  fs::path dir_;
  int status_ = -1;
  int lock_fd_ = -1;
  std::string version_;
};

bool ServerUp() {
  static RealServer server;
  if (server.missing()) {
    WARN("SKIPPED: no rcssserver3d installed in " << Prefix()
                                                   << " (set HOLOWALK_SIMSPARK_PREFIX; build one "
                                                      "with scripts/simspark-local build)");
    return false;
  }
  INFO(server.log());
  REQUIRE(server.up());
  static bool said = false;
  if (!said) std::cout << "real server: rcssserver3d " << server.version() << " in " << Prefix()
                       << "\n";
  said = true;
  return true;
}

/// One agent on the test server, stepped by hand in sync mode.
class Agent {
 public:
  Agent(int unum) : c_(simspark::Connection::Open({"localhost", kAgentPort}, 10.0)) {
    c_.Send(simspark::WriteScene(simspark::Scene{}));
    Next();
    c_.Send(simspark::WriteInit(unum, "holowalk") + "(syn)");
  }
  agent::Percept Next() {
    auto m = c_.Receive(20.0);
    REQUIRE(m.has_value());
    return tracker_.Complete(simspark::ReadPerceptors(*m));
  }
  void Reply() { c_.Send(simspark::WriteEffectors(agent::Action{}, true)); }
  const simspark::PerceptTracker& tracker() const { return tracker_; }

 private:
  simspark::Connection c_;
  simspark::PerceptTracker tracker_;
};

}  // namespace

TEST_CASE("the real server's monitor port describes the 0.7 field and SimSpark's play modes") {
  if (!ServerUp()) return;
  auto monitor = simspark::MonitorClient::Open({"localhost", kMonitorPort}, 10.0);
  const auto& game = monitor.scene().game();
  CHECK(game.parameters.at("FieldLength") > 0);
  CHECK(game.parameters.at("BallRadius") == Approx(0.042));
  REQUIRE(game.play_modes.size() >= 17);
  CHECK(game.play_modes[3] == "PlayOn");
  CHECK(!game.play_mode.empty());
}

TEST_CASE("a trainer's move puts a robot where it said, facing where it said") {
  if (!ServerUp()) return;
  // The trainer first: with an agent connected, a sync-mode server accepts a monitor only
  // once that agent sent (syn).
  auto trainer = simspark::MonitorClient::Open({"localhost", kMonitorPort}, 10.0);
  Agent agent(3);
  for (int i = 0; i < 5; ++i) {
    agent.Next();
    agent.Reply();
  }
  REQUIRE(agent.tracker().side() == agent::Side::kLeft);
  REQUIRE(agent.tracker().unum() == 3);
  // Field heading 90 deg (+y): SimSpark's raw yaw 0. In its own half: before kick-off the
  // referee moves a player found in the other half back to its own.
  trainer.Send(simspark::MoveAgent(3, agent::Side::kLeft, {-2.0, 3.0, 0.4}, 90.0));
  for (int i = 0; i < 50; ++i) {  // 1 s: the robot lands and stands on its (zero) joints
    agent.Next();
    agent.Reply();
    trainer.Poll();
  }
  trainer.Wait(2.0);
  const auto robot = trainer.scene().FindRobot(agent::Side::kLeft, 3);
  REQUIRE(robot.has_value());
  const Eigen::Vector3d p = robot->torso.translation();
  CHECK(p.x() == Approx(-2.0).margin(0.05));
  CHECK(p.y() == Approx(3.0).margin(0.05));
  CHECK(p.z() < 0.4);  // it fell or stood on the ground, below where it was put
  if (simspark::TorsoUprightness(robot->torso) > 0.9)
    CHECK(simspark::TorsoHeadingRad(robot->torso) * 180 / std::numbers::pi ==
          Approx(90.0).margin(5.0));
}

TEST_CASE("holowalk speed --server walks UT Austin Villa's released set forward in the real server") {
  if (!ServerUp()) return;
  fs::path out = fs::temp_directory_path() / ("holowalk-speed-" + std::to_string(::getpid()));
  const std::string command = std::string("cd ") + HOLOWALK_SOURCE_DIR + " && " +
                              HOLOWALK_BINARY + " speed --server localhost:" +
                              std::to_string(kAgentPort) +
                              " --monitor-port " + std::to_string(kMonitorPort) +
                              " --walk " + HOLOWALK_SOURCE_DIR +
                              "/params/sets/utaustinvilla-pos-t0.toml --direction forward --trials 1 "
                              "--stand-seconds 2 --seconds 4 --json >" +
                              out.string() + " 2>" + out.string() + ".err";
  const int status = Run(command);
  INFO(ReadAll(out.string() + ".err"));
  REQUIRE(status == 0);
  const auto j = nlohmann::json::parse(ReadAll(out));
  fs::remove(out);
  fs::remove(out.string() + ".err");
  CHECK(j["profile"] == "server unknown");
  CHECK(j["trials"] == 1);
  // Released forward speed in the real server is about 0.57 m/s; from a stop, 4 s cover well
  // over 1 m unless the walk or the measurement is broken.
  CHECK(j["per_trial"][0]["distance_m"].get<double>() > 1.0);
  CHECK(j["per_trial"][0]["distance_m"].get<double>() < 4.0);
  CHECK(std::abs(j["per_trial"][0]["drift_m"].get<double>()) < 1.0);
}

TEST_CASE("holowalk speed --server: usage errors before any connection") {
  auto run = [](const std::string& args) {
    fs::path out = fs::temp_directory_path() / ("holowalk-usage-" + std::to_string(::getpid()));
    const int status = Run(std::string(HOLOWALK_BINARY) + " speed --walk " + HOLOWALK_SOURCE_DIR +
                           "/params/sets/utaustinvilla-pos-t0.toml " + args + " >/dev/null 2>" +
                           out.string());
    const std::string err = ReadAll(out);
    fs::remove(out);
    return std::make_pair(status, err);
  };
  // Port 1: nothing listens there, so reaching the connection would be a runtime error (1).
  auto [status, err] = run("--server localhost:1 --db /tmp/holowalk-never.db");
  CHECK(status == 2);
  CHECK_THAT(err, Catch::Contains("--server with --db needs --server-version"));
  std::tie(status, err) = run("--server localhost:1 --profile faithful");
  CHECK(status == 2);
  CHECK_THAT(err, Catch::Contains("--profile faithful with --server"));
  std::tie(status, err) = run("--server localhost:1 --server-version 'rcss 0.7'");
  CHECK(status == 2);
  CHECK_THAT(err, Catch::Contains("must be one word"));
  std::tie(status, err) = run("--server localhost:1 --monitor-port 1 --server-version rcssserver3d-0.7.1");
  CHECK(status == 1);
  CHECK_THAT(err, Catch::Contains("localhost:1"));
  CHECK(!fs::exists("/tmp/holowalk-never.db"));
}
