// Canonical content hashes (params/content_hash.h): a comment, layout or documentation edit keeps
// the identity of a set, task, course or agent; a value edit changes it; a learning store that
// recorded the legacy (text) hashes resumes after its migration, and still refuses changed
// content.

#include "params/content_hash.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/hash.h"
#include "core/sqlite.h"
#include "params/agent_def.h"
#include "params/learn.h"
#include "params/parameter_set.h"
#include "params/task.h"
#include "params/course_file.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

const fs::path kSource = HOLOWALK_SOURCE_DIR;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// `text` with the first `from` replaced by `to` (which must be there).
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// Comments and blank lines added, every line's spacing around `=` doubled.
std::string Relaid(const std::string& text) {
  std::string out = "# a comment added on top\n\n";
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos && line[0] != '#') line.replace(eq, 3, "  =  ");
    out += line + "\n";
  }
  return out + "\n# and one at the end\n";
}

}  // namespace

TEST_CASE("a set's hash is its walk values: comments, layout and [meta] keep it",
          "[params][hash]") {
  const std::string text = Read(kSource / "params/sets/initial.toml");
  const auto set = params::ParseParameterSet(text, "initial.toml");
  CHECK(set.content_hash.size() == 16);
  CHECK(params::ParseParameterSet(Relaid(text), "x").content_hash == set.content_hash);
  const auto described = params::ParseParameterSet(
      Replaced(text, "description = \"", "description = \"edited: "), "x");
  CHECK(described.content_hash == set.content_hash);
  CHECK(described.legacy_hash != set.legacy_hash);  // the legacy hash read [meta] too
  const auto walked = params::ParseParameterSet(
      Replaced(text, "max_step_x_mm = 50.0", "max_step_x_mm = 50.5"), "x");
  CHECK(walked.content_hash != set.content_hash);
  CHECK(params::WalkHash(set.walk) == set.content_hash);
}

TEST_CASE("a task's hash is its values: comments, layout, description and 7 vs 7.0 keep it",
          "[params][hash]") {
  test_support::TempDir dir("hash_task");
  fs::copy_file(kSource / "tests/params/data/tiny-course.toml", dir.path() / "tiny-course.toml");
  const std::string text = Read(kSource / "tests/params/data/tiny-task.toml");
  auto hash_of = [&](const std::string& t) {
    Write(dir.path() / "task.toml", t);
    return params::LoadTaskFile(dir.path() / "task.toml");
  };
  const auto task = hash_of(text);
  CHECK(task.text_hash == core::ContentHash(text));
  CHECK(hash_of(Relaid(text)).content_hash == task.content_hash);
  CHECK(hash_of(Replaced(text, "description = \"", "description = \"edited ")).content_hash ==
        task.content_hash);
  CHECK(hash_of(Replaced(text, "lo = 10.0", "lo = 10")).content_hash == task.content_hash);
  // The tables in another order: [optimise] first.
  const auto optimise = text.find("[optimise]");
  CHECK(hash_of(text.substr(optimise) + "\n" + text.substr(0, optimise)).content_hash ==
        task.content_hash);
  CHECK(hash_of(Replaced(text, "seed = 7", "seed = 8")).content_hash != task.content_hash);
  CHECK(hash_of(Replaced(text, "lo = 10.0", "lo = 11.0")).content_hash != task.content_hash);
  CHECK(hash_of(Replaced(text, "\"dynamic\"", "\"static\"")).content_hash != task.content_hash);
}

TEST_CASE("a course's hash is its segments: comments, layout and description keep it",
          "[params][hash]") {
  const std::string text = Read(kSource / "params/courses/course-v2.toml");
  const auto course = params::ParseCourse(text, "course-v2.toml");
  CHECK(course.text_hash == core::ContentHash(text));
  CHECK(params::ParseCourse(Relaid(text), "x").content_hash == course.content_hash);
  CHECK(params::ParseCourse(Replaced(text, "description = \"", "description = \"v2: "), "x")
            .content_hash == course.content_hash);
  CHECK(params::ParseCourse(Replaced(text, "duration_s = 7.0", "duration_s = 7.5"), "x")
            .content_hash != course.content_hash);
  CHECK(params::ParseCourse(Replaced(text, "relative = true", "relative = false"), "x")
            .content_hash != course.content_hash);
}

TEST_CASE("an agent's hash is its values and its sets' walks", "[params][hash]") {
  const std::string text = Read(kSource / "params/agents/final.toml");
  auto load = [&](const std::string& t) {
    return params::ParseAgentDefinition(t, "final.toml", kSource / "params/agents");
  };
  const auto agent = load(text);
  CHECK(load(Relaid(text)).agent_hash == agent.agent_hash);
  CHECK(load(Replaced(text, "description = \"", "description = \"x")).agent_hash ==
        agent.agent_hash);
  CHECK(load(Replaced(text, "\"turn-toward\"", "\"holonomic\"")).agent_hash != agent.agent_hash);
  CHECK(load(Replaced(text, "sprint = \"sprint\"", "sprint = \"goToTarget\"")).agent_hash !=
        agent.agent_hash);
}

