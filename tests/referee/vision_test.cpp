#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "referee/vision.h"

namespace {

using referee::VisionConfig;
constexpr double kDeg = std::numbers::pi / 180.0;

/// A camera at `position` whose forward axis (head local +y) points along field heading
/// `heading_deg` (0 = +x), level, with the head frame's +x to its right and +z up.
Eigen::Isometry3d Camera(const Eigen::Vector3d& position, double heading_deg,
                         double pitch_deg = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  // Rz(heading - 90 deg) turns local +y onto the heading; pitch about local +x tilts it up.
  pose.linear() = (Eigen::AngleAxisd((heading_deg - 90.0) * kDeg, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

VisionConfig NoNoise() {
  VisionConfig config;
  config.add_noise = false;
  return config;
}

/// A point seen at distance d, horizontal angle theta (left positive) and elevation phi from
/// a camera at the origin facing +x.
Eigen::Vector3d PointAt(double d, double theta_deg, double phi_deg) {
  return {d * std::cos(phi_deg * kDeg) * std::cos(theta_deg * kDeg),
          d * std::cos(phi_deg * kDeg) * std::sin(theta_deg * kDeg), d * std::sin(phi_deg * kDeg)};
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double StdDev(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST_CASE("a landmark straight ahead at a known distance gives the right polar", "[vision]") {
  const VisionConfig config = NoNoise();
  const Eigen::Isometry3d camera = Camera({1.0, 2.0, 0.5}, 0.0);
  const auto polar = referee::SeePoint(config, camera, Eigen::Vector3d::Zero(), {6.0, 2.0, 0.5});
  REQUIRE(polar);
  CHECK(polar->distance_m == Approx(5.0));
  CHECK(polar->horizontal_deg == Approx(0.0).margin(1e-9));
  CHECK(polar->vertical_deg == Approx(0.0).margin(1e-9));

  // The same landmark with the camera turned 30 deg to the right appears 30 deg to the left.
  const auto turned = referee::SeePoint(config, Camera({1.0, 2.0, 0.5}, -30.0),
                                        Eigen::Vector3d::Zero(), {6.0, 2.0, 0.5});
  REQUIRE(turned);
  CHECK(turned->horizontal_deg == Approx(30.0));
  // Looking 20 deg up, a level landmark appears 20 deg below the view axis.
  const auto pitched = referee::SeePoint(config, Camera({1.0, 2.0, 0.5}, 0.0, 20.0),
                                         Eigen::Vector3d::Zero(), {6.0, 2.0, 0.5});
  REQUIRE(pitched);
  CHECK(pitched->vertical_deg == Approx(-20.0));
  CHECK(pitched->horizontal_deg == Approx(0.0).margin(1e-9));
}

TEST_CASE("real field landmarks from the centre spot facing the right goal", "[vision]") {
  const VisionConfig config = NoNoise();
  const referee::VisionScene scene = referee::StaticScene(referee::Field2011());
  core::Rng rng(1);
  const agent::Vision vision =
      referee::See(config, scene, Camera({0, 0, 0.5}, 0.0), Eigen::Vector3d::Zero(), rng);
  // F1R (+10.5, +7, 0): left of the view axis, slightly below.
  const auto& f1r = vision.landmarks[static_cast<size_t>(agent::Landmark::kF1R)];
  REQUIRE(f1r);
  CHECK(f1r->distance_m == Approx(std::sqrt(10.5 * 10.5 + 49 + 0.25)));
  CHECK(f1r->horizontal_deg == Approx(std::atan2(7.0, 10.5) / kDeg));
  CHECK(f1r->vertical_deg == Approx(std::atan2(-0.5, std::hypot(10.5, 7.0)) / kDeg));
  // G2R (+10.5, -1.05, 0.8): right of the axis (negative theta), above.
  const auto& g2r = vision.landmarks[static_cast<size_t>(agent::Landmark::kG2R)];
  REQUIRE(g2r);
  CHECK(g2r->horizontal_deg < 0);
  CHECK(g2r->vertical_deg > 0);
  // The left team's flags and posts are behind the camera.
  for (const auto landmark : {agent::Landmark::kF1L, agent::Landmark::kF2L,
                              agent::Landmark::kG1L, agent::Landmark::kG2L}) {
    CHECK_FALSE(vision.landmarks[static_cast<size_t>(landmark)]);
  }
}

TEST_CASE("vision omits objects outside the 120 deg cones and closer than 0.1 m", "[vision]") {
  const VisionConfig config = NoNoise();
  const Eigen::Isometry3d camera = Camera({0, 0, 0}, 0.0);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (const double theta : {-59.9, -30.0, 0.0, 45.0, 59.9}) {
    CHECK(referee::SeePoint(config, camera, zero, PointAt(3.0, theta, 0.0)));
  }
  for (const double theta : {-60.1, -90.0, 60.1, 120.0, 180.0}) {
    CHECK_FALSE(referee::SeePoint(config, camera, zero, PointAt(3.0, theta, 0.0)));
  }
  CHECK(referee::SeePoint(config, camera, zero, PointAt(3.0, 10.0, 59.9)));
  CHECK(referee::SeePoint(config, camera, zero, PointAt(3.0, 10.0, -59.9)));
  CHECK_FALSE(referee::SeePoint(config, camera, zero, PointAt(3.0, 10.0, 60.1)));
  CHECK_FALSE(referee::SeePoint(config, camera, zero, PointAt(3.0, 10.0, -60.1)));
  CHECK(referee::SeePoint(config, camera, zero, PointAt(0.11, 0.0, 0.0)));
  CHECK_FALSE(referee::SeePoint(config, camera, zero, PointAt(0.09, 0.0, 0.0)));

  // The same through See, for the ball: the cone test uses the head frame.
  referee::VisionScene scene;
  for (auto& landmark : scene.landmarks_m) landmark = {-100, 0, 0};
  scene.ball_m = PointAt(3.0, 70.0, 0.0);
  core::Rng rng(2);
  CHECK_FALSE(referee::See(config, scene, camera, zero, rng).ball);
  // Turning the head 20 deg to the left brings it to theta 50.
  const auto seen = referee::See(config, scene, Camera({0, 0, 0}, 20.0), zero, rng).ball;
  REQUIRE(seen);
  CHECK(seen->horizontal_deg == Approx(50.0));
}

TEST_CASE("vision noise statistics match SimSpark's sigmas with a zero calibration offset",
          "[vision]") {
  VisionConfig config;  // noise on
  const Eigen::Isometry3d camera = Camera({0, 0, 0}, 0.0);
  referee::VisionScene scene;
  for (auto& landmark : scene.landmarks_m) landmark = {-100, 0, 0};  // behind: not seen
  const Eigen::Vector3d target = PointAt(10.0, 20.0, -10.0);
  scene.ball_m = target;
  const auto exact = referee::SeePoint(NoNoise(), camera, Eigen::Vector3d::Zero(), target);
  REQUIRE(exact);
  core::Rng rng(core::DeriveSeed(7, "vision-noise-test"));
  std::vector<double> d, theta, phi;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const auto ball = referee::See(config, scene, camera, Eigen::Vector3d::Zero(), rng).ball;
    REQUIRE(ball);
    d.push_back(ball->distance_m - exact->distance_m);
    theta.push_back(ball->horizontal_deg - exact->horizontal_deg);
    phi.push_back(ball->vertical_deg - exact->vertical_deg);
  }
  // SimSpark: d += N(0, 0.0965) d / 100; theta += N(0, 0.1480); phi += N(0, 0.1225).
  // The standard error of a standard deviation over n samples is sigma / sqrt(2n) (0.35 %).
  CHECK(StdDev(d) == Approx(0.0965 * 10.0 / 100.0).epsilon(0.02));
  CHECK(StdDev(theta) == Approx(0.1480).epsilon(0.02));
  CHECK(StdDev(phi) == Approx(0.1225).epsilon(0.02));
  CHECK(std::abs(Mean(d)) < 4 * 0.00965 / std::sqrt(n));
  CHECK(std::abs(Mean(theta)) < 4 * 0.1480 / std::sqrt(n));
  CHECK(std::abs(Mean(phi)) < 4 * 0.1225 / std::sqrt(n));
}

TEST_CASE("calibration offset: uniform within 5 mm per axis, seeded, zero without noise",
          "[vision]") {
  VisionConfig config;
  std::vector<double> xs;
  for (uint64_t robot = 0; robot < 2000; ++robot) {
    core::Rng rng(core::DeriveSeed(11, robot));
    const Eigen::Vector3d offset = referee::DrawCalibrationOffset(config, rng);
    for (int axis = 0; axis < 3; ++axis) {
      CHECK(std::abs(offset[axis]) <= 0.005);
    }
    xs.push_back(offset.x());
  }
  // U(-0.005, 0.005): standard deviation 0.01 / sqrt(12).
  CHECK(StdDev(xs) == Approx(0.01 / std::sqrt(12.0)).epsilon(0.06));
  core::Rng a(5), b(5);
  CHECK(referee::DrawCalibrationOffset(config, a) == referee::DrawCalibrationOffset(config, b));
  core::Rng c(5);
  CHECK(referee::DrawCalibrationOffset(NoNoise(), c) == Eigen::Vector3d::Zero());
}

TEST_CASE("the calibration offset moves object angles, not their distance", "[vision]") {
  VisionConfig config;
  const Eigen::Isometry3d camera = Camera({0, 0, 0}, 0.0);
  const Eigen::Vector3d point(1.0, 0.0, 0.0);
  const Eigen::Vector3d offset(0.0, 0.005, 0.0);  // 5 mm to the left of the camera
  const auto polar = referee::SeePoint(config, camera, offset, point);
  REQUIRE(polar);
  CHECK(polar->distance_m == Approx(1.0));
  CHECK(polar->horizontal_deg == Approx(std::atan2(0.005, 1.0) / kDeg));
  // For lines the offset is subtracted from the camera position: distances change too.
  VisionConfig exact = config;
  exact.distance_sigma_percent = exact.theta_sigma_deg = exact.phi_sigma_deg = 0.0;
  referee::VisionScene scene;
  for (auto& landmark : scene.landmarks_m) landmark = {-100, 0, 0};
  scene.lines = {referee::LineSegment{{2.0, -0.5, 0.0}, {2.0, 0.5, 0.0}}};
  core::Rng rng(9);
  const agent::Vision vision = referee::See(exact, scene, Camera({0, 0, 0.5}, 0.0),
                                            Eigen::Vector3d(0.1, 0.0, 0.0), rng);
  REQUIRE(vision.lines.size() == 1);
  CHECK(vision.lines[0].begin.distance_m == Approx(std::sqrt(2.1 * 2.1 + 0.25 + 0.25)));
  CHECK(vision.lines[0].end.distance_m == Approx(std::sqrt(2.1 * 2.1 + 0.25 + 0.25)));
}

TEST_CASE("line clipping to the view frustum", "[vision]") {
  const VisionConfig config = NoNoise();
  const double tan60 = std::tan(60 * kDeg);
  // Camera frame: +y forward, +x right, +z up; the camera 0.5 m above a field line.
  SECTION("a line wholly in view is reported unchanged") {
    const auto line = referee::ClipLine(config, {-1.0, 4.0, -0.5}, {1.0, 4.0, -0.5});
    REQUIRE(line);
    CHECK(line->begin.distance_m == Approx(std::sqrt(1 + 16 + 0.25)));
    CHECK(line->begin.horizontal_deg == Approx(std::atan2(1.0, 4.0) / kDeg));
    CHECK(line->end.horizontal_deg == Approx(-std::atan2(1.0, 4.0) / kDeg));
  }
  SECTION("a line crossing the view is cut at both side edges") {
    const auto line = referee::ClipLine(config, {-10.0, 2.0, -0.5}, {10.0, 2.0, -0.5});
    REQUIRE(line);
    const double half = 2.0 * tan60;  // where the side planes meet the line
    const double d = std::sqrt(half * half + 4 + 0.25);
    CHECK(std::abs(line->begin.horizontal_deg) == Approx(60.0));
    CHECK(std::abs(line->end.horizontal_deg) == Approx(60.0));
    CHECK(line->begin.horizontal_deg == Approx(-line->end.horizontal_deg));
    CHECK(line->begin.distance_m == Approx(d));
    CHECK(line->end.distance_m == Approx(d));
  }
  SECTION("a line from ahead to behind the camera is cut at the bottom edge") {
    const auto line = referee::ClipLine(config, {0.0, 3.0, -0.5}, {0.0, -5.0, -0.5});
    REQUIRE(line);
    CHECK(line->begin.distance_m == Approx(std::sqrt(9 + 0.25)));
    // The clipped end lies where the line leaves the view downwards: z / y = -tan 60.
    const double y = 0.5 / tan60;
    CHECK(line->end.vertical_deg == Approx(-60.0));
    CHECK(line->end.horizontal_deg == Approx(0.0).margin(1e-9));
    CHECK(line->end.distance_m == Approx(std::sqrt(y * y + 0.25)));
  }
  SECTION("a line with one end out of view to the side is cut at that edge only") {
    const auto line = referee::ClipLine(config, {0.0, 4.0, -0.5}, {20.0, 4.0, -0.5});
    REQUIRE(line);
    CHECK(line->begin.horizontal_deg == Approx(0.0).margin(1e-9));
    CHECK(line->end.horizontal_deg == Approx(-60.0));
    CHECK(line->end.distance_m == Approx(std::sqrt(16 * tan60 * tan60 + 16 + 0.25)));
  }
  SECTION("lines behind or beside the view are dropped") {
    CHECK_FALSE(referee::ClipLine(config, {-1.0, -4.0, -0.5}, {1.0, -4.0, -0.5}));
    CHECK_FALSE(referee::ClipLine(config, {5.0, 1.0, -0.5}, {8.0, 2.0, -0.5}));
  }
}

TEST_CASE("the field's lines from the centre spot", "[vision]") {
  const VisionConfig config = NoNoise();
  const referee::VisionScene scene = referee::StaticScene(referee::Field2011());
  REQUIRE(scene.lines.size() == 21);
  core::Rng rng(3);
  const agent::Vision vision =
      referee::See(config, scene, Camera({0, 0, 0.5}, 0.0), Eigen::Vector3d::Zero(), rng);
  CHECK(!vision.lines.empty());
  CHECK(vision.lines.size() < 21);
  for (const agent::SeenLine& line : vision.lines) {
    for (const agent::Polar& end : {line.begin, line.end}) {
      CHECK(std::abs(end.horizontal_deg) <= 60.0 + 1e-9);
      CHECK(std::abs(end.vertical_deg) <= 60.0 + 1e-9);
      CHECK(end.distance_m > 0.1);
    }
  }
  VisionConfig no_lines = config;
  no_lines.sense_lines = false;
  CHECK(referee::See(no_lines, scene, Camera({0, 0, 0.5}, 0.0), Eigen::Vector3d::Zero(), rng)
            .lines.empty());
}

TEST_CASE("players: team, unum and only the visible parts, own parts included", "[vision]") {
  const VisionConfig config = NoNoise();
  referee::VisionScene scene;
  for (auto& landmark : scene.landmarks_m) landmark = {-100, 0, 0};
  const Eigen::Isometry3d camera = Camera({0, 0, 0.5}, 0.0);

  referee::VisibleRobot other;  // 3 m ahead, its left foot behind our camera
  other.team = "Opp";
  other.unum = 7;
  other.torso_position_m = {3.0, 0.0, 0.3};
  other.part_positions_m = {Eigen::Vector3d(3.0, 0.0, 0.45), Eigen::Vector3d(3.1, -0.1, 0.2),
                            Eigen::Vector3d(3.1, 0.1, 0.2), Eigen::Vector3d(3.0, -0.05, 0.0),
                            Eigen::Vector3d(-3.0, 0.05, 0.0)};
  referee::VisibleRobot self;  // the viewer: feet ahead of and below the head
  self.team = "Us";
  self.unum = 2;
  self.torso_position_m = {0.0, 0.0, 0.345};
  self.part_positions_m = {Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.2, -0.1, 0.3),
                           Eigen::Vector3d(0.2, 0.1, 0.3), Eigen::Vector3d(0.3, -0.05, 0.0),
                           Eigen::Vector3d(0.3, 0.05, 0.0)};
  referee::VisibleRobot behind;
  behind.team = "Us";
  behind.unum = 3;
  behind.torso_position_m = {-3.0, 0.0, 0.3};
  for (auto& part : behind.part_positions_m) part = {-3.0, 0.0, 0.2};
  scene.robots = {other, self, behind};

  core::Rng rng(4);
  const agent::Vision vision = referee::See(config, scene, camera, Eigen::Vector3d::Zero(), rng);
  REQUIRE(vision.players.size() == 2);
  const agent::SeenPlayer& opp = vision.players[0];
  CHECK(opp.team == "Opp");
  CHECK(opp.unum == 7);
  CHECK(opp.parts[static_cast<size_t>(agent::BodyPart::kHead)]);
  CHECK(opp.parts[static_cast<size_t>(agent::BodyPart::kRFoot)]);
  CHECK_FALSE(opp.parts[static_cast<size_t>(agent::BodyPart::kLFoot)]);
  const agent::SeenPlayer& me = vision.players[1];
  CHECK(me.team == "Us");
  CHECK(me.unum == 2);
  CHECK_FALSE(me.parts[static_cast<size_t>(agent::BodyPart::kHead)]);  // at the camera
  CHECK(me.parts[static_cast<size_t>(agent::BodyPart::kRFoot)]);
  CHECK(me.parts[static_cast<size_t>(agent::BodyPart::kLFoot)]);
  CHECK(me.parts[static_cast<size_t>(agent::BodyPart::kRFoot)]->vertical_deg < 0);

  // SimSpark lists a player whose torso (AgentState) is in view even when no part is.
  referee::VisibleRobot torso_only = behind;
  torso_only.torso_position_m = {2.0, 0.0, 0.3};
  scene.robots = {torso_only};
  const agent::Vision partless = referee::See(config, scene, camera, Eigen::Vector3d::Zero(), rng);
  REQUIRE(partless.players.size() == 1);
  CHECK(partless.players[0].unum == 3);
  for (const auto& part : partless.players[0].parts) CHECK_FALSE(part);
}

TEST_CASE("vision every third cycle", "[vision]") {
  const VisionConfig config;
  int frames = 0;
  for (int64_t cycle = 0; cycle < 30; ++cycle) frames += referee::IsVisionCycle(config, cycle);
  CHECK(frames == 10);
  CHECK(referee::IsVisionCycle(config, 0));
  CHECK_FALSE(referee::IsVisionCycle(config, 1));
  CHECK_FALSE(referee::IsVisionCycle(config, 2));
  CHECK(referee::IsVisionCycle(config, 3));
}
