// Replays (referee/replay.h): the bodies redrawn from a recorded torso pose and joint angles are
// where the world had them, in both profiles; the file format round-trips exactly (after
// quantisation); a bad file is refused with an error naming what is wrong.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "agent/body_pose.h"
#include "core/error.h"
#include "referee/physics_bench.h"
#include "referee/replay.h"
#include "referee/world.h"

using referee::PhysicsProfileKind;
using referee::Replay;
using referee::World;
namespace bench = referee::bench;

namespace {

Replay SyntheticReplay(int frames, int robots) {
  Replay r;
  r.kind = "game";
  r.hz = 10;
  r.title = "synthetic";
  r.info = {{"seed", 42}, {"note", "unit test"}};
  for (int i = 0; i < robots; ++i)
    r.robots.push_back({i % 2 ? agent::Side::kRight : agent::Side::kLeft, i / 2 + 1,
                        i % 2 ? "B" : "A", "Initial"});
  for (int f = 0; f < frames; ++f) {
    referee::ReplayFrame fr;
    fr.time_s = 0.1 * (f + 1);
    fr.game_time_s = 0.1 * f;
    fr.play_mode = f < 3 ? agent::PlayMode::kBeforeKickOff : agent::PlayMode::kPlayOn;
    fr.score_left = f / 20;
    fr.ball_m = {0.01 * f, -0.02 * f, 0.042};
    for (int i = 0; i < robots; ++i) {
      referee::ReplayRobotSample s;
      s.torso_m = {-3.0 + 0.0123456 * f, 1.0 * i, 0.38};
      s.torso_rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * f - 1.4, Eigen::Vector3d::UnitZ()) *
                                            Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
      for (int j = 0; j < agent::kNumJoints; ++j) s.joint_rad[j] = 0.3 * std::sin(0.2 * f + j);
      s.fallen = (f + i) % 17 == 0;
      s.set_role = f % 3;
      fr.robots.push_back(s);
    }
    r.frames.push_back(fr);
  }
  r.events = {{1.0, 0.9, "goal", agent::Side::kLeft, 7, ""},
              {1.5, 1.4, "fall", agent::Side::kRight, 2, ""},
              {2.0, 1.9, "play_mode", std::nullopt, 0, "KickOff_Right"}};
  return r;
}

