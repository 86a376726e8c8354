#include "serve/server.h"

#include <catch2/catch.hpp>

#include <future>
#include <thread>

#include "../support/transcript.h"
#include "params/agent_def.h"
#include "referee/world.h"
#include "simspark/agent_client.h"
#include "simspark/effectors.h"
#include "simspark/perceptors.h"

namespace {

serve::ServeConfig TestConfig(int agents) {
  serve::ServeConfig c;
  c.profile = referee::PhysicsProfileKind::kFast;
  c.agent_port = 0;
  c.bind_host = "127.0.0.1";
  c.agents = agents;
  c.silence_timeout_s = 20.0;
  return c;
}

// Records the robots' torso positions when the world starts and after every cycle.
struct TorsoWatch : serve::MonitorHook {
  std::vector<Eigen::Vector3d> start_m, now_m;
  std::vector<double> uprightness;
  void Read(serve::Server& s, std::vector<Eigen::Vector3d>& into) {
    into.clear();
    uprightness.clear();
    const referee::World& w = s.simulation()->world();
    for (int i = 0; i < w.num_robots(); ++i) {
      const auto& r = w.Readings(referee::RobotId{i});
      into.push_back(r.torso_pose.translation());
      uprightness.push_back(referee::TorsoUprightness(r));
    }
  }
  void SessionStarted(serve::Server& s) override { Read(s, start_m); }
  void BetweenCycles(serve::Server& s) override { Read(s, now_m); }
  void SessionEnded(serve::Server&, const serve::SessionResult&) override {}
};

// A scripted agent over a raw connection: scene, init, then `cycles` replies of `reply(i)`
// followed by (syn); returns every perceptor message received until then or until the server
// closed the connection.
std::vector<std::string> ScriptedAgent(uint16_t port, const std::string& team, int unum, int cycles,
                                       const std::function<std::string(int)>& reply) {
  simspark::Connection c = simspark::Connection::Open({"127.0.0.1", port}, 5.0);
  std::vector<std::string> got;
  c.Send(simspark::WriteScene({}));
  got.push_back(*c.Receive(10.0));
  c.Send(simspark::WriteInit(unum, team) + "(syn)");
  try {
    for (int i = 0; i < cycles; ++i) {
      auto m = c.Receive(10.0);
      if (!m) break;
      got.push_back(*m);
      c.Send(reply(i) + "(syn)");
    }
  } catch (const simspark::ConnectionClosed&) {
    // The server ended the session.
  }
  return got;
}

}  // namespace

TEST_CASE("serve: a holowalk agent connects over the agent protocol and walks", "[serve]") {
  serve::ServeConfig config = TestConfig(1);
  config.use_rules = false;
  config.initial_play_mode = agent::PlayMode::kPlayOn;
  config.max_cycles = 400;
  serve::Server server(config);
  TorsoWatch watch;
  server.SetMonitorHook(&watch);

  const params::AgentDefinition def =
      params::LoadAgentDefinition(HOLOWALK_SOURCE_DIR "/params/agents/final.toml");
  const referee::TeamSetup team = params::TeamFor(def, "Walkers");
  auto client = std::async(std::launch::async, [&] {
    simspark::ClientConfig c;
    c.server = {"127.0.0.1", server.agent_port()};
    c.team = "Walkers";
    c.unum = 4;
    c.sync = true;
    c.silence_timeout_s = 20.0;
    std::vector<agent::Percept> first;
    try {
      simspark::RunClient(c, [&](agent::Side side, int unum) { return team.make_agent(side, unum, 7); },
                          [&](const agent::Percept& p, const agent::Action&) {
                            if (first.empty()) first.push_back(p);
                          });
    } catch (const core::Error&) {
      // The server ends the session after max_cycles: "server gone" is the expected end.
    }
    return first;
  });
  const serve::SessionResult r = server.RunSession();
  const std::vector<agent::Percept> first = client.get();

  CHECK(r.end == "max cycles");
  CHECK(r.cycles == 400);
  CHECK(r.agents == 1);
  REQUIRE(first.size() == 1);
  CHECK(first[0].side == agent::Side::kLeft);
  CHECK(first[0].unum == 4);
  REQUIRE(watch.now_m.size() == 1);
  // SimSpark's init placement of left #4: (-L/2 + 0.8, W/2 - 0.8 - 3 * 1.2).
  CHECK(watch.start_m[0].x() == Approx(-9.7).margin(1e-6));
  CHECK(watch.start_m[0].y() == Approx(2.6).margin(1e-6));
  // Final walks toward the ball at the centre spot: over a metre in 8 s, still upright.
  const double before_m = watch.start_m[0].head<2>().norm();
  const double after_m = watch.now_m[0].head<2>().norm();
  CHECK(before_m - after_m > 1.0);
  CHECK(watch.now_m[0].z() > 0.25);
  CHECK(watch.uprightness[0] > 0.6);
}

