// A hand-run trace of a short game (not a CI test): each second, every robot's true pose, its
// own estimate, role, dribble phase and walker mode. Run:
//   build/tests/referee_game_trace_test "[.trace]" (env TRACE_LEFT, TRACE_RIGHT, TRACE_SECONDS)

#include <cstdio>
#include <cstdlib>
#include <numbers>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "agent/soccer_agent.h"
#include "tests/agent/walk_test_params.h"
#include "referee/game.h"

namespace {

std::string Env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

}  // namespace

TEST_CASE("trace a short game", "[.trace]") {
  // Agents by walk: "fast" (utaustinvilla-pos-t0) or "initial"; policy from TRACE_POLICY_*.
  struct Def {
    std::string name;
    agent::walk::WalkParams walk;
    agent::behavior::MovementPolicy policy;
  };
  auto def = [](const std::string& which, const std::string& policy) {
    return Def{which, which == "fast" ? walk_test::PosT0() : walk_test::Initial(),
               agent::behavior::MovementPolicyByName(policy)};
  };
  const Def left = def(Env("TRACE_LEFT", "fast"), Env("TRACE_POLICY_LEFT", "turn-toward"));
  const Def right = def(Env("TRACE_RIGHT", "initial"), Env("TRACE_POLICY_RIGHT", "turn-toward"));
  const double seconds = std::stod(Env("TRACE_SECONDS", "20"));
  std::vector<agent::SoccerAgent*> agents;
  auto team = [&](const Def& d, const std::string& name) {
    agent::SoccerAgentConfig config;
    config.team_name = name;
    config.behavior.policy = d.policy;
    config.sets[0] = d.walk;
    auto map = agent::world_model::BuildFieldMap(agent::world_model::FieldDims2011());
    referee::TeamSetup setup;
    setup.team_name = name;
    setup.make_agent = [config, map, &agents](agent::Side, int, uint64_t seed) {
      auto a = std::make_unique<agent::SoccerAgent>(config, seed, map);
      agents.push_back(a.get());
      return std::unique_ptr<agent::Agent>(std::move(a));
    };
    return setup;
  };
  referee::GameConfig config;
  config.seed = std::stoull(Env("TRACE_SEED", "1"));
  config.half_seconds = seconds / 2;
  const int every = std::stoi(Env("TRACE_EVERY", "50"));
  config.observer = [&](const referee::Simulation& sim, const referee::RulesAdapter& rules) {
    if (sim.cycle() % every != 0) return;
    const auto ball = sim.world().Ball().position_m;
    fmt::print("t={:.2f} mode={} score {}:{} ball ({:.2f},{:.2f})\n", rules.state().game_time_s(),
               agent::PlayModeName(rules.state().play_mode), rules.state().score_left,
               rules.state().score_right, ball.x(), ball.y());
    for (int i = 0; i < sim.num_robots(); ++i) {
      const auto& r = sim.world().Readings(referee::RobotId{i});
      const Eigen::Vector3d f = r.torso_pose.linear() * Eigen::Vector3d::UnitY();
      const agent::SoccerAgent* a = agents[static_cast<size_t>(i)];
      const auto& w = a->world();
      const auto& d = a->decision();
      const double sgn = r.side == agent::Side::kLeft ? 1 : -1;
      fmt::print(
          "  {}{} true ({:6.2f},{:6.2f},{:5.0f}) est ({:6.2f},{:6.2f},{:5.0f}) c{:.2f} ball {} "
          "({:5.2f},{:5.2f}) age {:4.1f} | {} {} {} tgt ({:5.2f},{:5.2f},{}) z{:.2f} st{} step {:.1f} f{}\n",
          r.side == agent::Side::kLeft ? 'L' : 'R', r.unum, sgn * r.torso_pose.translation().x(),
          sgn * r.torso_pose.translation().y(),
          std::atan2(sgn * f.y(), sgn * f.x()) * 180 / std::numbers::pi, w.self.pose.x_m,
          w.self.pose.y_m, w.self.pose.heading_rad * 180 / std::numbers::pi, w.self.confidence,
          w.ball.known, w.ball.position_m.x(), w.ball.position_m.y(), std::min(w.ball.age_s, 99.0),
          agent::behavior::RoleName(d.role),
          d.dribble ? agent::behavior::DribblePhaseName(*d.dribble) : "-",
          agent::WalkerModeName(a->walker().status().mode), d.target.x_m, d.target.y_m,
          d.target.heading_deg ? fmt::format("{:.0f}", *d.target.heading_deg) : "-",
          r.torso_pose.translation().z(), d.stand, a->walker().status().step.x_mm, a->walker().status().falls);
      if (std::getenv("TRACE_TILT")) {
        // Torso pitch and roll (deg): the world model's IMU estimate vs the truth.
        const Eigen::Matrix3d est = w.body.torso_rotation;  // robot frame (x fwd, y left) -> level
        const Eigen::Matrix3d tru = r.torso_pose.linear();   // construction frame (x right, y fwd)
        constexpr double kDeg = 180 / std::numbers::pi;
        fmt::print("    tilt est pitch {:6.2f} roll {:6.2f} | true pitch {:6.2f} roll {:6.2f}\n",
                   -std::asin(est(2, 0)) * kDeg, std::asin(est(2, 1)) * kDeg,
                   -std::asin(tru(2, 1)) * kDeg, -std::asin(tru(2, 0)) * kDeg);
      }
    }
  };
  const auto result = referee::RunGame(config, team(left, left.name + "-L"), team(right, right.name + "-R"));
  fmt::print("score {}:{} aborted {} {}\n", result.score_left, result.score_right, result.aborted,
             result.error);
}

