// The private state of Store and the helpers that run a body inside a transaction on the
// writer (under its mutex) or on a pooled reader (a consistent snapshot).
#pragma once

#include <memory>
#include <mutex>

#include "store/reader_pool.h"
#include "store/sqlite_connection.h"
#include "store/store.h"
#include "store/transaction.h"

namespace affmap::store {

struct Store::Impl {
  StoreConfig config;
  int schema_version = 0;
  std::mutex writer_mutex;
  std::unique_ptr<internal::Connection> writer;
  std::unique_ptr<internal::ReaderPool> readers;

  /// Runs body(writer) in one BEGIN IMMEDIATE ... COMMIT; any error rolls everything back.
  template <typename Body>
  auto Write(Body&& body) -> decltype(body(*writer)) {
    std::lock_guard lock(writer_mutex);
    return InTransaction(*writer, internal::Transaction::Kind::kWrite, body);
  }

  /// Runs body(reader) in one read transaction on a pooled reader connection.
  template <typename Body>
  auto Read(Body&& body) -> decltype(body(*writer)) {
    internal::ReaderLease reader = readers->Acquire();
    return InTransaction(*reader, internal::Transaction::Kind::kRead, body);
  }

 private:
  template <typename Body>
  static auto InTransaction(internal::Connection& connection, internal::Transaction::Kind kind,
                            Body& body) -> decltype(body(connection)) {
    internal::Transaction txn(connection, kind);
    Status status = txn.Begin();
    if (!status.ok()) return status;
    auto result = body(connection);
    if (!result.ok()) return result;
    status = txn.Commit();
    if (!status.ok()) return status;
    return result;
  }
};

}  // namespace affmap::store
