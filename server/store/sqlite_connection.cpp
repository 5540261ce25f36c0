#include "store/sqlite_connection.h"

#include <sqlite3.h>

#include <cerrno>
#include <utility>

namespace affmap::store::internal {

Status SqliteError(sqlite3* db, int rc, std::string_view what) {
  const std::string detail =
      std::string(what) + ": " + (db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
  const int primary = rc & 0xff;
  const bool enospc =
      primary == SQLITE_IOERR && db != nullptr && sqlite3_system_errno(db) == ENOSPC;
  if (primary == SQLITE_FULL || enospc) return Status(ErrorCode::kNoSpace, "disk full: " + detail);
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED) {
    return Status(ErrorCode::kUnavailable, "database busy: " + detail);
  }
  if (primary == SQLITE_CONSTRAINT) return Status(ErrorCode::kInvalidValue, detail);
  return Status(ErrorCode::kIo, "sqlite: " + detail);
}

Statement::Statement(sqlite3* db, sqlite3_stmt* stmt, bool* in_use)
    : db_(db), stmt_(stmt), in_use_(in_use) {}

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_),
      stmt_(std::exchange(other.stmt_, nullptr)),
      in_use_(std::exchange(other.in_use_, nullptr)),
      bind_status_(std::move(other.bind_status_)) {}

Statement::~Statement() {
  if (stmt_ == nullptr) return;
  if (in_use_ == nullptr) {
    sqlite3_finalize(stmt_);
    return;
  }
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
  *in_use_ = false;
}

void Statement::Check(int rc, int i) {
  if (rc != SQLITE_OK && bind_status_.ok()) {
    bind_status_ = SqliteError(db_, rc, "binding parameter " + std::to_string(i));
  }
}

Statement& Statement::Bind(int i, int64_t value) {
  Check(sqlite3_bind_int64(stmt_, i, value), i);
  return *this;
}

Statement& Statement::Bind(int i, double value) {
  Check(sqlite3_bind_double(stmt_, i, value), i);
  return *this;
}

Statement& Statement::BindText(int i, std::string_view value) {
  Check(sqlite3_bind_text64(stmt_, i, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
        i);
  return *this;
}

namespace {
/// A blob's bytes for SQLite: a zero-length blob must not bind as NULL, so never a null pointer.
const void* BlobData(const void* data, size_t size) {
  static const uint8_t kEmpty = 0;
  return size == 0 ? &kEmpty : data;
}
}  // namespace

Statement& Statement::BindBlob(int i, std::span<const uint8_t> bytes) {
  Check(sqlite3_bind_blob64(stmt_, i, BlobData(bytes.data(), bytes.size()), bytes.size(),
                            SQLITE_TRANSIENT),
        i);
  return *this;
}

Statement& Statement::BindBlobUncopied(int i, std::string_view bytes) {
  Check(sqlite3_bind_blob64(stmt_, i, BlobData(bytes.data(), bytes.size()), bytes.size(),
                            SQLITE_STATIC),
        i);
  return *this;
}

Statement& Statement::BindBlob(int i, std::string_view bytes) {
  return BindBlob(
      i, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
}

Statement& Statement::BindNull(int i) {
  Check(sqlite3_bind_null(stmt_, i), i);
  return *this;
}

Result<bool> Statement::Next() {
  if (!bind_status_.ok()) return bind_status_;
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return SqliteError(db_, rc, "executing statement");
}

Status Statement::Run() {
  while (true) {
    Result<bool> row = Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return Status::Ok();
  }
}

int64_t Statement::Int(int col) const { return sqlite3_column_int64(stmt_, col); }

double Statement::Real(int col) const { return sqlite3_column_double(stmt_, col); }

bool Statement::IsNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }

std::string Statement::Text(int col) const {
  const auto* text = sqlite3_column_text(stmt_, col);
  const int size = sqlite3_column_bytes(stmt_, col);
  return text == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(text), size);
}

std::string Statement::Blob(int col) const {
  const void* data = sqlite3_column_blob(stmt_, col);
  const int size = sqlite3_column_bytes(stmt_, col);
  return data == nullptr ? std::string() : std::string(static_cast<const char*>(data), size);
}

Result<std::unique_ptr<Connection>> Connection::Open(const std::string& path, int flags,
                                                     int busy_timeout_ms) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    Status status = SqliteError(db, rc, "opening '" + path + "'");
    sqlite3_close_v2(db);
    return status;
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, busy_timeout_ms);
  return std::unique_ptr<Connection>(new Connection(db));
}

Connection::~Connection() {
  for (auto& [sql, cached] : cache_) sqlite3_finalize(cached.stmt);
  sqlite3_close_v2(db_);
}

Result<Statement> Connection::Prepare(std::string_view sql) {
  auto found = cache_.find(std::string(sql));
  if (found != cache_.end() && !found->second.in_use) {
    found->second.in_use = true;
    return Statement(db_, found->second.stmt, &found->second.in_use);
  }
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v3(db_, sql.data(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &stmt, nullptr);
  if (rc != SQLITE_OK) return Error(rc, "preparing statement");
  if (found != cache_.end()) return Statement(db_, stmt, nullptr);  // the cached one is busy
  CachedStatement& slot = cache_[std::string(sql)];
  slot = {stmt, true};
  return Statement(db_, stmt, &slot.in_use);
}

Status Connection::Exec(const std::string& sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  if (rc == SQLITE_OK) return Status::Ok();
  sqlite3_free(message);
  return Error(rc, "executing '" + sql.substr(0, 60) + "'");
}

Result<int64_t> Connection::QueryInt(std::string_view sql) {
  Result<Statement> stmt = Prepare(sql);
  if (!stmt.ok()) return stmt.status();
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return Status(ErrorCode::kIo, "no result from " + std::string(sql));
  return stmt->Int(0);
}

int64_t Connection::LastInsertId() const { return sqlite3_last_insert_rowid(db_); }

int Connection::Changes() const { return sqlite3_changes(db_); }

bool Connection::InTransaction() const { return sqlite3_get_autocommit(db_) == 0; }

}  // namespace affmap::store::internal
