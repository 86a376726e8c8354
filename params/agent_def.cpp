#include "params/agent_def.h"

#include <algorithm>

#include "core/canonical_text.h"
#include "core/error.h"
#include "core/fields.h"
#include "core/hash.h"
#include "core/problems.h"
#include "core/text.h"
#include "params/lookup.h"

namespace params {

namespace {

namespace behavior = agent::behavior;

const char* kAgentKeys[] = {"agent.name", "agent.description", "agent.policy", "agent.switching"};

std::string Origin(const core::Document& doc, const std::string& key) {
  const core::DocumentEntry* e = doc.Find(key);
  return e ? e->origin : doc.source();
}

// Resolves one set reference to its file, or throws naming the missing file.
std::filesystem::path ResolveSet(const std::string& reference, const std::string& origin,
                                 const std::string& agent_name, behavior::SetRole role,
                                 const std::filesystem::path& base_dir,
                                 const std::vector<std::filesystem::path>& set_dirs) {
  if (LooksLikePath(reference)) {
    std::filesystem::path path(reference);
    if (path.is_relative()) path = base_dir / path;
    if (!std::filesystem::is_regular_file(path)) {
      throw core::UsageError(
          "{}: agent `{}` needs the `{}` parameter set `{}`, but the file {} does not exist; "
          "create it (learned sets come from `holowalk learn`) or point `sets.{}` at an existing "
          "set",
          origin, agent_name, behavior::SetRoleName(role), reference, path.lexically_normal().string(),
          behavior::SetRoleName(role));
    }
    return path;
  }
  std::vector<std::filesystem::path> search = set_dirs;
  search.push_back(ShippedDir(ParamsKind::kSet));
  auto lookup = FindNamedFile(reference, search, NameMatch::kExact);
  if (lookup.found) return *lookup.found;
  std::vector<std::string> tried;
  for (const auto& dir : search) {
    const auto candidate = dir / (reference + ".toml");
    const std::string shown = std::filesystem::weakly_canonical(candidate).string();
    if (std::find(tried.begin(), tried.end(), shown) == tried.end()) tried.push_back(shown);
  }
  auto& known = lookup.known;
  std::sort(known.begin(), known.end());
  known.erase(std::unique(known.begin(), known.end()), known.end());
  throw core::UsageError(
      "{}: agent `{}` needs the `{}` parameter set `{}`, but no such file exists (looked for {}); "
      "sets available: {}{}. Learned sets are written by `holowalk learn`; until then this agent "
      "cannot play",
      origin, agent_name, behavior::SetRoleName(role), reference, core::Join(tried, ", "),
      known.empty() ? "none" : core::Join(known, ", "), core::DidYouMean(reference, known));
}

}  // namespace

AgentDefinition ParseAgentDefinition(std::string_view text, const std::string& source,
                                     const std::filesystem::path& base_dir,
                                     const std::vector<std::filesystem::path>& set_dirs) {
  const core::Document doc = core::Document::ParseToml(text, source);
  AgentDefinition def;
  std::vector<std::string> problems;
  auto collect = core::ProblemCollector(problems);
  auto require = [&](const std::string& key, std::string& out, std::string_view meaning) {
    if (!doc.Has(key)) {
      problems.push_back(fmt::format("{}: missing key `{}` ({})", source, key, meaning));
      return;
    }
    collect([&] { out = doc.GetString(key); });
  };
  std::string policy, switching;
  require("agent.name", def.name, "the agent's name");
  require("agent.description", def.description, "what the agent is");
  require("agent.policy", policy, "movement policy: turn-toward or holonomic");
  require("agent.switching", switching, "set switching rule: single, sprint or final");
  if (!policy.empty()) collect([&] { def.policy = behavior::MovementPolicyByName(policy); });
  if (!switching.empty()) collect([&] { def.switching = behavior::SwitchingRuleByName(switching); });

  // Known keys: the [agent] keys and the [sets] roles the rule needs.
  std::vector<std::string> known(std::begin(kAgentKeys), std::end(kAgentKeys));
  const std::vector<behavior::SetRole> roles = agent::RequiredSetRoles(def.switching);
  for (const auto role : roles) known.push_back("sets." + std::string(behavior::SetRoleName(role)));
  for (const auto& key : known)
    if (doc.Has(key)) doc.MarkConsumed(key);
  collect([&] { doc.RejectUnconsumed(known); });
  std::vector<std::pair<behavior::SetRole, std::string>> references;
  for (const auto role : roles) {
    const std::string key = "sets." + std::string(behavior::SetRoleName(role));
    if (!doc.Has(key)) {
      problems.push_back(fmt::format("{}: missing key `{}`: switching rule `{}` needs sets {}",
                                     source, key, switching,
                                     [&] {
                                       std::vector<std::string> names;
                                       for (auto r : roles) names.emplace_back(behavior::SetRoleName(r));
                                       return core::Join(names, ", ");
                                     }()));
      continue;
    }
    collect([&] { references.emplace_back(role, doc.GetString(key)); });
  }
  if (!problems.empty()) throw core::UsageError("{}", core::Join(problems, "\n"));

  std::vector<std::filesystem::path> dirs = set_dirs;
  dirs.push_back(base_dir / ".." / "sets");
  core::Hasher hasher, legacy;
  def.file_hash = core::ContentHash(text);
  hasher.Add(core::ContentHash(core::CanonicalText(doc, {"agent.description"})));
  legacy.Add(def.file_hash);
  for (const auto& [role, reference] : references) {
    const std::string origin = Origin(doc, "sets." + std::string(behavior::SetRoleName(role)));
    const auto path = ResolveSet(reference, origin, def.name, role, base_dir, dirs);
    AgentSet entry{role, reference, LoadParameterSetFile(path)};
    hasher.Add(behavior::SetRoleName(role)).Add(entry.set.content_hash);
    legacy.Add(behavior::SetRoleName(role)).Add(entry.set.legacy_hash);
    def.sets.push_back(std::move(entry));
  }
  def.origin = source;
  def.agent_hash = hasher.hex();
  def.legacy_hash = legacy.hex();
  return def;
}

AgentDefinition LoadAgentDefinitionFile(const std::filesystem::path& path) {
  return ParseAgentDefinition(ReadTextFile(path, "agent file"), path.string(), path.parent_path());
}

AgentDefinition LoadAgentDefinition(const std::string& name_or_path,
                                    const std::vector<std::filesystem::path>& dirs) {
  if (LooksLikePath(name_or_path) && !std::filesystem::is_regular_file(name_or_path))
    throw core::UsageError("agent file `{}` does not exist", name_or_path);
  return LoadAgentDefinitionFile(FindParamsFile(ParamsKind::kAgent, name_or_path, dirs));
}

agent::SoccerAgentConfig SoccerConfigFor(const AgentDefinition& definition,
                                         const std::string& team_name, int team_size) {
  agent::SoccerAgentConfig config;
  config.team_name = team_name;
  config.team_size = team_size;
  config.behavior.policy = definition.policy;
  config.behavior.switching = definition.switching;
  for (const auto& s : definition.sets) config.sets[static_cast<size_t>(s.role)] = s.set.walk;
  return config;
}

referee::TeamSetup TeamFor(const AgentDefinition& definition, const std::string& team_name,
                           int team_size) {
  auto config = std::make_shared<const agent::SoccerAgentConfig>(
      SoccerConfigFor(definition, team_name, team_size));
  auto map = agent::world_model::BuildFieldMap(agent::world_model::FieldDims2011());
  referee::TeamSetup team;
  team.team_name = team_name;
  team.make_agent = [config, map](agent::Side, int, uint64_t seed) -> std::unique_ptr<agent::Agent> {
    return std::make_unique<agent::SoccerAgent>(*config, seed, map);
  };
  return team;
}

}  // namespace params
