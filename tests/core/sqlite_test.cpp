#include "core/sqlite.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace {

using test_support::TempDir;

using namespace std::string_literals;
// Text with a tab, quotes and an embedded NUL byte.
const std::string kTricky = "tab\there \"quoted\" and \0 nul"s;

const core::Migration kMigrations[] = {
    {1, "CREATE TABLE game (id INTEGER PRIMARY KEY, seed INTEGER NOT NULL, status TEXT);"},
    {2,
     "ALTER TABLE game ADD COLUMN goal_difference REAL;"
     "CREATE INDEX game_status ON game (status);"},
};

}  // namespace

TEST_CASE("values of every type survive a round trip through a file", "[sqlite]") {
  TempDir dir("sqlite");
  const std::string path = dir.File("round.db");
  const core::Blob blob{{std::byte{0}, std::byte{1}, std::byte{0xff}}};
  const std::uint64_t big_seed = 0xfedcba9876543210ULL;  // above INT64_MAX
  {
    core::Database db(path);
    db.Execute("CREATE TABLE t (i INTEGER, r REAL, s TEXT, b BLOB, n INTEGER, u INTEGER)");
    db.Run("INSERT INTO t VALUES (?, ?, ?, ?, ?, ?)", std::int64_t{-1234567890123}, 0.1, kTricky,
           blob, nullptr, big_seed);
    CHECK(db.LastInsertRowId() == 1);
    CHECK(db.Changes() == 1);
    db.Run("INSERT INTO t (i, s, b) VALUES (?, ?, ?)", 7, "", core::Blob{});
  }
  core::Database db(path, core::DatabaseOptions{.read_only = true});
  auto q = db.Prepare("SELECT i, r, s, b, n, u FROM t ORDER BY rowid");
  REQUIRE(q.Step());
  CHECK(q.ColumnInt64(0) == -1234567890123);
  CHECK(q.ColumnDouble(1) == 0.1);  // exact: REAL stores the IEEE double
  CHECK(q.ColumnText(2) == kTricky);
  CHECK(q.ColumnBlob(3) == blob);
  CHECK(q.IsNull(4));
  CHECK_FALSE(q.ColumnOptional<std::int64_t>(4).has_value());
  CHECK(q.ColumnUint64(5) == big_seed);
  CHECK(q.Type(0) == core::ColumnType::kInteger);
  CHECK(q.Type(1) == core::ColumnType::kFloat);
  CHECK(q.Type(2) == core::ColumnType::kText);
  CHECK(q.Type(3) == core::ColumnType::kBlob);
  CHECK(q.ColumnName(5) == "u");
  REQUIRE(q.Step());
  CHECK(q.ColumnOptional<int>(0) == 7);
  CHECK(q.Type(2) == core::ColumnType::kText);  // an empty string is not NULL
  CHECK(q.ColumnText(2).empty());
  CHECK(q.Type(3) == core::ColumnType::kBlob);  // nor is an empty blob
  CHECK(q.ColumnBlob(3).bytes.empty());
  CHECK_FALSE(q.Step());
}

TEST_CASE("named parameters, optional values and reuse of a statement", "[sqlite]") {
  core::Database db(":memory:");
  db.Execute("CREATE TABLE t (k TEXT, v REAL)");
  auto insert = db.Prepare("INSERT INTO t VALUES (:k, :v)");
  const int k = insert.ParameterIndex(":k");
  const int v = insert.ParameterIndex(":v");
  for (int i = 0; i < 3; ++i) {
    insert.Bind(k, fmt::format("key{}", i));
    insert.Bind(v, i == 1 ? std::optional<double>() : std::optional<double>(i * 0.5));
    insert.Run();
    insert.Reset();
  }
  CHECK(db.QueryInt64("SELECT COUNT(*) FROM t") == 3);
  CHECK(db.QueryInt64("SELECT COUNT(*) FROM t WHERE v IS NULL") == 1);
  CHECK(db.QueryInt64("SELECT COUNT(*) FROM t WHERE k = ?", "key2") == 1);
  CHECK_FALSE(db.QueryInt64("SELECT v FROM t WHERE k = 'key1'").has_value());
  CHECK_THROWS_WITH(insert.ParameterIndex(":missing"), Catch::Contains(":missing"));
}

