// The say codec: round trips within its quantisation, only characters SimSpark accepts, at most
// 20 of them, rejection of other teams' and malformed messages, the speaking turns, and a
// teammate heard by the world model.

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "agent/world_model/say_codec.h"
#include "agent/world_model/world_model.h"
#include "core/random.h"
#include "tests/agent/world_model_render.h"

using namespace agent::world_model;

namespace {

SayMessage RandomMessage(core::Rng& rng) {
  SayMessage m;
  m.unum = 1 + static_cast<int>(rng.Below(11));
  m.position_m = {rng.Uniform(-11, 11), rng.Uniform(-8, 8)};
  m.heading_rad = rng.Uniform(-3.14159, 3.14159);
  m.confidence = rng.Uniform01();
  m.fallen = rng.Below(2) == 1;
  m.has_ball = rng.Below(4) != 0;
  if (m.has_ball) {
    m.ball_position_m = {rng.Uniform(-11, 11), rng.Uniform(-8, 8)};
    m.ball_velocity_m_s = {rng.Uniform(-3, 3), rng.Uniform(-3, 3)};
    m.ball_age_s = rng.Uniform(0, 20);
  }
  return m;
}

}  // namespace

TEST_CASE("say messages round-trip within their quantisation", "[say]") {
  core::Rng rng(1);
  const uint16_t key = SayTeamKey("holowalk");
  for (int k = 0; k < 2000; ++k) {
    const SayMessage m = RandomMessage(rng);
    const std::string text = EncodeSay(m, key);
    REQUIRE(static_cast<int>(text.size()) <= kSayMaxChars);
    for (const char c : text) REQUIRE(IsSayCharacter(c));
    const auto d = DecodeSay(text, key);
    REQUIRE(d.has_value());
    CHECK(d->unum == m.unum);
    CHECK((d->position_m - m.position_m).norm() < 0.01);
    CHECK(std::abs(std::remainder(d->heading_rad - m.heading_rad, 2 * wm_test::kPi)) < 0.025);
    CHECK(std::abs(d->confidence - m.confidence) < 0.072);
    CHECK(d->fallen == m.fallen);
    CHECK(d->has_ball == m.has_ball);
    if (m.has_ball) {
      CHECK((d->ball_position_m - m.ball_position_m).norm() < 0.01);
      CHECK((d->ball_velocity_m_s - m.ball_velocity_m_s).norm() < 0.075);
      CHECK(std::abs(d->ball_age_s - m.ball_age_s) <= 0.05 + 1e-9);
    }
  }
}

TEST_CASE("say values beyond the ranges are clamped, not wrapped", "[say]") {
  const uint16_t key = SayTeamKey("holowalk");
  SayMessage m;
  m.position_m = {40, -40};
  m.has_ball = true;
  m.ball_velocity_m_s = {20, -20};
  m.ball_age_s = 100;
  const auto d = DecodeSay(EncodeSay(m, key), key);
  REQUIRE(d);
  CHECK(d->position_m.x() > 20.4);
  CHECK(d->position_m.y() < -20.4);
  CHECK(d->ball_velocity_m_s.x() > 6.2);
  CHECK(d->ball_velocity_m_s.y() < -6.3);
  CHECK(d->has_ball);
  CHECK(d->ball_age_s > 25.0);
}

