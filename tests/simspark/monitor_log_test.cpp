// SimSpark monitor logs (simspark/monitor_log.h): what the writer writes reads back through the
// project's S-expression reader into the same scene, frame by frame.

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "agent/body_pose.h"
#include "simspark/monitor_log.h"
#include "simspark/sexp.h"

namespace {

simspark::MonitorLog TwoRobots(int frames) {
  simspark::MonitorLog log;
  log.team_left = "Final-L";
  log.team_right = "Initial-R";
  for (int f = 0; f < frames; ++f) {
    simspark::MonitorFrame m;
    m.time_s = 0.1 * f;
    m.game_time_s = 0.1 * f;
    m.play_mode = f < 2 ? agent::PlayMode::kBeforeKickOff : agent::PlayMode::kPlayOn;
    m.score_left = f >= 5 ? 1 : 0;
    m.ball_m = {0.1 * f, 0.0, 0.042};
    for (int r = 0; r < 2; ++r) {
      Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
      torso.translate(Eigen::Vector3d(r ? 3.0 : -3.0, 0.02 * f, 0.38));
      torso.rotate(Eigen::AngleAxisd(0.1 * f + r, Eigen::Vector3d::UnitZ()));
      agent::JointArray<double> q{};
      for (int j = 0; j < agent::kNumJoints; ++j) q[j] = 0.2 * std::sin(0.5 * f + j);
      m.robots.push_back({r ? agent::Side::kRight : agent::Side::kLeft, r + 1, agent::BodyPoses(torso, q)});
    }
    log.frames.push_back(m);
  }
  return log;
}

// The wrappers of robots: top-level transforms whose first child carries naobody0.
std::vector<size_t> RobotWrappers(const std::vector<simspark::MonitorNode>& nodes) {
  std::vector<size_t> out;
  for (size_t k = 0; k + 3 < nodes.size(); ++k)
    if (nodes[k].depth == 0 && nodes[k + 1].depth == 1 && nodes[k + 3].mesh == "models/naobody0.obj")
      out.push_back(k);
  return out;
}

// Per robot, the node index of each body (Body order), from the server's body order.
std::vector<std::array<size_t, agent::kNumBodies>> BodyNodes(const std::vector<simspark::MonitorNode>& nodes) {
  std::vector<std::array<size_t, agent::kNumBodies>> out;
  for (const size_t w : RobotWrappers(nodes)) {
    std::array<size_t, agent::kNumBodies> index{};
    size_t next = 0;
    for (size_t k = w + 1; k < nodes.size() && nodes[k].depth > 0 && next < agent::kNumBodies; ++k)
      if (nodes[k].depth == 1)
        index[static_cast<size_t>(simspark::ServerBodyOrder()[next++])] = k;
    out.push_back(index);
  }
  return out;
}

// The server's messages of the committed capture (lines "< PAYLOAD", backslash escapes).
std::vector<std::string> ServerMessages() {
  std::ifstream in(std::string(HOLOWALK_SOURCE_DIR) + "/tests/simspark/data/monitor.txt");
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("< ", 0) != 0) continue;
    std::string m;
    for (size_t i = 2; i < line.size(); ++i) {
      if (line[i] != '\\' || i + 1 >= line.size()) {
        m += line[i];
        continue;
      }
      const char e = line[++i];
      if (e == 'n') m += '\n';
      else if (e == 'r') m += '\r';
      else if (e == 't') m += '\t';
      else if (e == 'x' && i + 2 < line.size()) {
        m += static_cast<char>(std::stoi(line.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else m += e;
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace

TEST_CASE("a monitor log reads back: a full scene, then updates of the same nodes", "[simspark][monitor]") {
  const simspark::MonitorLog log = TwoRobots(12);
  const std::string text = simspark::WriteMonitorLog(log);
  const auto messages = simspark::ReadMonitorLog(text);
  REQUIRE(messages.size() == 12);
  CHECK(messages[0].full);
  for (size_t i = 1; i < messages.size(); ++i) CHECK_FALSE(messages[i].full);

  // Game state: the header carries the field, the play modes and the teams; updates carry the
  // time and only what changed.
  const auto& head = messages[0].state;
  CHECK(head.at("FieldLength") == std::vector<std::string>{"21.0000"});
  CHECK(head.at("team_left") == std::vector<std::string>{"Final-L"});
  CHECK(head.at("play_modes").size() == 17);
  CHECK(head.at("play_modes")[1] == "KickOff_Left");
  CHECK(head.at("play_mode") == std::vector<std::string>{"0"});
  CHECK(messages[1].state.count("play_mode") == 0);
  CHECK(messages[2].state.at("play_mode") == std::vector<std::string>{"3"});
  CHECK(messages[5].state.at("score_left") == std::vector<std::string>{"1"});
  CHECK(messages[6].state.count("score_left") == 0);
  CHECK(messages[7].state.at("time") == std::vector<std::string>{"0.7000"});

  // The ball, then per robot an identity transform holding its 23 bodies in the server's order,
  // each with its mesh, team and number.
  const auto scenes = simspark::ResolveMonitorScenes(messages);
  const auto bodies = BodyNodes(scenes[0]);
  REQUIRE(bodies.size() == 2);
  CHECK(scenes[0][1].mesh == "models/soccerball.obj");
  const auto& torso_mesh = scenes[0][bodies[0][0] + 2];  // under the turned transform
  CHECK(torso_mesh.mesh == "models/naobody0.obj");
  CHECK(torso_mesh.materials == std::vector<std::string>{"matNum1", "matLeft", "matType0", "naowhite"});
  CHECK(scenes[0][bodies[1][static_cast<size_t>(agent::Body::kRFoot)] + 1].mesh == "models/rfoot.obj");
  CHECK(scenes[0][bodies[1][static_cast<size_t>(agent::Body::kRThigh)] + 1].materials ==
        std::vector<std::string>{"matNum2", "matRight", "naowhite"});

  // Frame by frame, every body where the log was given it (4 decimals; a transform is resent
  // when an entry moved more than 0.005, as the server does).
  for (size_t f = 0; f < scenes.size(); ++f)
    for (size_t r = 0; r < 2; ++r)
      for (int b = 0; b < agent::kNumBodies; ++b) {
        const auto pose = simspark::NodeTransform(scenes[f][bodies[r][static_cast<size_t>(b)]]);
        const auto& want = log.frames[f].robots[r].bodies[static_cast<size_t>(b)];
        CHECK((pose.translation() - want.translation()).cwiseAbs().maxCoeff() <= 0.005 + 1e-4);
        CHECK((pose.linear() - want.linear()).cwiseAbs().maxCoeff() <= 0.005 + 1e-4);
      }
  const auto ball = simspark::NodeTransform(scenes[11][0]);
  CHECK((ball.translation() - log.frames[11].ball_m).norm() < 1e-4);
}

TEST_CASE("a real server's monitor stream reads back, and holowalk's robots look like its robots",
          "[simspark][monitor]") {
  // rcssserver3d 0.7.1's monitor port (tests/simspark/data/README.md): full scenes, then
  // updates; a trainer moved agent 2 to (-1.5, 0.3) facing 90 deg, later to (-1.5, 0.6).
  const std::vector<std::string> server = ServerMessages();
  REQUIRE(server.size() >= 17);
  std::string joined;
  for (const auto& m : server) joined += m + "\n";
  const auto messages = simspark::ReadMonitorLog(joined);
  const auto scenes = simspark::ResolveMonitorScenes(messages);  // the updates fit the header
  const auto& header = messages[2];  // the scene once both robots joined
  REQUIRE(header.full);

  // The game state: every predicate holowalk writes is one the server writes, and the 2011
  // play modes are the server's first 17.
  const simspark::MonitorLog ours = TwoRobots(2);
  const auto mine = simspark::ReadMonitorLog(simspark::WriteMonitorLog(ours));
  // (The capture had a left team only, so its header has no team_right.)
  for (const auto& [name, args] : mine[0].state)
    if (name != "team_right") CHECK(header.state.count(name) == 1);
  const auto& modes = header.state.at("play_modes");
  REQUIRE(modes.size() >= 17);
  CHECK(std::vector<std::string>(modes.begin(), modes.begin() + 17) == mine[0].state.at("play_modes"));

  // A robot's subtree: the same nodes (kinds, nesting, meshes, materials) in the same order.
  auto subtree = [](const std::vector<simspark::MonitorNode>& nodes, size_t wrapper) {
    std::vector<std::string> out;
    for (size_t k = wrapper + 1; k < nodes.size() && nodes[k].depth > nodes[wrapper].depth; ++k) {
      std::string materials;
      for (const auto& m : nodes[k].materials) materials += " " + m;
      out.push_back(fmt::format("{} {} {} [{}]", nodes[k].depth - nodes[wrapper].depth, nodes[k].kind,
                                nodes[k].mesh, materials));
    }
    return out;
  };
  const auto server_robots = RobotWrappers(header.nodes);
  REQUIRE(server_robots.size() == 2);
  const auto our_robots = RobotWrappers(mine[0].nodes);
  CHECK(subtree(mine[0].nodes, our_robots[0]) == subtree(header.nodes, server_robots[0]));

  // Frame contents: after the trainer's (move -1.5 0.3 0.4 90), agent 2's torso transform is a
  // field-frame pose in holowalk's convention: the torso centre at (-1.5, 0.3), and the rotation
  // taking the construction frame (the robot faces +y) to the field: Rz(90 deg), so it faces 180
  // deg (a beam or move to angle a is Rz(a); holowalk's heading-0 robot is Rz(-90 deg)).
  const auto torso = simspark::NodeTransform(scenes[6][server_robots[1] + 1]);
  CHECK(torso.translation().x() == Approx(-1.5).margin(0.02));
  CHECK(torso.translation().y() == Approx(0.3).margin(0.02));
  const Eigen::Vector3d facing = torso.linear() * Eigen::Vector3d::UnitY();
  CHECK(std::abs(std::atan2(facing.y(), facing.x()) * 180 / std::numbers::pi) == Approx(180).margin(3));
  CHECK((torso.linear() * Eigen::Vector3d::UnitZ()).z() > 0.99);
  simspark::MonitorLog placed = TwoRobots(1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = torso.translation();
  pose.linear() = torso.linear();
  placed.frames[0].robots[1].bodies = agent::BodyPoses(pose, agent::JointArray<double>{});
  const auto written = simspark::ResolveMonitorScenes(simspark::ReadMonitorLog(simspark::WriteMonitorLog(placed)));
  const auto back = simspark::NodeTransform(written[0][BodyNodes(written[0])[1][0]]);
  CHECK((back.matrix() - torso.matrix()).cwiseAbs().maxCoeff() < 1e-4);
}

TEST_CASE("a malformed monitor log names its line", "[simspark][monitor]") {
  const std::string good = simspark::WriteMonitorLog(TwoRobots(2));
  CHECK_THROWS_WITH(simspark::ReadMonitorLog(good + "((time 1)(RDS 0 1)((nd (SLT 1 2 3))\n"),
                    Catch::Contains("monitor log line 3"));
  CHECK_THROWS_WITH(simspark::ReadMonitorLog("((time 1))(XYZ 0 1)()\n"),
                    Catch::Contains("RSG 0 1"));
  // An update listing fewer nodes than the scene it updates.
  const auto first_line = good.substr(0, good.find('\n') + 1);
  CHECK_THROWS_WITH(simspark::ResolveMonitorScenes(simspark::ReadMonitorLog(first_line + "((time 1))(RDS 0 1)((nd))\n")),
                    Catch::Contains("an update of 1 nodes"));
}