TEST_CASE("serve: two teams get sides and hear labels name the speaker's team", "[serve]") {
  serve::ServeConfig config = TestConfig(2);
  config.max_cycles = 30;
  serve::Server server(config);
  auto speaker = std::async(std::launch::async, [&] {
    return ScriptedAgent(server.agent_port(), "Talkers", 0, 40,
                         [](int i) { return i == 5 ? std::string("(say hi_there)") : std::string(); });
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  auto listener = std::async(std::launch::async, [&] {
    return ScriptedAgent(server.agent_port(), "Listeners", 3, 40, [](int) { return std::string(); });
  });
  const serve::SessionResult r = server.RunSession();
  const auto said = speaker.get();
  const auto heard = listener.get();
  CHECK(r.agents == 2);
  CHECK(r.play_mode == agent::PlayMode::kBeforeKickOff);
  // The speaker (unum 0) got the lowest free number; the listener asked for #3.
  simspark::PerceptTracker talker, hearer;
  for (const auto& m : said) talker.Complete(simspark::ReadPerceptors(m));
  bool heard_label = false;
  for (const auto& m : heard) {
    const auto p = simspark::ReadPerceptors(m);
    hearer.Complete(p);
    for (size_t i = 0; i < p.percept.heard.size(); ++i) {
      CHECK(p.percept.heard[i].message == "hi_there");
      CHECK_FALSE(p.percept.heard[i].self);
      heard_label = heard_label || p.hear_teams[i] == "Talkers";
    }
  }
  // The team that sent init first is left; under load either agent may be first.
  REQUIRE(talker.side());
  REQUIRE(hearer.side());
  CHECK(*talker.side() != *hearer.side());
  CHECK(talker.unum() == 1);
  CHECK(hearer.unum() == 3);
  CHECK(heard_label);
  // Every world percept has the 22 joints, SimSpark's time step and the score.
  const auto last = simspark::ReadPerceptors(heard.back());
  CHECK(last.joints == agent::kNumJoints);
  CHECK(last.score_left == 0);
  const auto before = simspark::ReadPerceptors(heard[heard.size() - 2]);
  CHECK(last.percept.time_s - before.percept.time_s == Approx(0.02).margin(0.005));
}

TEST_CASE("serve: an agent's bad message drops it with the offending bytes named", "[serve]") {
  // The first reply answers the last lobby percept; the sixth is sent in the world.
  serve::ServeConfig config = TestConfig(1);
  serve::Server server(config);
  auto agent = std::async(std::launch::async, [&] {
    try {
      ScriptedAgent(server.agent_port(), "Bad", 2, 10,
                    [](int i) { return i == 5 ? std::string("(he1 fast)") : std::string("(he1 0.5)"); });
    } catch (const core::Error&) {
    }
  });
  const serve::SessionResult r = server.RunSession();
  agent.get();
  CHECK(r.end == "agents gone");
  REQUIRE(server.slots().size() == 1);
  CHECK_THAT(server.slots()[0]->end,
             Catch::Contains("the velocity of (he1 ...): `fast` is not a finite number at byte 5"));
  CHECK(server.slots()[0]->action.joint_velocity_rad_s[0] == 0.5);
}

TEST_CASE("serve: a third team and a taken number are refused in the lobby", "[serve]") {
  serve::ServeConfig config = TestConfig(4);
  config.lobby_timeout_s = 2.5;  // from the session's start: all four have tried by then
  config.max_cycles = 5;
  serve::Server server(config);
  auto run = [&](const std::string& team, int unum) {
    return std::async(std::launch::async, [&server, team, unum] {
      try {
        ScriptedAgent(server.agent_port(), team, unum, 100'000, [](int) { return std::string(); });
      } catch (const core::Error&) {
      }
    });
  };
  // The lobby takes the inits in the order they arrive: it runs before the agents connect, one
  // at a time, so A and B are the session's teams.
  auto session = std::async(std::launch::async, [&server] { return server.RunSession(); });
  const auto gap = std::chrono::milliseconds(300);
  auto a = run("A", 1);
  std::this_thread::sleep_for(gap);
  auto b = run("B", 1);
  std::this_thread::sleep_for(gap);
  auto c = run("C", 1);
  std::this_thread::sleep_for(gap);
  auto d = run("A", 1);
  const serve::SessionResult r = session.get();
  a.get(), b.get(), c.get(), d.get();
  CHECK(r.agents == 2);
  // Slots are in connection order, which load can change: look the refusals up by what they say.
  std::string ends;
  for (const auto& s : server.slots()) ends += s->end + "\n";
  CHECK_THAT(ends, Catch::Contains("a third team `C`"));
  CHECK_THAT(ends, Catch::Contains("uniform number 1 of team `A` is taken"));
}

TEST_CASE("serve: a real agent's transcript replayed against serve is understood", "[serve]") {
  // The client side of tests/simspark/data/agent.txt (captured against rcssserver3d 0.7.1):
  // scene + (syn), init, then 125 replies (joint velocities, a beam to (-3, 0, 0), says,
  // (syn)), each sent after one percept, as the real agent did.
  std::vector<std::string> sent;
  for (const auto& line : test_support::ReadTranscript(test_support::AgentTranscriptPath()))
    if (line.from_client) sent.push_back(line.payload);
  REQUIRE(sent.size() == 127);
  serve::ServeConfig config = TestConfig(1);
  serve::Server server(config);
  TorsoWatch watch;
  server.SetMonitorHook(&watch);
  auto agent = std::async(std::launch::async, [&] {
    std::vector<std::string> got;
    simspark::Connection c = simspark::Connection::Open({"127.0.0.1", server.agent_port()}, 5.0);
    try {
      for (const std::string& m : sent) {
        c.Send(m);
        got.push_back(*c.Receive(10.0));
      }
    } catch (const core::Error&) {
    }
    server.Stop();
    return got;
  });
  const serve::SessionResult r = server.RunSession();
  const std::vector<std::string> got = agent.get();
  REQUIRE(got.size() == sent.size());
  REQUIRE(server.slots().size() == 1);
  // Never dropped for a message: at most for closing the connection at the end.
  const std::string end = server.slots()[0]->end;
  CHECK((end.empty() || end.find("closed the connection") != std::string::npos));
  CHECK(server.slots()[0]->team == "holowalk");
  CHECK(r.agents == 1);
  // The beam of cycle 2 (BeforeKickOff) put the robot at (-3, 0).
  REQUIRE(watch.now_m.size() == 1);
  CHECK(watch.now_m[0].x() == Approx(-3.0).margin(0.1));
  CHECK(watch.now_m[0].y() == Approx(0.0).margin(0.1));
  simspark::PerceptTracker tracker;
  int self_heard = 0, vision = 0;
  for (const std::string& m : got) {
    const simspark::PerceptorMessage p = simspark::ReadPerceptors(m);
    tracker.Complete(p);
    CHECK(p.joints == agent::kNumJoints);
    vision += p.percept.vision.has_value();
    for (size_t i = 0; i < p.percept.heard.size(); ++i) {
      if (!p.percept.heard[i].self) continue;
      ++self_heard;
      CHECK_THAT(p.percept.heard[i].message, Catch::StartsWith("hw1."));
      CHECK(p.hear_teams[i] == "holowalk");
    }
  }
  CHECK(tracker.unum() == 1);
  CHECK(tracker.side() == agent::Side::kLeft);
  CHECK(self_heard >= 15);  // (say hw1.N) every 6th of 125 cycles
  CHECK(vision >= 35);      // every third cycle once the world runs
}
