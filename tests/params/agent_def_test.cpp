// Agent definition files: the shipped agents, strict loading, missing sets, names and hashes.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "params/agent_def.h"
#include "params/lookup.h"
#include "tests/support/usage_error.h"

namespace fs = std::filesystem;
using agent::behavior::MovementPolicy;
using agent::behavior::SetRole;
using agent::behavior::SwitchingRule;

namespace {

std::string ErrorOf(const std::function<void()>& f) { return test_support::UsageErrorOf(f); }

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("holowalk_agent_def_" + std::to_string(reinterpret_cast<uintptr_t>(this)));
    fs::remove_all(path);
    fs::create_directories(path / "agents");
    fs::create_directories(path / "sets");
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path Write(const std::string& rel, const std::string& text) const {
    std::ofstream(path / rel) << text;
    return path / rel;
  }
};

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const char* kSingle = R"([agent]
name = "Mine"
description = "a test agent"
policy = "holonomic"
switching = "single"
[sets]
walk = "initial"
)";

}  // namespace

TEST_CASE("shipped agents: Initial and Fast load, learned-set agents name the missing file",
          "[params][agent]") {
  const auto initial = params::LoadAgentDefinition("Initial");
  CHECK(initial.name == "Initial");
  CHECK(initial.policy == MovementPolicy::kTurnToward);
  CHECK(initial.switching == SwitchingRule::kSingle);
  REQUIRE(initial.sets.size() == 1);
  CHECK(initial.sets[0].role == SetRole::kWalk);
  CHECK(initial.sets[0].set.meta.name == "initial");
  CHECK(initial.agent_hash.size() == 16);

  const auto fast = params::LoadAgentDefinition("fast");  // names are case-insensitive
  CHECK(fast.name == "Fast");
  CHECK(fast.sets[0].set.meta.name == "utaustinvilla-pos-t0");
  CHECK(fast.agent_hash != initial.agent_hash);

  // The eight agents of DESIGN 5 (and Fast) all have files; the learned ones fail clearly
  // until their sets exist.
  const auto names = params::ListTomlStems(params::ShippedDir(params::ParamsKind::kAgent));
  for (const char* n : {"initial", "gototarget", "sprint", "final", "faceforward", "staticrewards",
                        "dynamicrewards", "dynamicavgrewards", "fast"}) {
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
  }
  struct Expect {
    const char* agent;
    const char* file;
  };
  for (const auto& [agent, file] :
       {Expect{"Final", "goToTarget.toml"}, Expect{"DynamicRewards", "dynamicRewards.toml"},
        Expect{"StaticRewards", "staticRewards.toml"}, Expect{"FaceForward", "faceForward.toml"}}) {
    if (fs::exists(params::ShippedDir(params::ParamsKind::kSet) / file)) continue;  // learned since
    const std::string message = ErrorOf([&] { params::LoadAgentDefinition(agent); });
    CAPTURE(message);
    CHECK(message.find(file) != std::string::npos);
    CHECK(message.find(agent) != std::string::npos);
  }
  // Once every learned set is shipped, the missing-set error is checked on an agent whose set
  // is not learned: it names the agent and the file it looked for, never substituting a set.
  TempDir dir;
  std::string text = kSingle;
  text.replace(text.find("\"initial\""), 9, "\"notLearnedYet\"");
  const auto path = dir.Write("agents/mine.toml", text);
  const std::string message = ErrorOf([&] { params::LoadAgentDefinition(path.string()); });
  CAPTURE(message);
  CHECK(message.find("notLearnedYet") != std::string::npos);
  CHECK(message.find("Mine") != std::string::npos);
}

TEST_CASE("agent files: unknown keys, bad values and missing roles are usage errors",
          "[params][agent]") {
  TempDir dir;
  const fs::path base = dir.path / "agents";
  auto parse = [&](const std::string& text) {
    return params::ParseAgentDefinition(text, "test.toml", base);
  };
  const auto ok = parse(kSingle);
  CHECK(ok.policy == MovementPolicy::kHolonomic);

  std::string text = kSingle;
  text.insert(text.find("[sets]"), "polcy = \"turn-toward\"\n");
  std::string message = ErrorOf([&] { parse(text); });
  CHECK(message.find("agent.polcy") != std::string::npos);

  text = kSingle;
  text.replace(text.find("holonomic"), 9, "sideways");
  message = ErrorOf([&] { parse(text); });
  CHECK(message.find("turn-toward") != std::string::npos);

  text = kSingle;
  text.replace(text.find("\"single\""), 8, "\"final\"");
  message = ErrorOf([&] { parse(text); });
  CHECK(message.find("sets.goToTarget") != std::string::npos);
  CHECK(message.find("sets.walk") != std::string::npos);  // not a role of the final rule

  text = kSingle;
  text.replace(text.find("\"initial\""), 9, "\"no-such-set\"");
  message = ErrorOf([&] { parse(text); });
  CHECK(message.find("no-such-set.toml") != std::string::npos);
  CHECK(message.find("sets.walk") == std::string::npos);

  text = kSingle;
  text.replace(text.find("\"initial\""), 9, "\"../sets/missing.toml\"");
  message = ErrorOf([&] { parse(text); });
  CHECK(message.find("missing.toml") != std::string::npos);

  message = ErrorOf([] { params::LoadAgentDefinition("Fianl"); });
  CHECK(message.find("final") != std::string::npos);  // did you mean
}

TEST_CASE("agent files: sets by relative path, the hash follows the file and every set",
          "[params][agent]") {
  TempDir dir;
  const std::string initial_text = ReadFile(params::ShippedDir(params::ParamsKind::kSet) / "initial.toml");
  dir.Write("sets/mine.toml", initial_text);
  std::string text = kSingle;
  text.replace(text.find("\"initial\""), 9, "\"../sets/mine.toml\"");
  const auto path = dir.Write("agents/mine.toml", text);
  const auto a = params::LoadAgentDefinition(path.string());
  CHECK(a.name == "Mine");
  CHECK(a.sets[0].set.content_hash == params::LoadParameterSet("initial").content_hash);
  // Found by name in a given directory too.
  CHECK(params::LoadAgentDefinition("MINE", {dir.path / "agents"}).agent_hash == a.agent_hash);

  // A set whose values change changes the agent hash; comments alone change only the file hash.
  std::string changed = initial_text;
  const auto at = changed.find("max_step_x_mm = ");
  REQUIRE(at != std::string::npos);
  changed.replace(at, changed.find('\n', at) - at, "max_step_x_mm = 45.0");
  dir.Write("sets/mine.toml", changed);
  const auto b = params::LoadAgentDefinition(path.string());
  CHECK(b.agent_hash != a.agent_hash);
  dir.Write("sets/mine.toml", initial_text);
  dir.Write("agents/mine.toml", text + "# a comment\n");
  const auto c = params::LoadAgentDefinition(path.string());
  CHECK(c.file_hash != a.file_hash);
  CHECK(c.sets[0].set.content_hash == a.sets[0].set.content_hash);

  // A definition becomes a soccer agent configuration with its sets by role.
  const auto config = params::SoccerConfigFor(a, "team", 9);
  CHECK(config.behavior.policy == MovementPolicy::kHolonomic);
  CHECK(config.sets[static_cast<size_t>(SetRole::kWalk)].has_value());
  CHECK_FALSE(config.sets[static_cast<size_t>(SetRole::kSprint)].has_value());
}
