// Parallel loops for the pipeline and for C++ plugins: plain std::thread, no pool. Each body
// must only write what its own rows or indices own, so that results do not depend on the
// thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace affmap::sdk {

/// Runs work(0) on the caller's thread and work(1 .. helpers) on extra threads; returns when
/// all are done. A part whose thread cannot start runs on the caller's thread; the first
/// exception of any part is rethrown here once every thread has been joined.
template <typename Work>
void RunOnThreads(int helpers, Work&& work) {
  std::exception_ptr first_error;
  std::mutex error_mutex;
  const auto guarded = [&](int part) {
    try {
      work(part);
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!first_error) first_error = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  std::vector<int> not_started;
  for (int part = 1; part <= helpers; ++part) {
    try {
      workers.emplace_back(guarded, part);
    } catch (const std::system_error&) {
      not_started.push_back(part);
    }
  }
  guarded(0);
  for (int part : not_started) guarded(part);
  for (std::thread& worker : workers) worker.join();
  if (first_error) std::rethrow_exception(first_error);
}

/// Splits rows [0, rows) into up to `threads` contiguous blocks and calls
/// body(first_row, end_row) once per block, the caller's thread taking the first.
template <typename Body>
void ForEachRowBlock(int rows, int threads, Body&& body) {
  const int blocks = std::clamp(threads, 1, std::max(rows, 1));
  RunOnThreads(blocks - 1,
               [&](int block) { body(rows * block / blocks, rows * (block + 1) / blocks); });
}

/// Calls body(i) for every i in [0, count) on up to `threads` threads that take the next index
/// in turn, so that uneven items spread over the threads.
template <typename Body>
void ForEachIndex(size_t count, int threads, Body&& body) {
  std::atomic<size_t> next{0};
  const int helpers =
      static_cast<int>(std::min<size_t>(std::max(threads, 1), std::max<size_t>(count, 1))) - 1;
  RunOnThreads(helpers, [&](int) {
    for (size_t i = next++; i < count; i = next++) body(i);
  });
}

}  // namespace affmap::sdk
