// The agent protocol against what a real server sent and a real client answered
// (tests/simspark/data/agent.txt: rcssserver3d 0.7.1, sync mode, every perceptor kind), and
// the readers against seeded random mutations and cuts of those messages.

#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "../support/transcript.h"
#include "simspark/effectors.h"
#include "simspark/perceptors.h"
#include "simspark/sexp.h"

using test_support::ReadTranscript;

TEST_CASE("transcript: every server message of a real server reads, with every perceptor kind", "[simspark]") {
  const auto lines = ReadTranscript(test_support::AgentTranscriptPath());
  simspark::PerceptTracker tracker;
  std::set<std::string> kinds;
  int percepts = 0, with_vision = 0, both_feet = 0;
  double last_time_s = -1;
  for (const auto& line : lines) {
    if (line.from_client) continue;
    const simspark::PerceptorMessage m = simspark::ReadPerceptors(line.payload);
    const agent::Percept p = tracker.Complete(m);
    ++percepts;
    CHECK(m.has_time);
    CHECK(m.has_game_state);
    CHECK(m.joints == agent::kNumJoints);
    CHECK(m.skipped.empty());
    CHECK(m.score_left == 0);
    // Sync mode: one message per 20 ms cycle, none skipped.
    if (last_time_s >= 0) CHECK(p.time_s - last_time_s == Approx(0.02).margin(0.006));
    last_time_s = p.time_s;
    if (p.left_foot && p.right_foot) ++both_feet;
    if (p.vision) {
      ++with_vision;
      const agent::Vision& v = *p.vision;
      for (const auto& l : v.landmarks) if (l) kinds.insert(l->distance_m > 0 ? "landmark" : "bad landmark");
      if (v.ball) kinds.insert("ball");
      if (!v.lines.empty()) kinds.insert("line");
      for (const auto& pl : v.players) {
        CHECK(pl.team == "holowalk");
        for (const auto& part : pl.parts) if (part) kinds.insert("player part");
      }
    }
    for (size_t i = 0; i < p.heard.size(); ++i) {
      kinds.insert(p.heard[i].self ? "hear self" : "hear other");
      CHECK(m.hear_teams[i] == "holowalk");
    }
    if (p.play_mode == agent::PlayMode::kPlayOn) kinds.insert("PlayOn");
  }
  CHECK(percepts == 126);
  CHECK(tracker.side() == agent::Side::kLeft);
  CHECK(tracker.unum() == 1);
  CHECK(both_feet > 50);
  CHECK(with_vision >= 35);  // every third of 126 cycles (the first ones before the robot exists)
  CHECK(kinds == std::set<std::string>{"PlayOn", "ball", "hear other", "hear self", "landmark",
                                       "line", "player part"});
}

TEST_CASE("transcript: values are read as sent", "[simspark]") {
  const auto lines = ReadTranscript(test_support::AgentTranscriptPath());
  // The first server message: (time (now 168.64)) ... (HJ (n hj2) (ax 97.80)) ... (FRP (n rf) ...
  REQUIRE(!lines[1].from_client);
  const auto m = simspark::ReadPerceptors(lines[1].payload);
  CHECK(m.percept.time_s == Approx(168.64));
  CHECK(m.percept.joint_deg[agent::Index(agent::Joint::kHeadPitch)] == Approx(97.80));
  CHECK(m.percept.gyro_deg_s.z() == Approx(-3218.40));
  REQUIRE(m.percept.right_foot);
  CHECK(m.percept.right_foot->force_n.x() == Approx(330.53));
  CHECK(m.percept.vision.has_value());  // an empty (See )
  CHECK(m.percept.vision->players.empty());
}

TEST_CASE("transcript: every client message reads as effectors", "[simspark]") {
  const auto lines = ReadTranscript(test_support::AgentTranscriptPath());
  int syn = 0, says = 0, beams = 0;
  bool scene = false, init = false;
  for (const auto& line : lines) {
    if (!line.from_client) continue;
    const simspark::EffectorMessage m = simspark::ReadEffectors(line.payload);
    CHECK(m.skipped.empty());
    syn += m.syn;
    says += m.say.has_value();
    beams += m.beam.has_value();
    if (m.scene) {
      scene = true;
      CHECK(m.scene->path == simspark::kHeteroScenePath);
      CHECK(m.scene->robot_type == 0);
    }
    if (m.init_team) {
      init = true;
      CHECK(*m.init_team == "holowalk");
      CHECK(m.init_unum == 1);
    }
  }
  CHECK(scene);
  CHECK(init);
  CHECK(syn == 127);
  CHECK(beams == 1);
  CHECK(says > 10);
}

TEST_CASE("transcript: seeded random mutations and cuts give a read or a MessageError", "[simspark]") {
  // Thousands of hostile variants of the real messages: bytes flipped, inserted, deleted,
  // spans duplicated, the message cut anywhere. Each must read or fail with a MessageError
  // whose offset lies inside the message; nothing else may escape.
  const auto lines = ReadTranscript(test_support::AgentTranscriptPath());
  std::mt19937_64 rng(20261217);
  const std::string specials = "() \"\\\0\x01\xff.-e9";
  int reads = 0, errors = 0;
  for (int n = 0; n < 6000; ++n) {
    std::string m = lines[rng() % lines.size()].payload;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !m.empty(); ++e) {
      const size_t at = rng() % m.size();
      switch (rng() % 5) {
        case 0: m[at] = specials[rng() % specials.size()]; break;
        case 1: m.insert(at, 1, static_cast<char>(rng() % 256)); break;
        case 2: m.erase(at, 1 + rng() % 8); break;
        case 3: m.insert(at, m.substr(at, rng() % 64)); break;
        case 4: m.resize(at); break;
      }
    }
    bool ok = true;
    for (int reader = 0; reader < 2; ++reader) {
      try {
        if (reader == 0) simspark::ReadPerceptors(m);
        else simspark::ReadEffectors(m);
      } catch (const simspark::MessageError& error) {
        ok = false;
        CHECK(error.offset() <= m.size());
        CHECK(std::string(error.what()).find(" at byte ") != std::string::npos);
      }
    }
    (ok ? reads : errors) += 1;
  }
  // Both outcomes occur: the mutations are not all harmless, nor all fatal.
  CHECK(reads > 100);
  CHECK(errors > 1000);
}
