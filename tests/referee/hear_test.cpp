#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "referee/hear.h"

namespace {

using agent::Side;
using referee::HearBody;
using referee::HearConfig;
using referee::HearState;

struct Crowd {
  std::vector<HearBody> bodies;
  std::vector<HearState> states;
  void Add(Side side, int unum, Eigen::Vector3d position) {
    bodies.push_back({side, unum, position});
    states.push_back(referee::InitialHearState(HearConfig{}));
  }
};

}  // namespace

TEST_CASE("say accepts up to 20 printable characters without space or parentheses", "[hear]") {
  const HearConfig config;
  CHECK_FALSE(referee::SayProblem(config, "hello"));
  CHECK_FALSE(referee::SayProblem(config, std::string(20, 'a')));
  CHECK_FALSE(referee::SayProblem(config, "x=1.5;y:-2!#~"));
  CHECK(referee::SayProblem(config, std::string(21, 'a')));
  CHECK(referee::SayProblem(config, ""));
  CHECK(referee::SayProblem(config, "two words"));
  CHECK(referee::SayProblem(config, "a(b"));
  CHECK(referee::SayProblem(config, "a)b"));
  CHECK(referee::SayProblem(config, "tab\there"));
  CHECK(referee::SayProblem(config, "caf\xc3\xa9"));
  // The message names the problem.
  CHECK(referee::SayProblem(config, std::string(21, 'a'))->find("21") != std::string::npos);
}

TEST_CASE("a rejected say reaches nobody, not even the speaker", "[hear]") {
  const HearConfig config;
  Crowd crowd;
  crowd.Add(Side::kLeft, 1, {0, 0, 0.3});
  crowd.Add(Side::kLeft, 2, {1, 0, 0.3});
  referee::Broadcast(config, crowd.bodies[0], "no spaces", crowd.bodies, crowd.states);
  for (auto& state : crowd.states) CHECK(referee::CollectHeard(config, state, 1.0).empty());
}

TEST_CASE("the speaker hears itself, others within 50 m hear it with a direction", "[hear]") {
  const HearConfig config;
  Crowd crowd;
  crowd.Add(Side::kLeft, 1, {0, 0, 0.3});     // speaker
  crowd.Add(Side::kLeft, 2, {0, -10, 0.3});   // mate 10 m to the right (speaker at +y)
  crowd.Add(Side::kRight, 1, {0, -10, 0.3});  // opponent at the same place
  crowd.Add(Side::kLeft, 3, {49.0, 0, 0.3});  // in range
  crowd.Add(Side::kLeft, 4, {51.0, 0, 0.3});  // out of range
  referee::Broadcast(config, crowd.bodies[0], "go", crowd.bodies, crowd.states);

  const auto self = referee::CollectHeard(config, crowd.states[0], 12.34);
  REQUIRE(self.size() == 1);
  CHECK(self[0].self);
  CHECK(self[0].message == "go");
  CHECK(self[0].time_s == 12.34);

  const auto mate = referee::CollectHeard(config, crowd.states[1], 12.34);
  REQUIRE(mate.size() == 1);
  CHECK_FALSE(mate[0].self);
  CHECK(mate[0].direction_deg == Approx(90.0));  // the speaker lies toward +y

  // The right team's frame is turned 180 deg: the same speaker lies toward its -y.
  const auto opponent = referee::CollectHeard(config, crowd.states[2], 12.34);
  REQUIRE(opponent.size() == 1);
  CHECK(opponent[0].direction_deg == Approx(-90.0));

  const auto far_mate = referee::CollectHeard(config, crowd.states[3], 12.34);
  REQUIRE(far_mate.size() == 1);
  CHECK(std::abs(far_mate[0].direction_deg) == Approx(180.0));
  CHECK(referee::CollectHeard(config, crowd.states[4], 12.34).empty());
}

TEST_CASE("hear direction in the listener team's frame", "[hear]") {
  CHECK(referee::HearDirectionDeg(Side::kLeft, {0, 0, 0}, {1, 1, 0}) == Approx(45.0));
  CHECK(referee::HearDirectionDeg(Side::kRight, {0, 0, 0}, {1, 1, 0}) == Approx(-135.0));
  CHECK(referee::HearDirectionDeg(Side::kLeft, {2, 0, 0}, {1, 0, 0}) == Approx(180.0));
  CHECK(referee::HearDirectionDeg(Side::kRight, {2, 0, 0}, {1, 0, 0}) == Approx(0.0));
}

TEST_CASE("hear capacity: one teammate and one opponent message per two cycles", "[hear]") {
  const HearConfig config;
  Crowd crowd;
  crowd.Add(Side::kLeft, 1, {0, 0, 0.3});   // listener
  crowd.Add(Side::kLeft, 2, {1, 0, 0.3});   // mate A
  crowd.Add(Side::kLeft, 3, {2, 0, 0.3});   // mate B
  crowd.Add(Side::kRight, 5, {3, 0, 0.3});  // opponent
  std::vector<std::string> mates_heard, opponents_heard;
  for (int cycle = 0; cycle < 10; ++cycle) {
    // Every cycle mate A, then mate B, then the opponent speak (in arrival order).
    const std::string tag = std::to_string(cycle);
    referee::Broadcast(config, crowd.bodies[1], "A" + tag, crowd.bodies, crowd.states);
    referee::Broadcast(config, crowd.bodies[2], "B" + tag, crowd.bodies, crowd.states);
    referee::Broadcast(config, crowd.bodies[3], "O" + tag, crowd.bodies, crowd.states);
    const auto heard = referee::CollectHeard(config, crowd.states[0], 0.02 * cycle);
    for (const auto& message : heard) {
      REQUIRE_FALSE(message.self);
      (message.message[0] == 'O' ? opponents_heard : mates_heard).push_back(message.message);
    }
    // The heard percept lists the teammate message before the opponent's.
    if (heard.size() == 2) CHECK(heard[1].message[0] == 'O');
  }
  // First arrival wins; then the capacity (max 2, +1 per cycle, -2 per message) refuses the
  // next cycle's messages.
  CHECK(mates_heard == std::vector<std::string>{"A0", "A2", "A4", "A6", "A8"});
  CHECK(opponents_heard == std::vector<std::string>{"O0", "O2", "O4", "O6", "O8"});
}

TEST_CASE("the speaker's own messages bypass its capacity", "[hear]") {
  const HearConfig config;
  Crowd crowd;
  crowd.Add(Side::kLeft, 1, {0, 0, 0.3});
  for (int cycle = 0; cycle < 4; ++cycle) {
    referee::Broadcast(config, crowd.bodies[0], "me", crowd.bodies, crowd.states);
    const auto heard = referee::CollectHeard(config, crowd.states[0], 0.0);
    REQUIRE(heard.size() == 1);
    CHECK(heard[0].self);
  }
}
