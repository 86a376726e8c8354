#include "params/walk_source.h"

#include <cmath>
#include <limits>
#include <vector>

#include "agent/behavior/set_switching.h"
#include "core/error.h"
#include "core/fields.h"
#include "core/text.h"
#include "params/content_hash.h"
#include "params/lookup.h"

namespace params {

const ParameterSet& WalkSource::SetFor(double direction_deg, bool turn) const {
  if (set) return *set;
  using agent::behavior::SetRole;
  agent::behavior::SwitchingParams switching;
  const double bearing = turn ? 180.0 : std::abs(std::remainder(direction_deg, 360.0));
  SetRole role = agent->switching == agent::behavior::SwitchingRule::kSingle ? SetRole::kWalk
                                                                              : SetRole::kGoToTarget;
  for (int i = 0; i < 2; ++i)  // settle the hysteresis: the bearing never changes
    role = agent::behavior::ChooseSet(switching, agent->switching, role,
                                      std::numeric_limits<double>::infinity(), bearing);
  for (const auto& s : agent->sets)
    if (s.role == role) return s.set;
  return agent->sets.front().set;
}

std::string WalkSource::Migrated(std::string_view kind, const std::string& set_name,
                                 const std::string& recorded) const {
  if (kind == "walk") {
    return agent ? MigratedOrRecorded(HashedKind::kAgent, recorded,
                                      {agent->agent_hash, agent->legacy_hash})
                 : MigratedOrRecorded(HashedKind::kSet, recorded,
                                      {set->content_hash, set->legacy_hash});
  }
  std::vector<const ParameterSet*> sets;
  if (set) sets.push_back(&*set);
  if (agent)
    for (const auto& s : agent->sets) sets.push_back(&s.set);
  for (const auto* s : sets)
    if (s->meta.name == set_name)
      return MigratedOrRecorded(HashedKind::kSet, recorded, {s->content_hash, s->legacy_hash});
  return recorded;
}

namespace {

bool IsAgent(const std::string& name_or_path) {
  if (LooksLikePath(name_or_path)) return core::Document::LoadToml(name_or_path).Has("agent.name");
  const auto set = LookUpParamsFile(ParamsKind::kSet, name_or_path);
  const auto agent = LookUpParamsFile(ParamsKind::kAgent, name_or_path);
  if (!set.found && !agent.found) {
    std::vector<std::string> all = set.known;
    all.insert(all.end(), agent.known.begin(), agent.known.end());
    throw core::UsageError(
        "--walk `{}` is neither a parameter set (params/sets: {}) nor an agent (params/agents: "
        "{}){}",
        name_or_path, core::Join(set.known, ", "), core::Join(agent.known, ", "),
        core::DidYouMean(name_or_path, all));
  }
  return !set.found;
}

}  // namespace

WalkSource LoadWalkSource(const std::string& name_or_path) {
  WalkSource walk;
  if (IsAgent(name_or_path)) {
    walk.agent = LoadAgentDefinition(name_or_path);
    walk.name = walk.agent->name;
    walk.hash = walk.agent->agent_hash;
  } else {
    walk.set = LoadParameterSet(name_or_path);
    walk.name = walk.set->meta.name;
    walk.hash = walk.set->content_hash;
  }
  return walk;
}

}  // namespace params
