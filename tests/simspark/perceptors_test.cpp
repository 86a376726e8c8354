#include "simspark/perceptors.h"

#include <catch2/catch.hpp>

#include <algorithm>

#include "simspark/effectors.h"
#include "simspark/sexp.h"

using agent::Index;
using agent::Joint;
using simspark::MessageError;

namespace {

// A message in rcssserver3d 0.7.0's shape: labelled hear, score in GS, a toe joint (type 4) and
// an unknown perceptor, which are skipped.
const std::string kMessage =
    "(time (now 104.42))(GS (unum 7) (team right) (sl 1) (sr 2) (t 61.20) (pm PlayOn))"
    "(GYR (n torso) (rt 0.37 -1.25 0.02))(ACC (n torso) (a -0.11 0.20 9.79))"
    "(HJ (n hj1) (ax -12.50))(HJ (n hj2) (ax 3.00))(HJ (n llj4) (ax -40.12))(HJ (n rlj7) (ax 1.00))"
    "(FRP (n lf) (c 0.01 -0.02 -0.02) (f -1.23 4.56 22.80))"
    "(See (G1R (pol 9.32 -12.40 1.90)) (F2L (pol 17.00 80.10 -2.00)) (B (pol 2.50 5.00 -20.00))"
    " (P (team Final) (id 3) (head (pol 4.00 1.00 2.00)) (lfoot (pol 4.10 1.20 -5.00)))"
    " (P (team DR) (id 7) (rlowerarm (pol 0.18 -30.00 -60.00)))"
    " (L (pol 3.00 -20.00 -10.00) (pol 5.00 30.00 -8.00)) (mypos 1.00 2.00 3.00))"
    "(hear DR 61.00 self hello)(hear Final 61.00 -120.50 ab\"cd)(AgentState (temp 28.00))";

}  // namespace

TEST_CASE("perceptors: every kind is read in SimSpark's units and frames", "[simspark]") {
  const simspark::PerceptorMessage m = simspark::ReadPerceptors(kMessage);
  const agent::Percept& p = m.percept;
  CHECK(m.has_time);
  CHECK(p.time_s == Approx(104.42));
  CHECK(p.game_time_s == Approx(61.2));
  CHECK(p.play_mode == agent::PlayMode::kPlayOn);
  CHECK(m.side == agent::Side::kRight);
  CHECK(m.unum == 7);
  CHECK(m.score_left == 1);
  CHECK(m.score_right == 2);
  CHECK(p.gyro_deg_s.isApprox(Eigen::Vector3d(0.37, -1.25, 0.02)));
  CHECK(p.accel_m_s2.isApprox(Eigen::Vector3d(-0.11, 0.20, 9.79)));
  CHECK(m.joints == 3);
  CHECK(p.joint_deg[Index(Joint::kHeadYaw)] == Approx(-12.5));
  CHECK(p.joint_deg[Index(Joint::kLKneePitch)] == Approx(-40.12));
  REQUIRE(p.left_foot);
  CHECK_FALSE(p.right_foot);
  CHECK(p.left_foot->force_n.z() == Approx(22.8));
  CHECK(p.left_foot->centre_m.y() == Approx(-0.02));
  REQUIRE(p.vision);
  const agent::Vision& v = *p.vision;
  REQUIRE(v.landmarks[static_cast<size_t>(agent::Landmark::kG1R)]);
  CHECK(v.landmarks[static_cast<size_t>(agent::Landmark::kG1R)]->horizontal_deg == Approx(-12.4));
  CHECK(v.landmarks[static_cast<size_t>(agent::Landmark::kF2L)]->distance_m == Approx(17.0));
  CHECK_FALSE(v.landmarks[static_cast<size_t>(agent::Landmark::kF1L)]);
  REQUIRE(v.ball);
  CHECK(v.ball->vertical_deg == Approx(-20.0));
  REQUIRE(v.players.size() == 2);
  CHECK(v.players[0].team == "Final");
  CHECK(v.players[0].unum == 3);
  CHECK(v.players[0].parts[static_cast<size_t>(agent::BodyPart::kHead)]->distance_m == Approx(4.0));
  CHECK(v.players[0].parts[static_cast<size_t>(agent::BodyPart::kLFoot)]);
  CHECK_FALSE(v.players[0].parts[static_cast<size_t>(agent::BodyPart::kRFoot)]);
  CHECK(v.players[1].parts[static_cast<size_t>(agent::BodyPart::kRLowerArm)]->vertical_deg == Approx(-60.0));
  REQUIRE(v.lines.size() == 1);
  CHECK(v.lines[0].end.horizontal_deg == Approx(30.0));
  REQUIRE(p.heard.size() == 2);
  CHECK(p.heard[0].self);
  CHECK(p.heard[0].message == "hello");
  CHECK_FALSE(p.heard[1].self);
  CHECK(p.heard[1].direction_deg == Approx(-120.5));
  CHECK(p.heard[1].message == "ab\"cd");
  CHECK(m.hear_teams == std::vector<std::string>{"DR", "Final"});
  CHECK(m.skipped == std::vector<std::string>{"HJ rlj7", "See mypos", "AgentState"});
}

