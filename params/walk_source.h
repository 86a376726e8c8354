#pragma once
// What walks in a speed run (DESIGN 6.2): a parameter set, or an agent whose switching rule
// picks a set per direction. The rule is applied to a target 10 m away along the direction with
// turning suppressed, so the bearing to the target stays the direction; with no ball on the
// field, Final's positioning set never engages.

#include <optional>
#include <string>
#include <string_view>

#include "params/agent_def.h"
#include "params/parameter_set.h"

namespace params {

struct WalkSource {
  std::string name;
  std::string hash;  ///< the set's content hash, or the agent's hash
  std::optional<AgentDefinition> agent;
  std::optional<ParameterSet> set;

  /// The set that walks in `direction_deg` (0 forward, 90 left), or turns in place.
  const ParameterSet& SetFor(double direction_deg, bool turn) const;

  /// A hash a speed store recorded, read against this walk (params/content_hash.h): `kind` "walk"
  /// (the campaign's walk hash) or "set" (a trial's set `set_name`); the canonical hash when the
  /// recorded one denotes today's file, else the recorded one.
  std::string Migrated(std::string_view kind, const std::string& set_name,
                       const std::string& recorded) const;
};

/// A name is a parameter set when params/sets has it, else an agent (params/lookup.h); a path
/// is an agent file when it has [agent] name, else a set file. A name that is neither is a
/// usage error naming --walk, the sets and agents there, and a did-you-mean.
WalkSource LoadWalkSource(const std::string& name_or_path);

}  // namespace params