TEST_CASE("a recorded hash migrates only when it denotes today's content", "[params][hash]") {
  const auto set = params::LoadParameterSet("initial");
  const params::ContentHashes now{set.content_hash, set.legacy_hash};
  using params::HashedKind;
  CHECK(params::MigratedHash(HashedKind::kSet, set.content_hash, now) == set.content_hash);
  CHECK(params::MigratedHash(HashedKind::kSet, set.legacy_hash, now) == set.content_hash);
  CHECK_FALSE(params::MigratedHash(HashedKind::kSet, "0123456789abcdef", now));
  CHECK(params::MigratedOrRecorded(HashedKind::kSet, "0123456789abcdef", now) ==
        "0123456789abcdef");
  // A legacy hash of a shipped file's past version stands for its canonical hash, of its kind
  // only, and only while the file holds the same values.
  REQUIRE(!params::ShippedLegacyHashes().empty());
  const auto& shipped = params::ShippedLegacyHashes().front();
  const params::ContentHashes same{std::string(shipped.canonical), "ffffffffffffffff"};
  CHECK(params::MigratedHash(shipped.kind, shipped.legacy, same) == shipped.canonical);
  CHECK_FALSE(params::MigratedHash(shipped.kind, shipped.legacy, now));
  const auto other = shipped.kind == HashedKind::kSet ? HashedKind::kTask : HashedKind::kSet;
  CHECK_FALSE(params::MigratedHash(other, shipped.legacy, same));
}

TEST_CASE("every shipped file's present legacy hash is in the table with its canonical hash",
          "[params][hash]") {
  // The table holds each version of the shipped files up to 2026-12-17, so a store that
  // recorded any of them resumes after the files' comment edits of that day.
  for (const char* folder : {"sets", "tasks", "agents"}) {
    for (const auto& entry : fs::directory_iterator(kSource / "params" / folder)) {
      if (entry.path().extension() != ".toml") continue;
      CAPTURE(entry.path().string());
      params::ContentHashes now;
      if (std::string(folder) == "sets") {
        const auto s = params::LoadParameterSetFile(entry.path());
        now = {s.content_hash, s.legacy_hash};
      } else if (std::string(folder) == "tasks") {
        const auto t = params::LoadTaskFile(entry.path());
        now = {t.content_hash, t.text_hash};
      } else {
        const auto a = params::LoadAgentDefinitionFile(entry.path());
        now = {a.agent_hash, a.legacy_hash};
      }
      bool canonical_known = false;
      for (const auto& shipped : params::ShippedLegacyHashes())
        canonical_known |= shipped.canonical == now.canonical;
      CHECK(canonical_known);
    }
  }
}

TEST_CASE("a learning store with legacy hashes resumes after migration and refuses changes",
          "[params][hash][learn]") {
  test_support::TempDir dir("hash_learn");
  fs::copy_file(kSource / "tests/params/data/tiny-course.toml", dir.path() / "tiny-course.toml");
  const fs::path sprint = dir.path() / "fixed-sprint.toml";
  fs::copy_file(kSource / "params/sets/initial.toml", sprint);
  const fs::path task_file = dir.path() / "task.toml";
  Write(task_file, Read(kSource / "tests/params/data/tiny-task.toml") + "\n[fixed]\nsprint = \"" +
                       sprint.string() + "\"\n");
  params::LearnConfig config;
  config.task = task_file.string();
  config.generations = 1;
  config.db_path = (dir.path() / "x.db").string();
  config.worker_argv = {"/bin/false"};  // every candidate scores as falling: fast and exact
  config.max_attempts = 1;
  config.jobs = 2;
  std::ostringstream log;
  params::RunLearn(config, log);

  // Make it a store of before 2026-12-17: every hash the legacy one.
  const auto task = params::LoadTaskFile(task_file);
  const auto start = params::LoadParameterSet(task.start_set);
  const auto fixed = params::LoadParameterSetFile(sprint);
  {
    core::Database db(config.db_path);
    db.Run("UPDATE learn_run SET task_hash = ?, course_hash = ?, start_hash = ?", task.text_hash,
           task.course->text_hash, start.legacy_hash);
    db.Run("UPDATE learn_fixed_set SET set_hash = ?", fixed.legacy_hash);
  }
  // A comment edit of the task (its recorded text still says what the run was) and a resume.
  Write(task_file, "# edited after the run started\n" + Read(task_file));
  config.generations = 2;
  REQUIRE_NOTHROW(params::RunLearn(config, log));
  CHECK(log.str().find("migrated the recorded task hash " + task.text_hash) != std::string::npos);
  CHECK(log.str().find("fixed sprint set") != std::string::npos);
  {
    core::DatabaseOptions options;
    options.read_only = true;
    core::Database db(config.db_path, options);
    auto q = db.Prepare("SELECT task_hash, course_hash, start_hash FROM learn_run");
    REQUIRE(q.Step());
    CHECK(q.ColumnText(0) == task.content_hash);
    CHECK(q.ColumnText(1) == task.course->content_hash);
    CHECK(q.ColumnText(2) == start.content_hash);
    auto f = db.Prepare("SELECT set_hash FROM learn_fixed_set");
    REQUIRE(f.Step());
    CHECK(f.ColumnText(0) == fixed.content_hash);
    auto g = db.Prepare("SELECT count(*) FROM learn_generation");
    REQUIRE(g.Step());
    CHECK(g.ColumnInt64(0) == 2);
  }
  // Migrated, the store resumes across comment edits of the course and the fixed set ...
  Write(dir.path() / "tiny-course.toml", "# a note\n" + Read(dir.path() / "tiny-course.toml"));
  Write(sprint, Replaced(Read(sprint), "description = \"", "description = \"a copy: "));
  config.generations = 3;
  REQUIRE_NOTHROW(params::RunLearn(config, log));
  // ... and refuses a value edit of either.
  Write(sprint, Replaced(Read(sprint), "max_step_x_mm = 50", "max_step_x_mm = 51"));
  config.generations = 4;
  CHECK_THROWS_WITH(params::RunLearn(config, log), Catch::Contains("fixed sprint set"));
}
