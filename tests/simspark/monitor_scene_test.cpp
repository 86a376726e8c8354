// The monitor stream: holowalk's writer (holowalk serve's monitor port) and reader (a trainer's
// view of the real server) agree, updates carry only what moved, and bad streams give errors
// naming the bytes.

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "simspark/monitor_scene.h"
#include "simspark/monitor_writer.h"
#include "simspark/sexp.h"

using Catch::Matchers::Contains;
using simspark::MonitorScene;
using simspark::MonitorSnapshot;
using simspark::MonitorStreamWriter;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Isometry3d Pose(double x, double y, double z, double heading_deg) {
  // The model faces +y at zero rotation: facing `heading_deg` (0 = +x) is a yaw of heading - 90.
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translate(Eigen::Vector3d(x, y, z));
  p.rotate(Eigen::AngleAxisd((heading_deg - 90.0) * kDeg, Eigen::Vector3d::UnitZ()));
  return p;
}

MonitorSnapshot TwoRobots() {
  MonitorSnapshot s;
  s.time_s = 12.34;
  s.play_mode = "PlayOn";
  s.score_left = 1;
  s.team_left = "holowalk";
  s.team_right = "other";
  simspark::MonitorRobotSnapshot a;
  a.side = agent::Side::kLeft;
  a.unum = 2;
  a.torso = Pose(-12.0, 0.5, 0.385, 0.0);
  a.parts.push_back({"models/rthigh.obj", Pose(-12.0, 0.45, 0.23, 0.0), {0.07, 0.07, 0.14}, {}});
  simspark::MonitorRobotSnapshot b;
  b.side = agent::Side::kRight;
  b.unum = 11;
  b.robot_type = 2;
  b.torso = Pose(3.25, -1.0, 0.385, 135.0);
  s.robots = {a, b};
  s.ball_m = Eigen::Vector3d(0.5, -9.0, 0.042);
  return s;
}

}  // namespace

TEST_CASE("the reader recovers the robots, ball and game state the writer described") {
  MonitorStreamWriter writer(simspark::Field2011Parameters());
  MonitorScene scene;
  const std::string header = writer.Next(TwoRobots());
  CHECK_THAT(header, Contains("(RSG 0 1)") && Contains("models/naobody0.obj"));
  scene.Read(header);
  REQUIRE(scene.full_descriptions() == 1);

  const auto robots = scene.Robots();
  REQUIRE(robots.size() == 2);
  CHECK(robots[0].side == agent::Side::kLeft);
  CHECK(robots[0].unum == 2);
  CHECK(robots[0].torso.translation().isApprox(Eigen::Vector3d(-12.0, 0.5, 0.385), 1e-6));
  CHECK(simspark::TorsoHeadingRad(robots[0].torso) == Approx(0.0).margin(1e-6));
  CHECK(simspark::TorsoUprightness(robots[0].torso) == Approx(1.0));
  CHECK(robots[1].side == agent::Side::kRight);
  CHECK(robots[1].unum == 11);
  CHECK(robots[1].robot_type == 2);
  CHECK(simspark::TorsoHeadingRad(robots[1].torso) == Approx(135.0 * kDeg).epsilon(1e-5));
  CHECK(scene.FindRobot(agent::Side::kRight, 11)->torso_node == robots[1].torso_node);
  CHECK(!scene.FindRobot(agent::Side::kLeft, 11));
  CHECK(scene.BallPosition()->isApprox(Eigen::Vector3d(0.5, -9.0, 0.042), 1e-6));

  const auto& g = scene.game();
  CHECK(g.time_s == Approx(12.34));
  CHECK(g.play_mode == "PlayOn");
  CHECK(g.score_left == 1);
  CHECK(g.score_right == 0);
  CHECK(g.team_right == "other");
  CHECK(g.parameters.at("FieldLength") == 21.0);
  CHECK(g.parameters.at("RuleHalfTime") == 300.0);
}

