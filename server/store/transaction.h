// Transactions on one connection: committed explicitly, rolled back when dropped.
#pragma once

#include "core/status.h"
#include "store/sqlite_connection.h"

namespace affmap::store::internal {

/// BEGIN IMMEDIATE (write) or BEGIN (read snapshot); rolls back in the destructor unless Commit
/// succeeded, so an early return leaves nothing half-written.
class Transaction {
 public:
  enum class Kind { kRead, kWrite };
  /// Does not begin; call Begin() and check its status.
  Transaction(Connection& connection, Kind kind) : connection_(connection), kind_(kind) {}
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  /// Opens the transaction.
  Status Begin();
  /// Commits; on failure the destructor rolls back.
  Status Commit();

 private:
  Connection& connection_;
  Kind kind_;
  bool open_ = false;
};

}  // namespace affmap::store::internal