TEST_CASE("bad say messages are rejected", "[say]") {
  core::Rng rng(2);
  const uint16_t key = SayTeamKey("holowalk");
  const std::string good = EncodeSay(RandomMessage(rng), key);
  REQUIRE(DecodeSay(good, key));
  SECTION("another team's key") { CHECK_FALSE(DecodeSay(good, SayTeamKey("opponents"))); }
  SECTION("wrong lengths") {
    CHECK_FALSE(DecodeSay("", key));
    CHECK_FALSE(DecodeSay(good.substr(0, good.size() - 1), key));
    CHECK_FALSE(DecodeSay(good + "A", key));
  }
  SECTION("characters outside the alphabet") {
    for (const char c : {' ', '(', ')', '!', '~', '\n'}) {
      std::string bad = good;
      bad[5] = c;
      CHECK_FALSE(DecodeSay(bad, key));
    }
  }
  SECTION("any single changed character") {
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
    int accepted = 0;
    for (size_t i = 0; i < good.size(); ++i) {
      for (const char c : alphabet) {
        if (c == good[i]) continue;
        std::string bad = good;
        bad[i] = c;
        if (DecodeSay(bad, key)) ++accepted;
      }
    }
    CHECK(accepted == 0);
  }
  SECTION("random strings of the right length") {
    int accepted = 0;
    for (int k = 0; k < 20000; ++k) {
      std::string s;
      for (int i = 0; i < kSayMessageChars; ++i)
        s.push_back(static_cast<char>('A' + rng.Below(26)));
      if (DecodeSay(s, key)) ++accepted;
    }
    CHECK(accepted <= 3);  // the tag and the 16-bit check: ~1 in 500000
  }
  SECTION("uniform numbers outside 1..11") {
    SayMessage m = RandomMessage(rng);
    m.unum = 12;
    CHECK_FALSE(DecodeSay(EncodeSay(m, key), key));
    m.unum = 0;
    CHECK_FALSE(DecodeSay(EncodeSay(m, key), key));
  }
}

TEST_CASE("teammates take turns to speak, one every second cycle", "[say]") {
  std::set<int> speakers;
  for (int cycle = 0; cycle < 36; ++cycle) {
    int speaking = 0;
    for (int unum = 1; unum <= 9; ++unum) {
      if (IsSayTurn(cycle * 0.02, unum, 9)) {
        ++speaking;
        speakers.insert(unum);
      }
    }
    CHECK(speaking == (cycle % 2 == 0 ? 1 : 0));
  }
  CHECK(speakers.size() == 9);
}

TEST_CASE("the world model hears a teammate's position and ball", "[say]") {
  auto map = BuildFieldMap(FieldDims2011());
  WorldModel speaker(WorldModelConfig{.team_name = "us"}, 1, map);
  WorldModel listener(WorldModelConfig{.team_name = "us"}, 2, map);
  wm_test::Renderer render_speaker(agent::Side::kLeft, 3), render_listener(agent::Side::kLeft, 4);
  render_speaker.unum = 7;
  render_listener.unum = 2;
  const wm_test::TruePose at{-3, 2, 0.5};
  speaker.ResetPose({at.x_m, at.y_m, at.heading_rad});
  listener.ResetPose({-8, 0, 0});
  wm_test::BodyPose body;
  for (int k = 0; k < 30; ++k) {
    speaker.Update(
        render_speaker.Make(0.02 * k, at, body, k % 3 == 0, Eigen::Vector3d(-1, 3, 0.042)), {});
  }
  REQUIRE(speaker.state().ball.known);
  const std::string said = speaker.SayText();
  agent::Percept p = render_listener.Make(0.62, {-8, 0, 0}, body, false);
  p.heard.push_back({0.62, false, 30.0, said});
  p.heard.push_back({0.62, false, -10.0, EncodeSay(speaker.OwnMessage(), SayTeamKey("them"))});
  const auto& w = listener.Update(p, {});
  const auto& mate = w.teammates[6];
  REQUIRE(mate.known);
  CHECK(mate.heard);
  CHECK((mate.position_m - Eigen::Vector2d(at.x_m, at.y_m)).norm() < 0.1);
  CHECK(w.ball.known);  // the listener never saw the ball: it heard it
  CHECK((w.ball.position_m - Eigen::Vector2d(-1, 3)).norm() < 0.1);
  int known = 0;
  for (const auto& t : w.teammates) known += t.known ? 1 : 0;
  CHECK(known == 1);  // the other team's message was rejected
}