TEST_CASE("an update carries a transform only when an element moved by more than 0.005") {
  MonitorStreamWriter writer(simspark::Field2011Parameters());
  MonitorScene scene;
  MonitorSnapshot s = TwoRobots();
  scene.Read(writer.Next(s));

  s.time_s += 0.04;
  s.robots[0].torso.translation().x() += 0.004;  // below the threshold: not sent
  s.robots[1].torso.translation().y() += 0.25;   // sent
  s.play_mode = "Goal_Left";
  s.score_left = 2;
  const std::string update = writer.Next(s);
  CHECK_THAT(update, Contains("(RDS 0 1)"));
  CHECK_THAT(update, !Contains("models/"));  // meshes are described only in full
  scene.Read(update);
  CHECK(scene.updates() == 1);
  const auto robots = scene.Robots();
  CHECK(robots[0].torso.translation().x() == Approx(-12.0));  // the last transform sent
  CHECK(robots[1].torso.translation().y() == Approx(-0.75));
  CHECK(scene.game().play_mode == "Goal_Left");
  CHECK(scene.game().score_left == 2);
  CHECK(scene.game().team_left == "holowalk");  // kept from the header

  // Small steps add up: once the robot is 0.005 away from what was sent, the update carries it.
  s.robots[0].torso.translation().x() += 0.004;
  scene.Read(writer.Next(s));
  CHECK(scene.Robots()[0].torso.translation().x() == Approx(-11.992));
}

TEST_CASE("a robot joining makes the next message a full description") {
  MonitorStreamWriter writer(simspark::Field2011Parameters());
  MonitorScene scene;
  MonitorSnapshot s = TwoRobots();
  s.robots.pop_back();
  scene.Read(writer.Next(s));
  CHECK(scene.Robots().size() == 1);
  s = TwoRobots();
  const std::string next = writer.Next(s);
  CHECK_THAT(next, Contains("(RSG 0 1)"));
  scene.Read(next);
  CHECK(scene.full_descriptions() == 2);
  CHECK(scene.Robots().size() == 2);
  writer.RequestFullState();
  CHECK_THAT(writer.Next(s), Contains("(RSG 0 1)"));
}

TEST_CASE("malformed monitor streams give errors naming the bytes") {
  MonitorStreamWriter writer(simspark::Field2011Parameters());
  const MonitorSnapshot s = TwoRobots();
  const std::string header = writer.Next(s);
  const std::string update = writer.Next(s);

  auto error_of = [](MonitorScene& scene, const std::string& message) {
    try {
      scene.Read(message);
    } catch (const simspark::MessageError& e) {
      return std::string(e.what());
    }
    FAIL("no error for " << message.substr(0, 80));
    return std::string();
  };
  MonitorScene fresh;
  CHECK_THAT(error_of(fresh, update), Contains("before any full description"));
  CHECK_THAT(error_of(fresh, "(RSG 0 1)(nd TRF)"), Contains("game-state predicates"));
  CHECK_THAT(error_of(fresh, "((time 1))(XYZ 0 1)()"), Contains("(RSG 0 1) or (RDS 0 1)"));
  CHECK_THAT(error_of(fresh, "((time 1))(RSG 0 1)((nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0)))"),
             Contains("16 numbers, got 15"));
  CHECK_THAT(error_of(fresh, "((time 1))(RSG 0 1)((nd Robot))"),
             Contains("`Robot` is not a scene node kind"));
  CHECK_THAT(error_of(fresh, "((play_mode 3))(RSG 0 1)()"), Contains("not in the header's 0"));
  CHECK_THAT(error_of(fresh, header.substr(0, header.size() / 2)), Contains("at byte"));
  CHECK(!fresh.has_scene());  // nothing half-read was kept

  MonitorScene scene;
  scene.Read(header);
  CHECK_THAT(error_of(scene, "((time 1))(RDS 0 1)((nd))"), Contains("describes 1 nodes"));
  std::string extra = update;
  extra.insert(extra.size() - 1, "(nd)");
  CHECK_THAT(error_of(scene, extra), Contains("more nodes than the scene's"));
  // A failed update leaves the scene as it was.
  CHECK(scene.Robots()[0].torso.translation().x() == Approx(-12.0));
  scene.Read(update);
  CHECK(scene.updates() == 1);
}