std::string ErrorOf(const std::vector<uint8_t>& bytes) {
  try {
    referee::DecodeReplay(bytes, "bad.hwr");
  } catch (const core::Error& e) {
    CHECK(e.kind() == core::ErrorKind::kUsage);
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("bodies drawn from the torso pose and joint angles match the world's, both profiles",
          "[replay]") {
  for (const auto profile : {PhysicsProfileKind::kFaithful, PhysicsProfileKind::kFast}) {
    World world(referee::Field2011(), profile, 3);
    const referee::RobotId id = world.AddRobot(agent::Side::kLeft, 1, referee::RobotPose{});
    // Crouch, swing the arms and turn the head while falling over: every hinge away from 0.
    agent::JointArray<double> target = bench::StandPose(0.5);
    for (int j = 0; j < agent::kNumJoints; ++j) target[j] += 0.25 * std::sin(1.0 + j);
    world.SetExternalForce(id, {25.0, 10.0, 0.0});
    for (int s = 0; s < 60; ++s) {
      world.SetJointVelocities(id, bench::PControl(target, world.Readings(id).joint_rad));
      world.Step();
    }
    const referee::RobotReadings& r = world.Readings(id);
    REQUIRE(r.torso_pose.linear().col(2).z() < 0.95);  // really tilted
    const auto poses = agent::BodyPoses(r.torso_pose, r.joint_rad);
    // The world reads these off its ODE bodies; ODE holds its joints to well under a millimetre.
    CHECK((poses[static_cast<size_t>(agent::Body::kHead)].translation() - r.head_pose.translation()).norm() < 1e-3);
    CHECK((poses[static_cast<size_t>(agent::Body::kHead)].linear() - r.head_pose.linear()).norm() < 5e-3);
    const std::array<agent::Body, agent::kNumBodyParts> parts = {
        agent::Body::kHead, agent::Body::kRLowerArm, agent::Body::kLLowerArm, agent::Body::kRFoot,
        agent::Body::kLFoot};
    for (size_t p = 0; p < parts.size(); ++p)
      CHECK((poses[static_cast<size_t>(parts[p])].translation() - r.part_positions_m[p]).norm() < 1e-3);
  }
}

TEST_CASE("a replay round-trips through its file format exactly after quantisation", "[replay]") {
  const Replay r = SyntheticReplay(57, 4);
  const std::vector<uint8_t> bytes = referee::EncodeReplay(r);
  const Replay back = referee::DecodeReplay(bytes, "mem");
  const Replay q = referee::Quantised(r);
  REQUIRE(back.frames.size() == r.frames.size());
  CHECK(back.robots == r.robots);
  CHECK(back.events == r.events);
  CHECK(back.info == r.info);
  CHECK(back.kind == "game");
  CHECK(back.hz == 10);
  CHECK(back.field == r.field);
  for (size_t f = 0; f < r.frames.size(); ++f) {
    const auto& a = back.frames[f];
    const auto& b = q.frames[f];
    CHECK(a.time_s == b.time_s);
    CHECK(a.game_time_s == b.game_time_s);
    CHECK(a.play_mode == r.frames[f].play_mode);
    CHECK(a.score_left == r.frames[f].score_left);
    CHECK(a.ball_m == b.ball_m);
    for (size_t i = 0; i < a.robots.size(); ++i) {
      CHECK(a.robots[i].torso_m == b.robots[i].torso_m);
      CHECK(a.robots[i].joint_rad == b.robots[i].joint_rad);
      CHECK(a.robots[i].torso_rotation.coeffs() == b.robots[i].torso_rotation.coeffs());
      CHECK(a.robots[i].fallen == r.frames[f].robots[i].fallen);
      CHECK(a.robots[i].set_role == r.frames[f].robots[i].set_role);
      // Quantisation errors: 0.5 mm, 0.005 deg, and an orientation within 2e-4 rad.
      const auto& o = r.frames[f].robots[i];
      CHECK((a.robots[i].torso_m - o.torso_m).cwiseAbs().maxCoeff() <= 0.0005 + 1e-12);
      for (int j = 0; j < agent::kNumJoints; ++j)
        CHECK(std::abs(a.robots[i].joint_rad[j] - o.joint_rad[j]) * 180 / std::numbers::pi <= 0.005 + 1e-9);
      CHECK(a.robots[i].torso_rotation.normalized().angularDistance(o.torso_rotation) < 2e-4);
    }
  }
  // Encoding the decoded replay gives the same bytes.
  CHECK(referee::EncodeReplay(back) == bytes);
}

TEST_CASE("a bad replay file is refused with what is wrong", "[replay]") {
  const std::vector<uint8_t> good = referee::EncodeReplay(SyntheticReplay(30, 2));
  REQUIRE(ErrorOf(good).empty());

  const std::vector<uint8_t> text = {'{', '"', 'a', '"', ':', '1', '}', '\n'};
  CHECK_THAT(ErrorOf(text), Catch::Contains("bad.hwr") && Catch::Contains("not a holowalk replay"));

  std::vector<uint8_t> other = good;
  other[8] = 2;
  CHECK_THAT(ErrorOf(other), Catch::Contains("format version 2; this build reads version 1"));

  for (const size_t keep : {size_t{10}, size_t{40}, good.size() / 2, good.size() - 1}) {
    const std::vector<uint8_t> cut(good.begin(), good.begin() + static_cast<ptrdiff_t>(keep));
    CHECK_THAT(ErrorOf(cut), Catch::Contains("truncated"));
  }

  std::vector<uint8_t> damaged = good;
  damaged[good.size() - 10] ^= 0x55;
  CHECK_THAT(ErrorOf(damaged), Catch::Contains("checksum mismatch"));

  CHECK_THROWS_WITH(referee::ReadReplayFile("/nonexistent/x.hwr"),
                    Catch::Contains("/nonexistent/x.hwr") && Catch::Contains("cannot be read"));
}

TEST_CASE("frames of robots standing still cost a few bytes each", "[replay]") {
  // 600 frames of 18 robots that do not move: every delta is 0, deflate removes the rest.
  Replay r = SyntheticReplay(1, 18);
  for (int f = 1; f < 600; ++f) {
    referee::ReplayFrame fr = r.frames[0];
    fr.time_s = 0.1 * (f + 1);
    fr.game_time_s = 0.1 * f;
    r.frames.push_back(fr);
  }
  const size_t bytes = referee::EncodeReplay(r).size();
  const size_t header = referee::EncodeReplay(SyntheticReplay(1, 18)).size();
  CHECK(bytes - header < 600 * 4);
}
