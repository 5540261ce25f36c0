// A fixed set of threads running queued tasks, with a bounded queue: a full queue refuses new
// work at once instead of letting callers pile up.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace affmap {

/// The pool. Tasks must not throw (they are wrapped by their submitters).
class WorkerPool {
 public:
  /// Starts `threads` workers (>= 1) with room for `queue_capacity` waiting tasks.
  WorkerPool(int threads, size_t queue_capacity);
  /// Drains: runs every accepted task, then joins.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Queues a task; false when the queue is full or the pool is stopping.
  bool TrySubmit(std::function<void()> task);
  /// Stops accepting, runs what was accepted and joins the workers (idempotent).
  void Drain();
  /// Tasks waiting plus tasks running.
  size_t Depth() const;

 private:
  void Run();
  const size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  size_t running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace affmap
