// A thin RAII layer over sqlite3: one connection with its cache of prepared statements, and
// statement leases that bind, step and read columns. Internal to the store module.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/status.h"

struct sqlite3;
struct sqlite3_stmt;

namespace affmap::store::internal {

/// Maps a failed SQLite call to a Status: SQLITE_FULL (or an I/O error with ENOSPC) is kNoSpace,
/// SQLITE_BUSY/LOCKED kUnavailable, SQLITE_CONSTRAINT kInvalidValue, everything else kIo.
Status SqliteError(sqlite3* db, int rc, std::string_view what);

/// A prepared statement in use by one caller; resets itself (and frees its cache slot) when
/// destroyed. Bind errors are kept and reported by the next Step/Run.
class Statement {
 public:
  Statement(sqlite3* db, sqlite3_stmt* stmt, bool* in_use);
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;
  ~Statement();

  /// Binds 1-based parameter i.
  Statement& Bind(int i, int64_t value);
  Statement& Bind(int i, double value);
  Statement& BindText(int i, std::string_view value);
  Statement& BindBlob(int i, std::span<const uint8_t> bytes);
  Statement& BindBlob(int i, std::string_view bytes);
  /// Binds bytes without copying them: they must outlive the statement's next step (for blobs
  /// of hundreds of megabytes, such as octree snapshots).
  Statement& BindBlobUncopied(int i, std::string_view bytes);
  Statement& BindNull(int i);

  /// Steps once: true when a row is ready, false when done.
  Result<bool> Next();
  /// Steps to completion, expecting no rows.
  Status Run();

  /// Column readers (0-based) for the current row.
  int64_t Int(int col) const;
  double Real(int col) const;
  bool IsNull(int col) const;
  std::string Text(int col) const;
  std::string Blob(int col) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_;
  bool* in_use_;  ///< the cache slot's flag, or nullptr when this lease owns the statement
  Status bind_status_;
  void Check(int rc, int i);
};

/// One sqlite3 connection, used by one thread at a time.
class Connection {
 public:
  /// Opens path with sqlite3_open_v2 flags (SQLITE_OPEN_NOMUTEX is added), extended result codes
  /// on, and the busy timeout set.
  static Result<std::unique_ptr<Connection>> Open(const std::string& path, int flags,
                                                  int busy_timeout_ms);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// A statement from the cache (prepared on first use).
  Result<Statement> Prepare(std::string_view sql);
  /// Runs one or more statements without caching (schema, pragmas, BEGIN/COMMIT).
  Status Exec(const std::string& sql);
  /// Runs a single-value query such as "PRAGMA user_version".
  Result<int64_t> QueryInt(std::string_view sql);
  /// The status for a failed call on this connection.
  Status Error(int rc, std::string_view what) const { return SqliteError(db_, rc, what); }

  int64_t LastInsertId() const;
  int Changes() const;
  /// Whether a transaction is open.
  bool InTransaction() const;
  sqlite3* raw() const { return db_; }

 private:
  struct CachedStatement {
    sqlite3_stmt* stmt = nullptr;
    bool in_use = false;
  };
  explicit Connection(sqlite3* db) : db_(db) {}
  sqlite3* db_;
  std::unordered_map<std::string, CachedStatement> cache_;
};

}  // namespace affmap::store::internal