TEST_CASE("a transaction guard rolls back when an exception leaves its scope", "[sqlite]") {
  TempDir dir("sqlite");
  core::Database db(dir.File("tx.db"));
  db.Execute("CREATE TABLE t (x INTEGER)");
  {
    core::Transaction tx(db);
    db.Run("INSERT INTO t VALUES (?)", 1);
    tx.Commit();
  }
  CHECK_THROWS_AS(
      [&] {
        core::Transaction tx(db);
        db.Run("INSERT INTO t VALUES (?)", 2);
        throw std::runtime_error("worker record did not parse");
      }(),
      std::runtime_error);
  CHECK(db.InAutocommit());
  CHECK(db.QueryInt64("SELECT COUNT(*) FROM t") == 1);
  {
    core::Transaction tx(db);
    db.Run("INSERT INTO t VALUES (?)", 3);
    tx.Rollback();
  }
  CHECK(db.QueryInt64("SELECT COUNT(*) FROM t") == 1);
}

TEST_CASE("file databases run in WAL mode and memory ones do not pretend to", "[sqlite]") {
  TempDir dir("sqlite");
  const std::string path = dir.File("wal.db");
  core::Database db(path);
  CHECK(db.JournalMode() == "wal");
  // The mode is persistent: a second connection (a report reading while the campaign writes)
  // sees it and reads committed rows while the writer holds an open transaction.
  db.Execute("CREATE TABLE t (x INTEGER); INSERT INTO t VALUES (1);");
  core::Transaction tx(db);
  db.Run("INSERT INTO t VALUES (2)");
  core::Database reader(path, core::DatabaseOptions{.read_only = true});
  CHECK(reader.JournalMode() == "wal");
  CHECK(reader.QueryInt64("SELECT COUNT(*) FROM t") == 1);
  tx.Commit();
  CHECK(reader.QueryInt64("SELECT COUNT(*) FROM t") == 2);
  CHECK(core::Database(":memory:").JournalMode() == "memory");
}

TEST_CASE("migrations bring a schema up to date once and keep user_version", "[sqlite]") {
  TempDir dir("sqlite");
  const std::string path = dir.File("migrate.db");
  {
    core::Database db(path);
    CHECK(db.UserVersion() == 0);
    // A database made by an older build: only the first migration.
    CHECK(core::Migrate(db, std::span(kMigrations, 1)) == 0);
    CHECK(db.UserVersion() == 1);
    db.Run("INSERT INTO game (seed, status) VALUES (?, ?)", 42, "ok");
  }
  core::Database db(path);
  CHECK(core::Migrate(db, kMigrations) == 1);
  CHECK(db.UserVersion() == 2);
  db.Run("UPDATE game SET goal_difference = ? WHERE seed = ?", 1.5, 42);
  auto q = db.Prepare("SELECT seed, status, goal_difference FROM game");
  REQUIRE(q.Step());
  CHECK(q.ColumnInt64(0) == 42);
  CHECK(q.ColumnDouble(2) == 1.5);
  // Running again changes nothing.
  CHECK(core::Migrate(db, kMigrations) == 2);
  CHECK(db.UserVersion() == 2);
}

TEST_CASE("a failing migration leaves the previous version intact", "[sqlite]") {
  core::Database db(":memory:");
  const core::Migration broken[] = {
      kMigrations[0],
      {2, "ALTER TABLE game ADD COLUMN extra REAL; CREATE TABLE game (x);"},  // second part fails
  };
  CHECK_THROWS_WITH(core::Migrate(db, broken), Catch::Contains("schema version 2"));
  CHECK(db.UserVersion() == 1);
  // The first half of the failed step was rolled back with it.
  CHECK_THROWS(db.Execute("SELECT extra FROM game"));
}

TEST_CASE("a store newer than the build is refused", "[sqlite]") {
  core::Database db(":memory:");
  db.SetUserVersion(7);
  CHECK_THROWS_WITH(core::Migrate(db, kMigrations),
                    Catch::Contains("schema version 7") && Catch::Contains("newer"));
}

TEST_CASE("errors name the database file and the SQL that failed", "[sqlite]") {
  TempDir dir("sqlite");
  const std::string path = dir.File("errors.db");
  core::Database db(path);
  try {
    db.Prepare("SELEKT 1");
    FAIL("no error");
  } catch (const core::Error& e) {
    CHECK(e.kind() == core::ErrorKind::kRuntime);
    CHECK_THAT(e.what(), Catch::Contains(path) && Catch::Contains("SELEKT 1"));
  }
  db.Execute("CREATE TABLE t (x INTEGER NOT NULL UNIQUE)");
  db.Run("INSERT INTO t VALUES (1)");
  CHECK_THROWS_WITH(db.Run("INSERT INTO t VALUES (?)", 1),
                    Catch::Contains(path) && Catch::Contains("INSERT INTO t VALUES (?)") &&
                        Catch::Contains("UNIQUE"));
  CHECK_THROWS_WITH(db.Prepare("SELECT 1; SELECT 2"), Catch::Contains("more than one statement"));
  CHECK_THROWS_WITH(
      core::Database(dir.File("missing.db"), core::DatabaseOptions{.read_only = true}),
      Catch::Contains("missing.db"));
}
