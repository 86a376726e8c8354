#include "core/sqlite.h"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <utility>

#include "core/error.h"

namespace core {
namespace {

// SQL in messages is shortened so one failing bulk statement does not flood the log.
constexpr std::size_t kMaxSqlInMessage = 400;

std::string ShortSql(std::string_view sql) {
  std::string text(sql.substr(0, kMaxSqlInMessage));
  std::replace(text.begin(), text.end(), '\n', ' ');
  if (sql.size() > kMaxSqlInMessage) text += " ...";
  return text;
}

bool IsMemoryPath(const std::string& path) { return path.empty() || path == ":memory:"; }

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Database

Database::Database(const std::string& path, DatabaseOptions options) : path_(path) {
  int flags = options.read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
  if (!options.read_only && options.create) flags |= SQLITE_OPEN_CREATE;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw RuntimeError("cannot open SQLite database {}: {}{}", path, message,
                       options.read_only || !options.create
                           ? " (opened without creating it: check the --db path)"
                           : "");
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, options.busy_timeout_ms);
  Execute("PRAGMA foreign_keys = ON");
  if (options.wal && !options.read_only && !IsMemoryPath(path)) {
    const std::string mode = [&] {
      Statement pragma = Prepare("PRAGMA journal_mode = WAL");
      return pragma.Step() ? Lower(pragma.ColumnText(0)) : std::string();
    }();
    if (mode != "wal") {
      throw RuntimeError(
          "SQLite database {}: could not switch to WAL journal mode (got `{}`); WAL needs a "
          "local file system (not NFS)",
          path, mode);
    }
    // With WAL, NORMAL is durable against application crashes and much faster than FULL.
    Execute("PRAGMA synchronous = NORMAL");
  }
}

Database::Database(Database&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), path_(std::move(other.path_)) {}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    sqlite3_close_v2(db_);
    db_ = std::exchange(other.db_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

Database::~Database() { sqlite3_close_v2(db_); }

void Database::Fail(int code, std::string_view what, std::string_view sql) const {
  const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(code);
  throw RuntimeError("SQLite error in {} ({}): {} [{}, code {}] in `{}`", path_, what, message,
                     sqlite3_errstr(code), code, ShortSql(sql));
}

void Database::Execute(std::string_view sql) {
  const std::string text(sql);
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    const std::string message = error ? error : sqlite3_errstr(rc);
    sqlite3_free(error);
    throw RuntimeError("SQLite error in {} (execute): {} [{}, code {}] in `{}`", path_, message,
                       sqlite3_errstr(rc), rc, ShortSql(sql));
  }
}

Statement Database::Prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  const char* tail = nullptr;
  const int rc = sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &stmt, &tail);
  if (rc != SQLITE_OK) Fail(rc, "prepare", sql);
  if (stmt == nullptr) {
    throw RuntimeError("SQLite error in {} (prepare): no statement in `{}`", path_, ShortSql(sql));
  }
  const std::string_view rest =
      tail ? sql.substr(static_cast<std::size_t>(tail - sql.data())) : std::string_view();
  if (rest.find_first_not_of(" \t\r\n;") != std::string_view::npos) {
    sqlite3_finalize(stmt);
    throw RuntimeError(
        "SQLite error in {} (prepare): more than one statement in `{}`; use Execute for scripts",
        path_, ShortSql(sql));
  }
  return Statement(*this, stmt, std::string(sql));
}

std::int64_t Database::LastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }

std::int64_t Database::Changes() const { return sqlite3_changes64(db_); }

int Database::UserVersion() {
  return static_cast<int>(QueryInt64("PRAGMA user_version").value_or(0));
}

void Database::SetUserVersion(int version) {
  HOLOWALK_CHECK(version >= 0, "schema version {} is negative", version);
  Execute(fmt::format("PRAGMA user_version = {}", version));
}

std::string Database::JournalMode() {
  Statement pragma = Prepare("PRAGMA journal_mode");
  return pragma.Step() ? Lower(pragma.ColumnText(0)) : std::string();
}

bool Database::InAutocommit() const { return sqlite3_get_autocommit(db_) != 0; }

// ---------------------------------------------------------------------------------------------
// Statement

Statement::Statement(Database& db, sqlite3_stmt* stmt, std::string sql)
    : db_(&db), stmt_(stmt), sql_(std::move(sql)) {}

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)), sql_(std::move(other.sql_)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    db_ = other.db_;
    stmt_ = std::exchange(other.stmt_, nullptr);
    sql_ = std::move(other.sql_);
  }
  return *this;
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

void Statement::Fail(int code, std::string_view what) const { db_->Fail(code, what, sql_); }

Statement& Statement::Bind(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) Fail(rc, fmt::format("bind integer to parameter {}", index));
  return *this;
}

Statement& Statement::Bind(int index, double value) {
  const int rc = sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) Fail(rc, fmt::format("bind real to parameter {}", index));
  return *this;
}

