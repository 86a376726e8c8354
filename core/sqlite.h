#pragma once
// A thin RAII wrapper over SQLite 3: a database handle, prepared statements with typed binding
// and reading, transactions as a guard, WAL mode, a busy timeout, and schema versions kept in
// PRAGMA user_version with ordered migrations. Every failure throws core::Error (kRuntime) naming
// the database file, SQLite's message and the SQL that failed.
//
// One writer per database: the process running the campaign. Workers never open it.
//
//   core::Database db("holowalk.db");
//   core::Migrate(db, kMigrations);                  // creates or upgrades the schema
//   core::Transaction tx(db);
//   db.Run("INSERT INTO game (seed, status) VALUES (?, ?)", seed, "ok");
//   tx.Commit();                                     // without it, the guard rolls back
//   auto q = db.Prepare("SELECT seed, status FROM game WHERE id = ?");
//   q.Bind(1, id);
//   while (q.Step()) Use(q.ColumnInt64(0), q.ColumnText(1));

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace core {

struct DatabaseOptions {
  bool read_only = false;       ///< open for reading only (reports); never creates the file
  bool create = true;           ///< create the file if it does not exist (ignored if read_only)
  bool wal = true;              ///< switch to WAL journal mode (file databases only)
  int busy_timeout_ms = 10000;  ///< how long to wait for a lock held by another connection
};

/// A binary value (stored as a BLOB).
struct Blob {
  std::vector<std::byte> bytes;
  bool operator==(const Blob&) const = default;
};

/// Column storage classes as SQLite reports them.
enum class ColumnType { kInteger, kFloat, kText, kBlob, kNull };

class Database;

/// A prepared statement. Bind indices start at 1 (as in SQL's `?1`); column indices at 0.
class Statement {
 public:
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  Statement& Bind(int index, std::int64_t value);
  Statement& Bind(int index, double value);
  Statement& Bind(int index, std::string_view text);
  Statement& Bind(int index, const char* text) { return Bind(index, std::string_view(text)); }
  Statement& Bind(int index, const std::string& text) {
    return Bind(index, std::string_view(text));
  }
  Statement& Bind(int index, const Blob& blob);
  Statement& Bind(int index, std::nullptr_t);
  /// Any other integer type; uint64_t values above INT64_MAX are stored by their bit pattern
  /// (read back exactly with ColumnUint64; SQL sees them as negative).
  template <std::integral T>
  Statement& Bind(int index, T value) {
    return Bind(index, static_cast<std::int64_t>(value));
  }
  /// An empty optional binds NULL.
  template <typename T>
  Statement& Bind(int index, const std::optional<T>& value) {
    return value ? Bind(index, *value) : Bind(index, nullptr);
  }
  /// Binds the arguments to ?1, ?2, ... in order.
  template <typename... Args>
  Statement& BindAll(const Args&... args) {
    int index = 0;
    (Bind(++index, args), ...);
    return *this;
  }
  /// Index of a named parameter (":seed", "@seed", "$seed"); throws if the statement lacks it.
  int ParameterIndex(std::string_view name) const;

  /// Runs one step: true if a row is ready to read, false when the statement is done.
  bool Step();
  /// Steps to completion, ignoring any rows (INSERT, UPDATE, DDL).
  void Run();
  /// Resets the statement to run again and clears its bindings.
  void Reset();

  int ColumnCount() const;
  std::string ColumnName(int column) const;
  ColumnType Type(int column) const;
  bool IsNull(int column) const { return Type(column) == ColumnType::kNull; }
  std::int64_t ColumnInt64(int column) const;
  std::uint64_t ColumnUint64(int column) const {
    return static_cast<std::uint64_t>(ColumnInt64(column));
  }
  double ColumnDouble(int column) const;
  std::string ColumnText(int column) const;
  Blob ColumnBlob(int column) const;
  /// Empty optional for NULL, else the value (T: int64_t, uint64_t, int, double, std::string,
  /// Blob).
  template <typename T>
  std::optional<T> ColumnOptional(int column) const;

  const std::string& sql() const { return sql_; }

 private:
  friend class Database;
  Statement(Database& db, sqlite3_stmt* stmt, std::string sql);
  void CheckColumn(int column) const;
  [[noreturn]] void Fail(int code, std::string_view what) const;

  Database* db_;
  sqlite3_stmt* stmt_;
  std::string sql_;
};

class Database {
 public:
  /// Opens (and by default creates) the file at `path`; ":memory:" opens a private in-memory
  /// database. Enables foreign keys, the busy timeout and (for files) WAL mode.
  explicit Database(const std::string& path, DatabaseOptions options = {});
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  ~Database();

  /// Runs one or more SQL statements with no parameters and no results (schema, PRAGMAs).
  void Execute(std::string_view sql);
  Statement Prepare(std::string_view sql);
  /// Prepares, binds the arguments to ?1, ?2, ... and steps to completion.
  template <typename... Args>
  void Run(std::string_view sql, const Args&... args) {
    Statement statement = Prepare(sql);
    statement.BindAll(args...);
    statement.Run();
  }
  /// The first column of the first row as an integer (e.g. COUNT(*)); empty if no row or NULL.
  template <typename... Args>
  std::optional<std::int64_t> QueryInt64(std::string_view sql, const Args&... args) {
    Statement statement = Prepare(sql);
    statement.BindAll(args...);
    if (!statement.Step() || statement.IsNull(0)) return std::nullopt;
    return statement.ColumnInt64(0);
  }

  std::int64_t LastInsertRowId() const;
  /// Rows changed by the last INSERT, UPDATE or DELETE.
  std::int64_t Changes() const;
  /// PRAGMA user_version: the schema version (0 for a new database).
  int UserVersion();
  void SetUserVersion(int version);
  /// PRAGMA journal_mode, lower case ("wal", "delete", "memory").
  std::string JournalMode();
  /// True outside any transaction.
  bool InAutocommit() const;

  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_; }

  /// Throws the wrapper's error for SQLite result `code` while running `sql`.
  [[noreturn]] void Fail(int code, std::string_view what, std::string_view sql) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

/// A transaction guard: BEGIN IMMEDIATE (takes the write lock at once) on construction; Commit()
/// ends it; destruction without Commit() (an exception, an early return) rolls it back.
/// Transactions do not nest.
class Transaction {
 public:
  explicit Transaction(Database& db);
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();

  void Commit();
  void Rollback();

 private:
  Database& db_;
  bool open_ = true;
};

/// One step of a schema: applying it takes the database from version - 1 to `version`.
struct Migration {
  int version;
  std::string_view sql;
};

/// Brings the schema to the newest version in `migrations` (versions 1, 2, 3, ... in order).
/// Each pending step runs in its own transaction that also sets user_version. Throws if the
/// database is newer than the newest migration (a store written by a later holowalk).
/// Returns the version before migrating.
int Migrate(Database& db, std::span<const Migration> migrations);

// Explicit specialisations of ColumnOptional live in sqlite.cpp.
template <>
std::optional<std::int64_t> Statement::ColumnOptional<std::int64_t>(int column) const;
template <>
std::optional<std::uint64_t> Statement::ColumnOptional<std::uint64_t>(int column) const;
template <>
std::optional<int> Statement::ColumnOptional<int>(int column) const;
template <>
std::optional<double> Statement::ColumnOptional<double>(int column) const;
template <>
std::optional<std::string> Statement::ColumnOptional<std::string>(int column) const;
template <>
std::optional<Blob> Statement::ColumnOptional<Blob>(int column) const;

}  // namespace core
