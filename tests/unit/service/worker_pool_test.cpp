#include "service/worker_pool.h"

#include <atomic>
#include <future>

#include <gtest/gtest.h>

namespace affmap {
namespace {

TEST(WorkerPool, RefusesWorkBeyondTheQueueAndDrainsWhatItAccepted) {
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<int> done{0};
  WorkerPool pool(1, 2);
  std::promise<void> started;
  ASSERT_TRUE(pool.TrySubmit([&] {
    started.set_value();
    gate.wait();
    ++done;
  }));
  started.get_future().wait();  // the worker holds the first task
  EXPECT_TRUE(pool.TrySubmit([&] { ++done; }));
  EXPECT_TRUE(pool.TrySubmit([&] { ++done; }));
  EXPECT_FALSE(pool.TrySubmit([&] { ++done; }));  // queue of 2 is full
  EXPECT_EQ(pool.Depth(), 3u);
  release.set_value();
  pool.Drain();
  EXPECT_EQ(done.load(), 3);
  EXPECT_FALSE(pool.TrySubmit([&] { ++done; }));  // stopped
}

}  // namespace
}  // namespace affmap