TEST_CASE("perceptors: the tracker keeps side and unum announced once", "[simspark]") {
  simspark::PerceptTracker tracker;
  const auto first = simspark::ReadPerceptors("(time (now 1.00))(GS (t 0.00) (pm BeforeKickOff))");
  CHECK(tracker.Complete(first).unum == 0);
  CHECK_FALSE(tracker.side());
  tracker.Complete(simspark::ReadPerceptors("(GS (unum 4) (team right) (t 0.00) (pm BeforeKickOff))"));
  const agent::Percept later = tracker.Complete(simspark::ReadPerceptors("(GS (sl 2) (t 5.00) (pm PlayOn))"));
  CHECK(later.unum == 4);
  CHECK(later.side == agent::Side::kRight);
  CHECK(tracker.score_left() == 2);
}

TEST_CASE("perceptors: written as SimSpark writes them and read back to 2 decimals", "[simspark]") {
  const agent::Percept p = simspark::ReadPerceptors(kMessage).percept;
  simspark::PerceptorStyle style;
  style.label_hear = true;
  style.score = true;
  simspark::PerceptorExtras extras;
  extras.announce_side_unum = true;
  extras.score_left = 1;
  extras.score_right = 2;
  extras.hear_teams = {"DR", "Final"};
  agent::Percept with_id = p;
  with_id.side = agent::Side::kRight;
  with_id.unum = 7;
  const std::string text = simspark::WritePerceptors(with_id, style, extras);
  CHECK_THAT(text, Catch::StartsWith("(time (now 104.42))(GS (unum 7) (team right) (sl 1) (sr 2) "
                                     "(t 61.20) (pm PlayOn))(GYR (n torso) (rt 0.37 -1.25 0.02))"));
  CHECK_THAT(text, Catch::Contains("(HJ (n llj4) (ax -40.12))") &&
                       Catch::Contains("(hear Final 61.00 -120.50 ab\"cd)"));
  const simspark::PerceptorMessage back = simspark::ReadPerceptors(text);
  CHECK(back.unum == 7);
  CHECK(back.percept.joint_deg == p.joint_deg);
  CHECK(back.joints == agent::kNumJoints);
  CHECK(back.percept.vision->players.size() == 2);
  CHECK(back.percept.vision->lines[0].begin.distance_m == Approx(3.0));
  CHECK(back.percept.heard.size() == 2);
  CHECK(back.hear_teams[1] == "Final");
  CHECK(back.skipped.empty());
  // 2011's unlabelled hear; no score.
  const std::string plain = simspark::WritePerceptors(with_id, {}, {});
  CHECK_THAT(plain, Catch::Contains("(hear 61.00 self hello)") && !Catch::Contains("(sl "));
  CHECK(simspark::ReadPerceptors(plain).hear_teams == std::vector<std::string>{"", ""});
}

