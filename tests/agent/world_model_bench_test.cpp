// Timing of the world model (a benchmark print, not a timed assertion): 18 agents on the 2011
// field, each looking around while walking, with the ball and the other 17 robots in the scene
// and vision every third cycle, as in a 9 vs 9 game. The percepts are rendered beforehand so only
// WorldModel::Update is timed, in thread CPU time (the build machine is shared: wall time there
// includes other processes' turns).

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>

#include "agent/world_model/world_model.h"
#include "core/random.h"
#include "tests/agent/world_model_render.h"

using namespace agent::world_model;

namespace {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

TEST_CASE("world model update cost for 18 agents (benchmark print)", "[world_model][bench]") {
  constexpr int kAgents = 18, kCycles = 300;
  constexpr double kDt = 0.02;
  auto map = BuildFieldMap(FieldDims2011());
  core::Rng rng(1);
  std::vector<wm_test::TruePose> start(kAgents);
  std::vector<wm_test::OtherRobot> robots;
  for (int a = 0; a < kAgents; ++a) {
    const agent::Side side = a < 9 ? agent::Side::kLeft : agent::Side::kRight;
    start[static_cast<size_t>(a)] = {rng.Uniform(-9, -1), rng.Uniform(-6, 6), rng.Uniform(-3, 3)};
    const wm_test::TruePose f = wm_test::ToField(side, start[static_cast<size_t>(a)]);
    robots.push_back({side == agent::Side::kLeft ? "left" : "right", 1 + a % 9, {f.x_m, f.y_m}});
  }
  std::vector<std::vector<agent::Percept>> percepts(kAgents);
  for (int a = 0; a < kAgents; ++a) {
    const agent::Side side = a < 9 ? agent::Side::kLeft : agent::Side::kRight;
    wm_test::Renderer render(side, core::DeriveSeed(2, static_cast<uint64_t>(a)));
    render.unum = 1 + a % 9;
    wm_test::TruePose pose = start[static_cast<size_t>(a)];
    for (int k = 0; k < kCycles; ++k) {
      const double t = k * kDt;
      wm_test::BodyPose body;
      body.head_yaw_deg = 110 * std::sin(2 * wm_test::kPi * t / 4.0 + a);
      body.turn_rate_rad_s = 0.1;
      pose = {pose.x_m + 0.2 * kDt * std::cos(pose.heading_rad),
              pose.y_m + 0.2 * kDt * std::sin(pose.heading_rad), pose.heading_rad + 0.1 * kDt};
      percepts[static_cast<size_t>(a)].push_back(
          render.Make(t, pose, body, k % 3 == 0, Eigen::Vector3d(0.5, 0.3, 0.042), robots));
    }
  }
  // Five timed repetitions from the same start; the median is printed (the machine is shared).
  const Odometry step{0.2 * kDt, 0, 0};
  std::vector<WorldModel> models;
  std::vector<double> totals_us, vision_us, other_us;
  for (int rep = 0; rep < 5; ++rep) {
    models.clear();
    for (int a = 0; a < kAgents; ++a) {
      models.emplace_back(WorldModelConfig{.team_name = a < 9 ? "left" : "right"},
                          core::DeriveSeed(3, static_cast<uint64_t>(a)), map);
      const auto& s = start[static_cast<size_t>(a)];
      models.back().ResetPose({s.x_m, s.y_m, s.heading_rad});
    }
    double vision_s = 0, other_s = 0;
    for (int k = 0; k < kCycles; ++k) {
      const double c0 = ThreadCpuSeconds();
      for (int a = 0; a < kAgents; ++a) {
        models[static_cast<size_t>(a)].Update(
            percepts[static_cast<size_t>(a)][static_cast<size_t>(k)], step);
      }
      const double dt = ThreadCpuSeconds() - c0;
      (k % 3 == 0 ? vision_s : other_s) += dt;
    }
    totals_us.push_back((vision_s + other_s) / (kAgents * kCycles) * 1e6);
    vision_us.push_back(vision_s / (kAgents * kCycles / 3.0) * 1e6);
    other_us.push_back(other_s / (kAgents * kCycles * 2.0 / 3.0) * 1e6);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double per_agent_cycle_us = median(totals_us);
  double line_points = 0, landmarks = 0;
  for (int a = 0; a < kAgents; ++a) {
    for (const auto& p : percepts[static_cast<size_t>(a)]) {
      if (!p.vision) continue;
      landmarks +=
          static_cast<double>(std::count_if(p.vision->landmarks.begin(), p.vision->landmarks.end(),
                                            [](const auto& l) { return l.has_value(); }));
      line_points += static_cast<double>(p.vision->lines.size());
    }
  }
  const double frames = kAgents * (kCycles / 3.0);
  std::cout << "world model (thread CPU time, median of 5): " << per_agent_cycle_us
            << " us per agent per cycle averaged (vision cycle " << median(vision_us)
            << " us, other cycle " << median(other_us) << " us), " << per_agent_cycle_us * kAgents
            << " us per cycle for 18 agents; " << landmarks / frames << " landmarks and "
            << line_points / frames << " lines per frame, "
            << models.front().localizer().params().particles << " particles\n";
  // The models did their job while being timed.
  for (int a = 0; a < kAgents; ++a)
    CHECK(models[static_cast<size_t>(a)].state().self.confidence > 0.3);
}
