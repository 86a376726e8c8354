#pragma once
// Content hashes of parameter sets, tasks, courses and agents, and the reading of hashes that
// stores recorded before 2026-12-17.
//
// A content hash is the identity a store records for what it ran (a learning run's task, course,
// start and fixed sets; a speed campaign's walk; a league game's agents), and compares on resume.
// It is canonical: taken over the parsed values, never over comments, layout or documentation
// strings, so editing a comment or a description keeps every identity and a value edit changes
// it (16 hex digits of FNV-1a 64):
//   set     the [walk] values, every key in field-list order, exact doubles ([meta] is
//           documentation: a set's name, description, source and provenance are not its walk)
//   task    every key of the file except task.description, sorted, values normalised
//   course  name, label and every segment's values ([course] description is documentation)
//   agent   every key of the file except agent.description, then each role and its set's hash
//
// Stores written before 2026-12-17 recorded legacy hashes: of the raw file text (tasks, courses,
// agent files) and of a set's saved [meta] and [walk] (SaveParameterSet). A recorded hash still
// denotes the file as it is now when it is the canonical hash, or the legacy hash of the file's
// present text, or the legacy hash of a version a shipped file once had (params/legacy_hashes.inc,
// every version in the repository's history up to 2026-12-17) with the same canonical hash.
// Resuming a store migrates its recorded hashes to the canonical ones that way; a hash that
// denotes other content is left as it was, so the resume checks still refuse a changed file.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace params {

enum class HashedKind { kSet = 0, kTask, kCourse, kAgent };
std::string_view HashedKindName(HashedKind kind);  ///< set, task, course, agent

/// What a file is hashed as now: its canonical hash and its legacy one.
struct ContentHashes {
  std::string canonical;
  std::string legacy;
};

/// A legacy hash that a version of a shipped file had, with that version's canonical hash.
struct LegacyHash {
  HashedKind kind;
  std::string_view legacy;
  std::string_view canonical;
  std::string_view file;  ///< path in the repository, for the reader
};

/// Every legacy hash of the shipped files' history (params/legacy_hashes.inc).
std::span<const LegacyHash> ShippedLegacyHashes();

/// `now.canonical` when the recorded hash denotes the content `now` describes (see above);
/// nullopt when it denotes other content (the file changed since it was recorded).
std::optional<std::string> MigratedHash(HashedKind kind, std::string_view recorded,
                                        const ContentHashes& now);

/// The recorded hash migrated when it denotes `now`, else the recorded hash unchanged.
std::string MigratedOrRecorded(HashedKind kind, const std::string& recorded,
                               const ContentHashes& now);

}  // namespace params
