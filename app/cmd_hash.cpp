// holowalk hash FILE...: the content hashes a store records for parameter sets, tasks, courses
// and agents (params/content_hash.h): one line per file, `KIND CANONICAL LEGACY PATH`, the
// canonical hash (what stores record from 2026-12-17 on) and the legacy one (before). A file is
// read as what its tables say it is: [walk] a set, [task] a task, [course] a course, [agent] an
// agent. A file that does not load is a usage error naming it.

#include <fmt/format.h>

#include <string>
#include <vector>

#include "app/commands.h"
#include "core/error.h"
#include "core/fields.h"
#include "params/agent_def.h"
#include "params/content_hash.h"
#include "params/parameter_set.h"
#include "params/task.h"
#include "params/course_file.h"

namespace app {
namespace {

std::string HashLine(const std::string& path) {
  const auto line = [&](params::HashedKind kind, const std::string& canonical,
                        const std::string& legacy) {
    return fmt::format("{} {} {} {}", params::HashedKindName(kind), canonical, legacy, path);
  };
  core::Document doc;
  try {
    doc = core::Document::LoadToml(path);
  } catch (const core::Error&) {
    // A course's [[segment]] array of tables is beyond the flat documents; its loader says why
    // a file that is not a course fails.
    const auto course = params::LoadCourseFile(path);
    return line(params::HashedKind::kCourse, course.content_hash, course.text_hash);
  }
  if (!doc.KeysUnder("walk").empty()) {
    const auto set = params::LoadParameterSetFile(path);
    return line(params::HashedKind::kSet, set.content_hash, set.legacy_hash);
  }
  if (!doc.KeysUnder("task").empty()) {
    const auto task = params::LoadTaskFile(path);
    return line(params::HashedKind::kTask, task.content_hash, task.text_hash);
  }
  if (!doc.KeysUnder("agent").empty()) {
    const auto agent = params::LoadAgentDefinitionFile(path);
    return line(params::HashedKind::kAgent, agent.agent_hash, agent.legacy_hash);
  }
  throw core::UsageError(
      "`{}` is neither a parameter set ([walk]), a task ([task]), an agent ([agent]) nor a course "
      "([course])",
      path);
}

void AddHash(CLI::App& root) {
  static std::vector<std::string> files;
  auto* cmd = root.add_subcommand(
      "hash", "Content hashes of set, task, course and agent files (what stores record)");
  cmd->add_option("files", files, "Files to hash")->required();
  cmd->callback([] {
    for (const auto& f : files) fmt::print("{}\n", HashLine(f));
  });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/70, AddHash);

}  // namespace app
