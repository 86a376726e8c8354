#pragma once
// The content-hash migration of a learning store (params/content_hash.h): a store written
// before 2026-12-17 recorded legacy hashes of its task, course, start set and fixed sets; this
// rewrites each one that denotes the same content as today's file with its canonical hash, so
// the run resumes. A hash that denotes other content stays, and the resume check names it.

#include <optional>
#include <string>
#include <vector>

#include "core/sqlite.h"
#include "params/parameter_set.h"
#include "params/task.h"

namespace params {

/// Migrates the recorded hashes of the run in `db` (none: nothing to do) against `task` and
/// `start` and the fixed sets the store names; returns one line per hash it rewrote.
std::vector<std::string> MigrateLearnHashes(core::Database& db, const Task& task,
                                            const ParameterSet& start);

/// The task hash a learning store's recorded task denotes: the canonical hash of its stored
/// text when `recorded` is that text's legacy hash and the text still parses; else nullopt.
std::optional<std::string> CanonicalHashOfStoredTask(const std::string& recorded,
                                                     const std::string& task_text,
                                                     const std::string& task_origin);

}  // namespace params
