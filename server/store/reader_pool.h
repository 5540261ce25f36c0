// A fixed pool of read-only connections; each lease gives one connection to one thread.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <vector>

#include "store/sqlite_connection.h"

namespace affmap::store::internal {

class ReaderPool;

/// One borrowed reader connection, returned to the pool when the lease is destroyed.
class ReaderLease {
 public:
  ReaderLease(ReaderPool& pool, Connection* connection) : pool_(pool), connection_(connection) {}
  ~ReaderLease();
  ReaderLease(const ReaderLease&) = delete;
  ReaderLease& operator=(const ReaderLease&) = delete;
  Connection& operator*() const { return *connection_; }
  Connection* operator->() const { return connection_; }

 private:
  ReaderPool& pool_;
  Connection* connection_;
};

/// Reader connections; Acquire waits while all of them are lent out.
class ReaderPool {
 public:
  /// Takes ownership of the connections (at least one).
  explicit ReaderPool(std::vector<std::unique_ptr<Connection>> connections);
  /// Borrows a free connection, waiting for one when needed.
  ReaderLease Acquire();

 private:
  friend class ReaderLease;
  void Release(Connection* connection);

  std::vector<std::unique_ptr<Connection>> connections_;
  std::vector<Connection*> free_;
  std::mutex mutex_;
  std::condition_variable available_;
};

}  // namespace affmap::store::internal