Statement& Statement::Bind(int index, std::string_view text) {
  // A null data pointer would bind NULL; an empty string must stay an empty TEXT.
  const char* data = text.data() ? text.data() : "";
  const int rc =
      sqlite3_bind_text64(stmt_, index, data, text.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
  if (rc != SQLITE_OK) Fail(rc, fmt::format("bind text to parameter {}", index));
  return *this;
}

Statement& Statement::Bind(int index, const Blob& blob) {
  const int rc = blob.bytes.empty() ? sqlite3_bind_zeroblob(stmt_, index, 0)
                                    : sqlite3_bind_blob64(stmt_, index, blob.bytes.data(),
                                                          blob.bytes.size(), SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) Fail(rc, fmt::format("bind blob to parameter {}", index));
  return *this;
}

Statement& Statement::Bind(int index, std::nullptr_t) {
  const int rc = sqlite3_bind_null(stmt_, index);
  if (rc != SQLITE_OK) Fail(rc, fmt::format("bind null to parameter {}", index));
  return *this;
}

int Statement::ParameterIndex(std::string_view name) const {
  const int index = sqlite3_bind_parameter_index(stmt_, std::string(name).c_str());
  if (index == 0) {
    throw RuntimeError("SQLite error in {}: no parameter `{}` in `{}`", db_->path(), name,
                       ShortSql(sql_));
  }
  return index;
}

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  Fail(rc, "step");
}

void Statement::Run() {
  while (Step()) {
  }
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

int Statement::ColumnCount() const { return sqlite3_column_count(stmt_); }

void Statement::CheckColumn(int column) const {
  if (column < 0 || column >= ColumnCount()) {
    throw RuntimeError("SQLite error in {}: column {} out of range (the result has {}) in `{}`",
                       db_->path(), column, ColumnCount(), ShortSql(sql_));
  }
}

std::string Statement::ColumnName(int column) const {
  CheckColumn(column);
  return sqlite3_column_name(stmt_, column);
}

ColumnType Statement::Type(int column) const {
  CheckColumn(column);
  switch (sqlite3_column_type(stmt_, column)) {
    case SQLITE_INTEGER:
      return ColumnType::kInteger;
    case SQLITE_FLOAT:
      return ColumnType::kFloat;
    case SQLITE_TEXT:
      return ColumnType::kText;
    case SQLITE_BLOB:
      return ColumnType::kBlob;
    default:
      return ColumnType::kNull;
  }
}

std::int64_t Statement::ColumnInt64(int column) const {
  CheckColumn(column);
  return sqlite3_column_int64(stmt_, column);
}

double Statement::ColumnDouble(int column) const {
  CheckColumn(column);
  return sqlite3_column_double(stmt_, column);
}

std::string Statement::ColumnText(int column) const {
  CheckColumn(column);
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  const int size = sqlite3_column_bytes(stmt_, column);
  return text ? std::string(text, static_cast<std::size_t>(size)) : std::string();
}

Blob Statement::ColumnBlob(int column) const {
  CheckColumn(column);
  const auto* data = static_cast<const std::byte*>(sqlite3_column_blob(stmt_, column));
  const int size = sqlite3_column_bytes(stmt_, column);
  Blob blob;
  if (data) blob.bytes.assign(data, data + size);
  return blob;
}

template <>
std::optional<std::int64_t> Statement::ColumnOptional<std::int64_t>(int column) const {
  if (IsNull(column)) return std::nullopt;
  return ColumnInt64(column);
}

template <>
std::optional<std::uint64_t> Statement::ColumnOptional<std::uint64_t>(int column) const {
  if (IsNull(column)) return std::nullopt;
  return ColumnUint64(column);
}

template <>
std::optional<int> Statement::ColumnOptional<int>(int column) const {
  if (IsNull(column)) return std::nullopt;
  return static_cast<int>(ColumnInt64(column));
}

template <>
std::optional<double> Statement::ColumnOptional<double>(int column) const {
  if (IsNull(column)) return std::nullopt;
  return ColumnDouble(column);
}

template <>
std::optional<std::string> Statement::ColumnOptional<std::string>(int column) const {
  if (IsNull(column)) return std::nullopt;
  return ColumnText(column);
}

template <>
std::optional<Blob> Statement::ColumnOptional<Blob>(int column) const {
  if (IsNull(column)) return std::nullopt;
  return ColumnBlob(column);
}

// ---------------------------------------------------------------------------------------------
// Transaction

Transaction::Transaction(Database& db) : db_(db) {
  HOLOWALK_CHECK(db.InAutocommit(), "nested transaction on {}", db.path());
  db_.Execute("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  // Some errors (disk full, I/O) end the transaction inside SQLite already.
  if (open_ && !db_.InAutocommit())
    sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::Commit() {
  HOLOWALK_CHECK(open_, "commit of a finished transaction on {}", db_.path());
  db_.Execute("COMMIT");
  open_ = false;
}

void Transaction::Rollback() {
  HOLOWALK_CHECK(open_, "rollback of a finished transaction on {}", db_.path());
  open_ = false;
  if (!db_.InAutocommit()) db_.Execute("ROLLBACK");
}

// ---------------------------------------------------------------------------------------------
// Migrations

int Migrate(Database& db, std::span<const Migration> migrations) {
  for (std::size_t i = 0; i < migrations.size(); ++i) {
    HOLOWALK_CHECK(migrations[i].version == static_cast<int>(i) + 1,
                   "migration {} has version {}; versions must run 1, 2, 3, ...", i,
                   migrations[i].version);
  }
  const int before = db.UserVersion();
  const int newest = static_cast<int>(migrations.size());
  if (before > newest) {
    throw RuntimeError(
        "SQLite database {} has schema version {}, newer than this holowalk knows ({}); use the "
        "holowalk that wrote it or a newer one",
        db.path(), before, newest);
  }
  for (const Migration& m : migrations) {
    if (m.version <= before) continue;
    Transaction tx(db);
    try {
      db.Execute(m.sql);
    } catch (const Error& e) {
      throw RuntimeError("migrating {} to schema version {} failed: {}", db.path(), m.version,
                         e.what());
    }
    db.SetUserVersion(m.version);
    tx.Commit();
  }
  return before;
}

}  // namespace core
