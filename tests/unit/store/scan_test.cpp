#include <gtest/gtest.h>

#include "sqlite_peek.h"
#include "store_test_util.h"

namespace affmap::store {
namespace {

using test::Peek;
using test::SampleScan;
using test::SampleSegment;
using test::StoreTest;

TEST_F(StoreTest, InsertScanCreatesTheMapWithDefaultsAndSetsIds) {
  ScanRecord scan = SampleScan("lab", test::CompressibleCloud(50));
  std::vector<SegmentRecord> segments = {SampleSegment(0), SampleSegment(1)};
  ASSERT_TRUE(store_->InsertScan(scan, segments).ok());
  EXPECT_GT(scan.id, 0);
  EXPECT_FALSE(scan.received_at.empty());
  EXPECT_EQ(scan.bytes, scan.cloud_bytes.size());
  EXPECT_EQ(scan.num_segments, 2u);
  for (const SegmentRecord& segment : segments) {
    EXPECT_GT(segment.id, 0);
    EXPECT_EQ(segment.scan_id, scan.id);
    EXPECT_EQ(segment.map, "lab");
  }
  EXPECT_NE(segments[0].id, segments[1].id);
  Result<MapRecord> map = store_->GetMap("lab");
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  EXPECT_DOUBLE_EQ(map->resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(map->max_range_m, 5.0);
  EXPECT_EQ(map->created_at.size(), std::string("2026-12-12T01:02:03.456Z").size());
}

TEST_F(StoreTest, GetScanReturnsEveryFieldAndTheExactCloud) {
  ScanRecord scan = SampleScan("lab", test::CompressibleCloud(5000));
  std::vector<SegmentRecord> segments = {SampleSegment(0)};
  ASSERT_TRUE(store_->InsertScan(scan, segments).ok());

  Result<ScanRecord> plain = store_->GetScan("lab", scan.id);
  ASSERT_TRUE(plain.ok()) << plain.status().ToString();
  EXPECT_TRUE(plain->cloud_bytes.empty());
  EXPECT_TRUE(plain->point_segment.empty());
  EXPECT_EQ(plain->name, scan.name);
  EXPECT_EQ(plain->captured_at, scan.captured_at);
  EXPECT_EQ(plain->received_at, scan.received_at);
  EXPECT_EQ(plain->format, "pcd");
  EXPECT_EQ(plain->sensor_pose_json, scan.sensor_pose_json);
  EXPECT_EQ(plain->base_pose_json, scan.base_pose_json);
  EXPECT_EQ(plain->width, 4u);
  EXPECT_EQ(plain->height, 3u);
  EXPECT_EQ(plain->num_points, 12u);
  EXPECT_EQ(plain->num_segments, 1u);
  EXPECT_EQ(plain->bytes, scan.cloud_bytes.size());
  EXPECT_EQ(plain->timings_json, scan.timings_json);

  Result<ScanRecord> full = store_->GetScan("lab", scan.id, {.cloud = true, .point_segment = true});
  ASSERT_TRUE(full.ok()) << full.status().ToString();
  EXPECT_EQ(full->cloud_bytes, scan.cloud_bytes);
  EXPECT_EQ(full->point_segment, scan.point_segment);

  Peek peek(DbPath());
  const std::string id = std::to_string(scan.id);
  EXPECT_EQ(peek.Text("SELECT cloud_codec FROM scans WHERE id = " + id), "lzf");
  EXPECT_LT(peek.Int("SELECT length(cloud) FROM scans WHERE id = " + id),
            static_cast<int64_t>(scan.cloud_bytes.size()) / 2);
  EXPECT_EQ(peek.Int("SELECT cloud_raw_size FROM scans WHERE id = " + id),
            static_cast<int64_t>(scan.cloud_bytes.size()));
}

TEST_F(StoreTest, IncompressibleAndEmptyCloudsRoundTrip) {
  for (const std::string& cloud : {test::RandomBytes(4096, 7), std::string()}) {
    ScanRecord scan = SampleScan("lab", cloud);
    scan.point_segment.clear();
    std::vector<SegmentRecord> none;
    ASSERT_TRUE(store_->InsertScan(scan, none).ok());
    Result<ScanRecord> back = store_->GetScan("lab", scan.id, {true, true});
    ASSERT_TRUE(back.ok()) << back.status().ToString();
    EXPECT_EQ(back->cloud_bytes, cloud);
    EXPECT_TRUE(back->point_segment.empty());
  }
}

TEST_F(StoreTest, PointSegmentIsInt32LittleEndianInTheDatabase) {
  ScanRecord scan = SampleScan("lab", "x");
  scan.point_segment = {-1, 0x01020304, 2147483647};
  std::vector<SegmentRecord> none;
  ASSERT_TRUE(store_->InsertScan(scan, none).ok());
  EXPECT_EQ(Peek(DbPath()).Text("SELECT hex(point_segment) FROM scans WHERE id = " +
                                std::to_string(scan.id)),
            "FFFFFFFF04030201FFFFFF7F");
  Result<ScanRecord> back = store_->GetScan("lab", scan.id, {.point_segment = true});
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->point_segment, scan.point_segment);
}

TEST_F(StoreTest, ScansAreCheckedAgainstTheirMap) {
  const int64_t id = test::InsertSample(*store_, "lab", 1);
  test::InsertSample(*store_, "kitchen", 1);
  Result<ScanRecord> wrong = store_->GetScan("kitchen", id);
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.status().code(), ErrorCode::kNotFound);
  EXPECT_EQ(wrong.status().message(), "scan " + std::to_string(id) + " not found in map 'kitchen'");
  EXPECT_EQ(store_->DeleteScan("kitchen", id).code(), ErrorCode::kNotFound);
  EXPECT_TRUE(store_->GetScan("lab", id).ok());
  EXPECT_EQ(store_->GetScan("nowhere", id).status().code(), ErrorCode::kNotFound);
  EXPECT_EQ(store_->ListScans("nowhere", 10, 0, nullptr).status().code(), ErrorCode::kNotFound);
}

TEST_F(StoreTest, ListScansPagesByIdAndCounts) {
  std::vector<int64_t> ids;
  for (int i = 0; i < 5; ++i) ids.push_back(test::InsertSample(*store_, "lab", 1));
  test::InsertSample(*store_, "other", 1);
  int64_t total = 0;
  Result<std::vector<ScanRecord>> page = store_->ListScans("lab", 2, 1, &total);
  ASSERT_TRUE(page.ok()) << page.status().ToString();
  EXPECT_EQ(total, 5);
  ASSERT_EQ(page->size(), 2u);
  EXPECT_EQ((*page)[0].id, ids[1]);
  EXPECT_EQ((*page)[1].id, ids[2]);
  EXPECT_TRUE((*page)[0].cloud_bytes.empty());
  Result<std::vector<ScanRecord>> all = store_->ListScans("lab", -1, 0, nullptr);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->size(), 5u);
  Result<std::vector<int64_t>> scan_ids = store_->ScanIds("lab");
  ASSERT_TRUE(scan_ids.ok());
  EXPECT_EQ(scan_ids.value(), ids);
}

