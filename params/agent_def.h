#pragma once
// Agent definition files (params/agents/*.toml): an agent is a name, its walk parameter sets by
// role, the rule that switches between them and its movement policy (DESIGN 5). Users add an
// agent by adding a file:
//
//   [agent]
//   name = "Final"
//   description = "UT Austin Villa 2011: goToTarget, sprint and positioning sets"
//   policy = "turn-toward"        # or "holonomic"
//   switching = "final"           # single | sprint | final
//   [sets]                        # role = set name (params/sets/NAME.toml) or a path
//   goToTarget = "goToTarget"     # relative paths are relative to the agent file
//   sprint = "sprint"
//   positioning = "positioning"
//
// The roles a rule needs: single -> walk; sprint -> goToTarget, sprint; final -> goToTarget,
// sprint, positioning; exactly those. Loading is strict (unknown keys with a did-you-mean,
// missing keys, unknown policy or rule); a set file that does not exist is a usage error naming
// the file, never silently replaced. Hash: the agent file's values (every key but the
// description) and each role's set hash, combined (params/content_hash.h).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "agent/behavior/movement.h"
#include "agent/behavior/set_switching.h"
#include "agent/soccer_agent.h"
#include "params/parameter_set.h"
#include "referee/game.h"

namespace params {

struct AgentSet {
  agent::behavior::SetRole role = agent::behavior::SetRole::kWalk;
  std::string reference;  ///< as written in the file
  ParameterSet set;
};

struct AgentDefinition {
  std::string name;
  std::string description;
  agent::behavior::MovementPolicy policy = agent::behavior::MovementPolicy::kTurnToward;
  agent::behavior::SwitchingRule switching = agent::behavior::SwitchingRule::kSingle;
  std::vector<AgentSet> sets;  ///< in the rule's role order
  std::string origin;          ///< the file it was read from
  std::string file_hash;       ///< core::ContentHash of the file's text
  std::string agent_hash;      ///< 16 hex: the file's values and every role's set hash
  std::string legacy_hash;     ///< what stores recorded before 2026-12-17: the file's text hash
                               ///< and every set's legacy hash
};

/// Parses an agent from TOML text; `source` names it in errors, `base_dir` anchors relative set
/// paths, `set_dirs` are searched for set names before the source tree's params/sets.
AgentDefinition ParseAgentDefinition(std::string_view text, const std::string& source,
                                     const std::filesystem::path& base_dir,
                                     const std::vector<std::filesystem::path>& set_dirs = {});

/// Loads an agent file; set names are looked up in the file's ../sets, then params/sets.
AgentDefinition LoadAgentDefinitionFile(const std::filesystem::path& path);

/// Loads an agent by name (case-insensitive: NAME.toml in `dirs`, then the shipped
/// params/agents) or by path (anything with a '/' or ending in .toml): params/lookup.h.
AgentDefinition LoadAgentDefinition(const std::string& name_or_path,
                                    const std::vector<std::filesystem::path>& dirs = {});

/// The soccer agent configuration of a definition, for a team name.
agent::SoccerAgentConfig SoccerConfigFor(const AgentDefinition& definition,
                                         const std::string& team_name, int team_size = 9);

/// A game team of soccer agents of this definition: every agent shares one field map (read-only)
/// and gets its own seed from the runner.
referee::TeamSetup TeamFor(const AgentDefinition& definition, const std::string& team_name,
                           int team_size = 9);

}  // namespace params
