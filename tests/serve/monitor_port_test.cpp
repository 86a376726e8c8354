// holowalk serve's monitor/trainer port: a trainer places a robot and the ball, sets the play
// mode and reads the monitor stream back; ground truth in vision for UT Austin Villa's
// optimisation agents.

#include "serve/monitor_port.h"

#include <catch2/catch.hpp>

#include <algorithm>

#include <cmath>
#include <future>
#include <numbers>
#include <regex>
#include <stdexcept>

#include "protocols/speed_run.h"
#include "serve/server.h"
#include "simspark/effectors.h"
#include "simspark/monitor_client.h"

namespace {

serve::ServeConfig TestConfig() {
  serve::ServeConfig c;
  c.profile = referee::PhysicsProfileKind::kFast;
  c.agent_port = 0;
  c.bind_host = "127.0.0.1";
  c.agents = 1;
  c.use_rules = false;
  c.initial_play_mode = agent::PlayMode::kPlayOn;
  c.silence_timeout_s = 20.0;
  return c;
}

// Scene, init as left #4, then zero velocities and (syn) until the server closes; every
// perceptor message received.
std::vector<std::string> StandingAgent(uint16_t port, int max_cycles) {
  simspark::Connection c = simspark::Connection::Open({"127.0.0.1", port}, 5.0);
  std::vector<std::string> got;
  c.Send(simspark::WriteScene({}));
  got.push_back(*c.Receive(10.0));
  c.Send(simspark::WriteInit(4, "Trained") + "(syn)");
  try {
    for (int i = 0; i < max_cycles; ++i) {
      auto m = c.Receive(10.0);
      if (!m) break;
      got.push_back(*m);
      c.Send("(syn)");
    }
  } catch (const simspark::ConnectionClosed&) {
  }
  return got;
}

simspark::AgentCommand PlaceAgent(int unum, const Eigen::Vector3d& pos_m) {
  simspark::AgentCommand a;
  a.unum = unum;
  a.team = simspark::TrainerTeam::kLeft;
  a.pos_m = pos_m;
  return a;
}

double HeadingDeg(const Eigen::Isometry3d& torso) {
  return simspark::TorsoHeadingRad(torso) * 180.0 / std::numbers::pi;
}

}  // namespace