TEST_CASE("perceptors: what the server sends as (pol nan nan nan) is not seen this cycle",
          "[simspark]") {
  // rcssserver3d 0.7.1 in a 9 vs 9 game (DynamicRewards against Final, 2026-12-17): every
  // player met lines like these within minutes.
  const simspark::PerceptorMessage m = simspark::ReadPerceptors(
      "(time (now 171.26))(See (F1L (pol -nan nan nan)) (G2L (pol 4.39 -59.72 -3.10))"
      " (B (pol nan nan nan)) (P (team FinalR) (id 6) (head (pol NaN nan nan)) (llowerarm (pol 3.00"
      " 12.00 -4.00))) (L (pol nan nan nan) (pol 8.47 -59.88 -12.00))"
      " (L (pol 18.85 45.00 -3.00) (pol 17.58 -59.95 -3.20)))");
  const auto& v = m.percept.vision;
  REQUIRE(v.has_value());
  CHECK_FALSE(v->ball.has_value());
  CHECK_FALSE(v->landmarks[static_cast<size_t>(agent::Landmark::kF1L)].has_value());
  CHECK(v->landmarks[static_cast<size_t>(agent::Landmark::kG2L)].has_value());
  REQUIRE(v->lines.size() == 1);
  CHECK(v->lines[0].begin.distance_m == Approx(18.85));
  REQUIRE(v->players.size() == 1);
  CHECK_FALSE(v->players[0].parts[0].has_value());  // head
  CHECK(std::count_if(v->players[0].parts.begin(), v->players[0].parts.end(),
                      [](const auto& p) { return p.has_value(); }) == 1);
  CHECK(std::count(m.skipped.begin(), m.skipped.end(), "See L (pol nan)") == 1);
  CHECK(std::count(m.skipped.begin(), m.skipped.end(), "See B (pol nan)") == 1);
  CHECK(std::count(m.skipped.begin(), m.skipped.end(), "See F1L (pol nan)") == 1);
  CHECK(std::count(m.skipped.begin(), m.skipped.end(), "P head (pol nan)") == 1);
}

TEST_CASE("perceptors: bad messages name the offending bytes", "[simspark]") {
  auto error_of = [](const std::string& m) -> std::string {
    try {
      simspark::ReadPerceptors(m);
    } catch (const MessageError& e) {
      return e.what();
    }
    return "";
  };
  CHECK_THAT(error_of("(time (now abc))"),
             Catch::Contains("(time (now ...)): `abc` is not a finite number at byte 11"));
  CHECK_THAT(error_of("(time (now 1 2))"), Catch::Contains("(now ...) has 2 values, expected 1"));
  CHECK_THAT(error_of("(GS (t 1.00) (pm Recess))"), Catch::Contains("unknown play mode `Recess`"));
  CHECK_THAT(error_of("(GS (team middle))"), Catch::Contains("must be left or right"));
  CHECK_THAT(error_of("(HJ (n hj1))"), Catch::Contains("(HJ ...) lacks (ax ...)"));
  CHECK_THAT(error_of("(HJ (n hj1) (ax 1e999))"), Catch::Contains("the angle of joint hj1"));
  CHECK_THAT(error_of("(GYR (n torso) (rt 1 2))"), Catch::Contains("(rt ...) has 2 values, expected 3"));
  CHECK_THAT(error_of("(See (B (pol 1 2)))"), Catch::Contains("expected (pol DISTANCE HORIZONTAL VERTICAL)"));
  CHECK_THAT(error_of("(See (P (id 3)))"), Catch::Contains("lacks (team ...) or (id ...)"));
  CHECK_THAT(error_of("(See (L (pol 1 2 3)))"), Catch::Contains("must hold two (pol"));
  // Only all three values nan mean "not seen"; one nan or an infinity is a bad value.
  CHECK_THAT(error_of("(See (B (pol nan 2 3)))"), Catch::Contains("a polar distance: `nan`"));
  CHECK_THAT(error_of("(See (B (pol 1 inf nan)))"), Catch::Contains("horizontal angle: `inf`"));
  CHECK_THAT(error_of("(See (L (pol nan nan nan) (pol 1 nan 3)))"),
             Catch::Contains("horizontal angle: `nan`"));
  CHECK_THAT(error_of("(hear 1.00 self)"), Catch::Contains("(hear ...) has 2 values"));
  CHECK_THAT(error_of("(hear 1.00 left hi)"), Catch::Contains("direction of a heard message"));
  CHECK_THAT(error_of("time"), Catch::Contains("expected a perceptor"));
  CHECK_THAT(error_of("(time (now 1.00)"), Catch::Contains("unterminated list"));
  CHECK(error_of("").empty());
}