TEST_F(StoreTest, DeleteScanRemovesSegmentsAndLabelsAndIdsAreNotReused) {
  std::vector<SegmentRecord> segments;
  const int64_t first = test::InsertSample(*store_, "lab", 3, &segments);
  const int64_t kept = test::InsertSample(*store_, "lab", 2);
  ASSERT_TRUE(store_->PutLabels("lab", {segments[0].id}, {{true}, "ann", ""}).ok());
  ASSERT_TRUE(store_->DeleteScan("lab", first).ok());
  EXPECT_EQ(store_->GetScan("lab", first).status().code(), ErrorCode::kNotFound);
  EXPECT_EQ(store_->DeleteScan("lab", first).code(), ErrorCode::kNotFound);
  Result<std::vector<SegmentRecord>> left = store_->ListSegments("lab");
  ASSERT_TRUE(left.ok());
  ASSERT_EQ(left->size(), 2u);
  for (const SegmentRecord& segment : left.value()) EXPECT_EQ(segment.scan_id, kept);
  Peek peek(DbPath());
  EXPECT_EQ(peek.Int("SELECT COUNT(*) FROM labels"), 0);

  // The newest scan (and its segments) deleted: the next ids still go up.
  ASSERT_TRUE(store_->DeleteScan("lab", kept).ok());
  std::vector<SegmentRecord> next_segments;
  const int64_t next = test::InsertSample(*store_, "lab", 1, &next_segments);
  EXPECT_GT(next, kept);
  EXPECT_GT(next_segments[0].id, segments[2].id + 2);
}

TEST_F(StoreTest, AFailedInsertLeavesNothingBehind) {
  test::InsertSample(*store_, "lab", 1);
  ScanRecord scan = SampleScan("lab", test::CompressibleCloud(10));
  // Two segments with one index_in_scan: the second insert violates UNIQUE(scan, index).
  std::vector<SegmentRecord> segments = {SampleSegment(0), SampleSegment(1), SampleSegment(1)};
  const Status status = store_->InsertScan(scan, segments);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.code(), ErrorCode::kInvalidValue) << status.ToString();
  EXPECT_EQ(scan.id, 0);
  EXPECT_EQ(segments[0].id, 0);
  int64_t total = 0;
  ASSERT_TRUE(store_->ListScans("lab", 10, 0, &total).ok());
  EXPECT_EQ(total, 1);
  Result<std::vector<SegmentRecord>> all = store_->ListSegments("lab");
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->size(), 1u);

  // A failed insert into a new map does not leave the map behind either.
  ScanRecord other = SampleScan("new-map", "x");
  std::vector<SegmentRecord> bad = {SampleSegment(2), SampleSegment(2)};
  ASSERT_FALSE(store_->InsertScan(other, bad).ok());
  EXPECT_EQ(store_->GetMap("new-map").status().code(), ErrorCode::kNotFound);
  // The writer still works afterwards.
  EXPECT_GT(test::InsertSample(*store_, "lab", 2), 0);
}

TEST_F(StoreTest, EnsureMapKeepsExistingSettings) {
  Result<MapRecord> made = store_->EnsureMap({"lab", 0.1, 8.0, ""});
  ASSERT_TRUE(made.ok());
  Result<MapRecord> again = store_->EnsureMap({"lab", 0.2, 9.0, ""});
  ASSERT_TRUE(again.ok());
  EXPECT_DOUBLE_EQ(again->resolution_m, 0.1);
  EXPECT_EQ(again->created_at, made->created_at);
  ASSERT_TRUE(store_->EnsureMap({"attic", 0.05, 5.0, ""}).ok());
  Result<std::vector<MapRecord>> maps = store_->ListMaps();
  ASSERT_TRUE(maps.ok());
  ASSERT_EQ(maps->size(), 2u);
  EXPECT_EQ((*maps)[0].name, "attic");
  EXPECT_EQ(store_->EnsureMap({"", 0.05, 5.0, ""}).status().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace affmap::store
