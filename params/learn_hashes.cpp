#include "params/learn_hashes.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/hash.h"
#include "params/content_hash.h"

namespace params {

namespace {

struct Rewrite {
  std::string what, from, to;
};

// A hash that needs rewriting: its migration differs from what was recorded.
void Consider(std::vector<Rewrite>& out, std::string what, const std::string& recorded,
              const std::optional<std::string>& migrated) {
  if (migrated && *migrated != recorded) out.push_back({std::move(what), recorded, *migrated});
}

std::optional<std::string> MigratedSet(HashedKind kind, const std::string& recorded,
                                       const ParameterSet& set) {
  return MigratedHash(kind, recorded, {set.content_hash, set.legacy_hash});
}

}  // namespace

std::optional<std::string> CanonicalHashOfStoredTask(const std::string& recorded,
                                                     const std::string& task_text,
                                                     const std::string& task_origin) {
  if (core::ContentHash(task_text) != recorded) return std::nullopt;
  try {
    return ParseTask(task_text, task_origin).content_hash;
  } catch (const core::Error&) {
    return std::nullopt;  // the stored text no longer parses: leave the hash to the resume check
  }
}

std::vector<std::string> MigrateLearnHashes(core::Database& db, const Task& task,
                                            const ParameterSet& start) {
  auto run = db.Prepare(
      "SELECT task_hash, task_text, task_origin, COALESCE(course_hash, ''), start_hash FROM "
      "learn_run WHERE id = 1");
  if (!run.Step()) return {};
  std::vector<Rewrite> task_rewrites, start_rewrites, course_rewrites;
  const std::string task_hash = run.ColumnText(0);
  auto task_migrated = CanonicalHashOfStoredTask(task_hash, run.ColumnText(1), run.ColumnText(2));
  if (!task_migrated)
    task_migrated = MigratedHash(HashedKind::kTask, task_hash, {task.content_hash, task.text_hash});
  Consider(task_rewrites, "task", task_hash, task_migrated);
  if (task.course && !run.ColumnText(3).empty()) {
    Consider(course_rewrites, "course", run.ColumnText(3),
             MigratedHash(HashedKind::kCourse, run.ColumnText(3),
                          {task.course->content_hash, task.course->text_hash}));
  }
  Consider(start_rewrites, "start set", run.ColumnText(4),
           MigratedSet(HashedKind::kSet, run.ColumnText(4), start));
  run.Reset();

  std::vector<std::pair<std::string, Rewrite>> fixed_rewrites;  // by role
  {  // the schema is at version 2 or later here: learn_fixed_set exists
    auto q = db.Prepare("SELECT role, set_name, set_hash FROM learn_fixed_set");
    while (q.Step()) {
      std::vector<Rewrite> one;
      try {
        Consider(one, fmt::format("fixed {} set `{}`", q.ColumnText(0), q.ColumnText(1)),
                 q.ColumnText(2),
                 MigratedSet(HashedKind::kSet, q.ColumnText(2), LoadParameterSet(q.ColumnText(1))));
      } catch (const core::Error&) {
        continue;  // the set is gone: the resume check reports it
      }
      for (auto& r : one) fixed_rewrites.emplace_back(q.ColumnText(0), std::move(r));
    }
  }

  std::vector<std::string> lines;
  auto line = [&](const Rewrite& r) {
    lines.push_back(fmt::format("{} hash {} -> {}", r.what, r.from, r.to));
  };
  core::Transaction tx(db);
  for (const auto& r : task_rewrites) {
    db.Run("UPDATE learn_run SET task_hash = ? WHERE id = 1", r.to);
    line(r);
  }
  for (const auto& r : course_rewrites) {
    db.Run("UPDATE learn_run SET course_hash = ? WHERE id = 1", r.to);
    line(r);
  }
  for (const auto& r : start_rewrites) {
    db.Run("UPDATE learn_run SET start_hash = ? WHERE id = 1", r.to);
    line(r);
  }
  for (const auto& [role, r] : fixed_rewrites) {
    db.Run("UPDATE learn_fixed_set SET set_hash = ? WHERE role = ?", r.to, role);
    line(r);
  }
  tx.Commit();
  return lines;
}

}  // namespace params
