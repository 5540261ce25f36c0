#include "store/reader_pool.h"

namespace affmap::store::internal {

ReaderLease::~ReaderLease() { pool_.Release(connection_); }

ReaderPool::ReaderPool(std::vector<std::unique_ptr<Connection>> connections)
    : connections_(std::move(connections)) {
  for (const auto& connection : connections_) free_.push_back(connection.get());
}

ReaderLease ReaderPool::Acquire() {
  std::unique_lock lock(mutex_);
  available_.wait(lock, [this] { return !free_.empty(); });
  Connection* connection = free_.back();
  free_.pop_back();
  return ReaderLease(*this, connection);
}

void ReaderPool::Release(Connection* connection) {
  {
    std::lock_guard lock(mutex_);
    free_.push_back(connection);
  }
  available_.notify_one();
}

}  // namespace affmap::store::internal
