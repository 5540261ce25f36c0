// Parallel loops for the pipeline and for C++ plugins: plain std::thread, no pool. Each body
// must only write what its own rows or indices own, so that results do not depend on the
// thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace affmap::sdk {

/// Runs work on `helpers` extra threads and on the caller's thread; returns when all are done.
template <typename Work>
void RunOnThreads(int helpers, Work&& work) {
  std::vector<std::thread> workers;
  workers.reserve(static_cast<size_t>(std::max(helpers, 0)));
  for (int t = 1; t <= helpers; ++t) workers.emplace_back([&work, t] { work(t); });
  work(0);
  for (std::thread& worker : workers) worker.join();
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
