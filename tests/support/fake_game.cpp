// A stand-in for `holowalk game`, for the league tests: takes the same command line
//   fake_game game --left A --right B --seed S --half-seconds H --profile P
// and prints one holowalk-game/1 record in milliseconds. Scores are deterministic in (left,
// right, seed): each side scores a Poisson number of goals whose mean grows with a strength
// hashed from the agent's name, plus a small left-side advantage, so a league has real
// differences, a side bias, and identical games for a self-play pair sharing a seed.
//
// Agent names script failures (a name containing the word; "Once" needs
// HOLOWALK_FAKE_GAME_STATE, a directory counting attempts per game):
//   CrashOnce / CrashAlways    die by SIGSEGV (first attempt / every attempt)
//   HangOnce / HangAlways      hang until killed
//   GarbageOnce                print text that is not JSON (first attempt)
//   Exploder                   an aborted game: status "aborted", error "physics: ..."
// HOLOWALK_FAKE_GAME_DELAY_MS sleeps that long before printing (for kill-mid-run tests).

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/hash.h"
#include "core/random.h"

namespace {

bool Has(const std::string& name, const char* word) { return name.find(word) != std::string::npos; }

// Mean goals of an agent: 0.3 to 1.5, from its name.
double Strength(const std::string& name) {
  return 0.3 + 1.2 * static_cast<double>(core::Fnv1a64(name) % 1000) / 1000.0;
}

int Poisson(core::Rng& rng, double mean) {
  const double limit = std::exp(-mean);
  double product = rng.Uniform01();
  int k = 0;
  while (product > limit) {
    ++k;
    product *= rng.Uniform01();
  }
  return k;
}

// Counts attempts of one game in the state directory; returns the count including this one.
int Attempt(const std::string& key) {
  const char* dir = std::getenv("HOLOWALK_FAKE_GAME_STATE");
  if (!dir) return 1;
  const auto path = std::filesystem::path(dir) / (core::ContentHash(key) + ".attempts");
  int count = 0;
  {
    std::ifstream in(path);
    in >> count;
  }
  ++count;
  std::ofstream(path) << count;
  return count;
}

[[noreturn]] void Crash() {
  signal(SIGSEGV, SIG_DFL);
  raise(SIGSEGV);
  std::abort();
}

[[noreturn]] void Hang() {
  for (;;) pause();
}

}  // namespace

int main(int argc, char** argv) {
  std::string left, right, profile;
  std::uint64_t seed = 0;
  double half_seconds = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "fake_game: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "game") continue;
    if (a == "--left") left = next();
    else if (a == "--right") right = next();
    else if (a == "--seed") seed = std::stoull(next());
    else if (a == "--half-seconds") half_seconds = std::stod(next());
    else if (a == "--profile") profile = next();
    else {
      std::cerr << "fake_game: unknown argument " << a << "\n";
      return 2;
    }
  }
  if (left.empty() || right.empty() || profile.empty()) {
    std::cerr << "fake_game: --left, --right and --profile are required\n";
    return 2;
  }
  const std::string both = left + " " + right;
  const int attempt = Attempt(fmt::format("{}|{}|{}", left, right, seed));
  if (Has(both, "CrashAlways") || (Has(both, "CrashOnce") && attempt == 1)) Crash();
  if (Has(both, "HangAlways") || (Has(both, "HangOnce") && attempt == 1)) Hang();
  if (const char* delay = std::getenv("HOLOWALK_FAKE_GAME_DELAY_MS")) {
    std::this_thread::sleep_for(std::chrono::milliseconds(std::atol(delay)));
  }
  if (Has(both, "GarbageOnce") && attempt == 1) {
    std::cout << "{\"format\": \"holowalk-game/1\", truncated";
    return 0;
  }

  core::Rng rng(core::DeriveSeed(seed, "fake-game"));
  const int goals_left = Poisson(rng, Strength(left) + 0.15);
  const int goals_right = Poisson(rng, Strength(right));
  const bool aborted = Has(both, "Exploder");
  const auto side = [](const std::string& agent) {
    return nlohmann::json{{"agent", agent},
                          {"agent_hash", core::ContentHash(agent)},
                          {"set_hashes", {{"goToTarget", core::ContentHash(agent + "/goToTarget")}}}};
  };
  const nlohmann::json record = {
      {"format", "holowalk-game/1"},
      {"status", aborted ? "aborted" : "ok"},
      {"error", aborted ? nlohmann::json("physics: NaN in the ball's velocity at t = 123.4 s")
                        : nlohmann::json(nullptr)},
      {"left", side(left)},
      {"right", side(right)},
      {"seed", seed},
      {"half_seconds", half_seconds},
      {"profile", profile},
      {"build", "fake_game 1"},
      {"score", {{"left", aborted ? 0 : goals_left}, {"right", aborted ? 0 : goals_right}}},
      {"wall_s", 0.001},
      {"simulated_s", aborted ? 123.4 : 2 * half_seconds},
      {"real_time_factor", 1000.0},
      {"telemetry", {{"falls", {{"left", static_cast<int>(rng.Below(5))}, {"right", static_cast<int>(rng.Below(5))}}}}}};
  std::cout << record.dump() << "\n";
  return 0;
}
