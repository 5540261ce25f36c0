#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "store_test_util.h"

namespace affmap::store {
namespace {

using test::StoreTest;

// Readers loop while one writer inserts scans: no read may fail, and every read sees a
// consistent snapshot (each scan it lists has all of its segments).
TEST_F(StoreTest, ReadersRunWhileTheWriterInserts) {
  constexpr int kScans = 40;
  constexpr int kSegmentsPerScan = 5;
  constexpr int kReaders = 4;
  ASSERT_TRUE(store_->EnsureMap({"lab", 0.05, 5.0, ""}).ok());
  std::atomic<bool> writing{true};
  std::atomic<int> read_errors{0};
  std::atomic<int> inconsistent{0};
  std::atomic<int> reads{0};

  std::vector<std::thread> readers;
  for (int r = 0; r < kReaders; ++r) {
    readers.emplace_back([&] {
      int64_t last_count = 0;
      // At least 20 rounds per reader, and on until the writer is done.
      for (int round = 0; round < 20 || writing.load(); ++round) {
        Result<std::vector<SegmentRecord>> segments = store_->ListSegments("lab");
        int64_t total = 0;
        Result<std::vector<ScanRecord>> scans = store_->ListScans("lab", -1, 0, &total);
        if (!segments.ok() || !scans.ok()) {
          ++read_errors;
          continue;
        }
        if (segments->size() % kSegmentsPerScan != 0 ||
            total != static_cast<int64_t>(scans->size()) || total < last_count) {
          ++inconsistent;
        }
        last_count = total;
        if (!scans->empty() && !store_->GetScan("lab", scans->back().id, {true, true}).ok()) {
          ++read_errors;
        }
        ++reads;
      }
    });
  }
  int write_errors = 0;
  for (int i = 0; i < kScans; ++i) {
    if (test::InsertSample(*store_, "lab", kSegmentsPerScan) == 0) ++write_errors;
  }
  writing = false;
  for (std::thread& reader : readers) reader.join();

  EXPECT_EQ(write_errors, 0);
  EXPECT_EQ(read_errors.load(), 0);
  EXPECT_EQ(inconsistent.load(), 0);
  EXPECT_GE(reads.load(), kReaders * 20);
  Result<std::vector<SegmentRecord>> all = store_->ListSegments("lab");
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->size(), static_cast<size_t>(kScans * kSegmentsPerScan));
  Result<std::string> report = store_->IntegrityCheck();
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report.value(), "ok");
}

// More threads than reader connections: the pool makes them take turns.
TEST_F(StoreTest, MoreReadersThanConnectionsTakeTurns) {
  test::InsertSample(*store_, "lab", 2);
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 12; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 50; ++i) {
        Result<std::vector<SegmentRecord>> segments = store_->ListSegments("lab");
        if (!segments.ok() || segments->size() != 2) ++failures;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(failures.load(), 0);
}

}  // namespace
}  // namespace affmap::store