TEST_CASE("serve's monitor port: a trainer moves the robot and the ball and sets the play mode",
          "[serve]") {
  serve::ServeConfig config = TestConfig();
  config.max_cycles = 3000;  // killsim ends it long before
  serve::Server server(config);
  serve::MonitorPort monitor(0, "127.0.0.1");
  server.SetMonitorHook(&monitor);

  auto agent = std::async(std::launch::async, [&] { return StandingAgent(server.agent_port(), 3000); });
  struct Seen {
    Eigen::Isometry3d before, moved, placed;
    std::string mode_before, mode_after;
    Eigen::Vector3d ball;
    int robots = 0;
    int meshes = 0;                 // mesh nodes in the scene
    int left_heads = 0;             // models/naohead.obj in the left team's material
    double head_above_torso_m = 0;  // the head mesh's node above the torso centre
  };
  auto trainer = std::async(std::launch::async, [&] {
    Seen seen;
    auto t = simspark::MonitorClient::Open({"127.0.0.1", monitor.port()}, 20.0);
    auto wait = [&](int messages) {  // no Catch2 assertions off the main thread
      for (int i = 0; i < messages; ++i)
        if (!t.Wait(10.0)) throw std::runtime_error("no monitor message for 10 s");
    };
    wait(2);
    seen.robots = static_cast<int>(t.scene().Robots().size());
    const auto& nodes = t.scene().nodes();
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].kind != simspark::SceneNode::Kind::kMesh) continue;
      ++seen.meshes;
      const auto& m = nodes[i].materials;
      if (nodes[i].mesh == "models/naohead.obj" &&
          std::find(m.begin(), m.end(), "matLeft") != m.end()) {
        ++seen.left_heads;
        seen.head_above_torso_m = t.scene().WorldTransform(nodes[i].parent)(2, 3) -
                                  t.scene().FindRobot(agent::Side::kLeft, 4).value().torso.translation().z();
      }
    }
    seen.before = t.scene().FindRobot(agent::Side::kLeft, 4).value().torso;
    seen.mode_before = t.scene().game().play_mode;
    t.Send(simspark::MoveAgent(4, agent::Side::kLeft, {1.0, 2.0, 0.4}, 90.0));
    wait(3);
    seen.moved = t.scene().FindRobot(agent::Side::kLeft, 4).value().torso;
    // What UT Austin Villa's walk-forward agent sends, in one message.
    t.Send(std::vector<simspark::TrainerCommand>{
        simspark::PlayModeCommand{"BeforeKickOff"},
        simspark::BallCommand{Eigen::Vector3d(0, -6, 0.042), Eigen::Vector3d::Zero()},
        PlaceAgent(4, Eigen::Vector3d(-1.0, -2.0, 0.4)),
        simspark::KickOffCommand{simspark::TrainerTeam::kLeft}});
    wait(3);
    seen.placed = t.scene().FindRobot(agent::Side::kLeft, 4).value().torso;
    seen.mode_after = t.scene().game().play_mode;
    seen.ball = t.scene().BallPosition().value();
    t.Send(simspark::KillSimCommand{});
    return seen;
  });
  const serve::SessionResult result = server.RunSession();
  const Seen seen = trainer.get();
  agent.get();

  CHECK(result.end == "stopped");  // (killsim)
  CHECK(seen.robots == 1);
  // Every meshed body of the robot (torso, head, 2 x upper arm, lower arm, thigh, shank, foot)
  // and the ball; the head's mesh sits on the neck, 0.1-0.25 m above the torso centre.
  CHECK(seen.meshes == 1 + 1 + 2 * 5 + 1);
  CHECK(seen.left_heads == 1);
  CHECK(seen.head_above_torso_m > 0.1);
  CHECK(seen.head_above_torso_m < 0.25);
  // SimSpark's init placement of left #4 is (-9.7, 2.6), facing +x.
  CHECK(seen.before.translation().x() == Approx(-9.7).margin(0.02));
  CHECK(seen.before.translation().y() == Approx(2.6).margin(0.02));
  CHECK(HeadingDeg(seen.before) == Approx(0.0).margin(2.0));
  // move: at (1, 2), upright, facing +y (raw yaw 0), within a few cycles of standing on it.
  CHECK(seen.moved.translation().x() == Approx(1.0).margin(0.02));
  CHECK(seen.moved.translation().y() == Approx(2.0).margin(0.02));
  CHECK(HeadingDeg(seen.moved) == Approx(90.0).margin(2.0));
  CHECK(simspark::TorsoUprightness(seen.moved) > 0.95);
  // pos: moved rigidly, the orientation kept.
  CHECK(seen.placed.translation().x() == Approx(-1.0).margin(0.02));
  CHECK(seen.placed.translation().y() == Approx(-2.0).margin(0.02));
  CHECK(HeadingDeg(seen.placed) == Approx(90.0).margin(2.0));
  CHECK(seen.mode_before == "PlayOn");
  CHECK(seen.mode_after == "BeforeKickOff");
  CHECK(seen.ball.head<2>().isApprox(Eigen::Vector2d(0, -6), 1e-3));
  // The kick-off is not carried out (no rules in this session): counted, not applied.
  CHECK(monitor.stats().commands == 5);  // move, playMode, ball, pos, killsim
  CHECK(monitor.stats().skipped == 1);
  CHECK(monitor.stats().messages_sent >= 8);
}

TEST_CASE("serve --ground-truth: vision carries the head's true position and facing and the ball's",
          "[serve]") {
  serve::ServeConfig config = TestConfig();
  config.ground_truth = true;
  config.max_cycles = 30;
  serve::Server server(config);
  auto agent = std::async(std::launch::async, [&] { return StandingAgent(server.agent_port(), 40); });
  server.RunSession();
  const auto messages = agent.get();
  const std::regex truth(
      R"(\(mypos (-?[0-9.]+) (-?[0-9.]+) (-?[0-9.]+)\) \(myorien (-?[0-9.]+)\) \(ballpos (-?[0-9.]+) (-?[0-9.]+) (-?[0-9.]+)\)\))");
  int seen = 0;
  for (const auto& m : messages) {
    std::smatch g;
    if (m.find("(See") == std::string::npos) {
      CHECK(m.find("(mypos") == std::string::npos);  // only in vision messages
      continue;
    }
    REQUIRE(std::regex_search(m, g, truth));
    ++seen;
    // Left #4's init placement (-9.7, 2.6) facing +x; the head 0.155 m above the torso centre.
    CHECK(std::stod(g[1]) == Approx(-9.7).margin(0.05));
    CHECK(std::stod(g[2]) == Approx(2.6).margin(0.05));
    CHECK(std::stod(g[3]) > 0.4);
    CHECK(std::stod(g[4]) == Approx(0.0).margin(3.0));
    CHECK(std::stod(g[5]) == Approx(0.0).margin(0.01));  // the ball on the centre spot
    CHECK(std::stod(g[6]) == Approx(0.0).margin(0.01));
  }
  CHECK(seen >= 8);  // vision every third cycle
}
