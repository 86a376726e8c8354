#pragma once
// Walk parameter-set files (params/sets/*.toml): a [meta] table (name, description, source,
// provenance) and a [walk] table stating every key of agent::walk::WalkFields(), none defaulted
// (DESIGN 8). Loading is strict: an unknown key (with a did-you-mean), a missing key, a wrong
// type or an out-of-range value is a usage error naming the file, line, key, value and the
// accepted range; all problems are reported together.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "agent/walk/walk_params.h"

namespace params {

struct ParameterSetMeta {
  std::string name;
  std::string description;
  std::string source;      ///< where the values come from (paper, release, learning run)
  std::string provenance;  ///< how they were obtained (copied, learned with seed ..., edited)
  bool operator==(const ParameterSetMeta&) const = default;
};

struct ParameterSet {
  ParameterSetMeta meta;
  agent::walk::WalkParams walk;
  std::string origin;        ///< the file it was read from (or the source name given)
  std::string file_hash;     ///< core::ContentHash of the file's text
  std::string content_hash;  ///< the set's identity: its [walk] values (params/content_hash.h),
                             ///< the same for files that differ in comments, layout or [meta]
  std::string legacy_hash;   ///< what stores recorded before 2026-12-17 (SaveParameterSet's text)
};

/// The canonical hash of a walk: its values, every key in field-list order (content_hash).
std::string WalkHash(const agent::walk::WalkParams& walk);

/// The field list of the [meta] table.
core::FieldList<ParameterSetMeta> MetaFields();

/// Parses a set from TOML text; `source` names it in errors.
ParameterSet ParseParameterSet(std::string_view text, const std::string& source);

/// Loads a set file by path.
ParameterSet LoadParameterSetFile(const std::filesystem::path& path);

/// Loads a set by name ("initial": NAME.toml searched in `dirs`, then in the shipped
/// params/sets) or by path (anything with a '/' or ending in .toml): params/lookup.h.
ParameterSet LoadParameterSet(const std::string& name_or_path,
                              const std::vector<std::filesystem::path>& dirs = {});

/// Canonical TOML text: [meta] then [walk], every key in field-list order, with units and
/// meanings as comments. Parsing it gives back the same set.
std::string SaveParameterSet(const ParameterSet& set);

}  // namespace params