TEST_CASE("effectors: written every cycle and read back on the server side", "[simspark]") {
  agent::Action a;
  a.joint_velocity_rad_s[Index(Joint::kLKneePitch)] = -1.23456;
  a.joint_velocity_rad_s[Index(Joint::kRArmYaw)] = 6.1395;
  a.beam = agent::Beam{-3.0, 1.5, 90.0};
  a.say = "Ab_9-x";
  const std::string text = simspark::WriteEffectors(a, /*sync=*/true);
  CHECK_THAT(text, Catch::StartsWith("(he1 0.0000)(he2 0.0000)(lae1 0.0000)") &&
                       Catch::Contains("(lle4 -1.2346)") &&
                       Catch::EndsWith("(rae4 6.1395)(beam -3.0000 1.5000 90.0000)(say Ab_9-x)(syn)"));
  const simspark::EffectorMessage m = simspark::ReadEffectors(text);
  CHECK(m.syn);
  for (int j = 0; j < agent::kNumJoints; ++j) {
    REQUIRE(m.joint_velocity_rad_s[j]);
    CHECK(*m.joint_velocity_rad_s[j] == Approx(a.joint_velocity_rad_s[j]).margin(5e-5));
  }
  CHECK(m.beam->rot_deg == 90.0);
  CHECK(m.say == "Ab_9-x");
  CHECK_FALSE(simspark::ReadEffectors(simspark::WriteEffectors({}, false)).syn);

  const auto hello = simspark::ReadEffectors(
      simspark::WriteScene({std::string(simspark::kHeteroScenePath), 0}) + simspark::WriteInit(5, "DR") +
      "(he1 1.5)(pan 3)");
  CHECK(hello.scene->path == "rsg/agent/nao/nao_hetero.rsg");
  CHECK(hello.scene->robot_type == 0);
  CHECK(hello.init_unum == 5);
  CHECK(hello.init_team == "DR");
  CHECK(*hello.joint_velocity_rad_s[0] == 1.5);
  CHECK_FALSE(hello.joint_velocity_rad_s[1]);
  CHECK(hello.skipped == std::vector<std::string>{"pan"});
  CHECK(simspark::WriteScene({}) == "(scene rsg/agent/nao/nao.rsg)");
  CHECK(simspark::WriteInit(0, "T") == "(init (unum 0) (teamname T))");
}

TEST_CASE("effectors: bad messages name the offending bytes", "[simspark]") {
  CHECK_THROWS_WITH(simspark::ReadEffectors("(he1 fast)"),
                    Catch::Contains("the velocity of (he1 ...): `fast` is not a finite number at byte 5"));
  CHECK_THROWS_WITH(simspark::ReadEffectors("(beam 1 2)"), Catch::Contains("(beam ...) has 2 values, expected 3"));
  CHECK_THROWS_WITH(simspark::ReadEffectors("(say (x))"), Catch::Contains("values must be atoms"));
  CHECK_THROWS_WITH(simspark::ReadEffectors("(init (unum 200))"), Catch::Contains("not an integer in 0..99"));
  CHECK_THROWS_WITH(simspark::ReadEffectors("(syn 1)"), Catch::Contains("(syn ...) has 1 values, expected 0"));
  CHECK_THROWS_WITH(simspark::ReadEffectors("(syn))"), Catch::Contains("')' without a matching '('"));
}
