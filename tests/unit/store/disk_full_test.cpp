#include <gtest/gtest.h>
#include <sqlite3.h>

#include "sqlite_peek.h"
#include "store_test_util.h"

namespace affmap::store {
namespace {

using test::StoreTest;

// Every connection opened while this is registered may grow the file by only a few pages:
// SQLite then answers SQLITE_FULL, as on a full disk.
int LimitPages(sqlite3* db, char**, const sqlite3_api_routines*) {
  sqlite3_exec(db, "PRAGMA max_page_count = 40", nullptr, nullptr, nullptr);
  return SQLITE_OK;
}

class AutoExtension {
 public:
  AutoExtension() { sqlite3_auto_extension(reinterpret_cast<void (*)()>(&LimitPages)); }
  ~AutoExtension() { sqlite3_cancel_auto_extension(reinterpret_cast<void (*)()>(&LimitPages)); }
};

TEST_F(StoreTest, AFullDiskIsNoSpaceAndLeavesNothingBehind) {
  const int64_t before = test::InsertSample(*store_, "lab", 2);
  ASSERT_GT(before, 0);
  const int64_t pages = test::Peek(DbPath()).Int("PRAGMA page_count");
  ASSERT_LT(pages, 40) << "the schema alone fills the page budget of this test";
  {
    AutoExtension limit;
    Reopen();
  }
  ScanRecord scan = test::SampleScan("lab", test::RandomBytes(1 << 20, 11));  // 256 pages
  std::vector<SegmentRecord> segments = {test::SampleSegment(0)};
  const Status status = store_->InsertScan(scan, segments);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.code(), ErrorCode::kNoSpace) << status.ToString();
  EXPECT_EQ(status.message().rfind("disk full: ", 0), 0u) << status.message();

  Result<std::vector<int64_t>> ids = store_->ScanIds("lab");
  ASSERT_TRUE(ids.ok());
  EXPECT_EQ(ids.value(), std::vector<int64_t>{before});
  // Small writes still fit.
  EXPECT_GT(test::InsertSample(*store_, "lab", 1), 0);
  Result<std::string> report = store_->IntegrityCheck();
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report.value(), "ok");
}

}  // namespace
}  // namespace affmap::store
