// Shared helpers for the store tests: a fresh temp folder per test and sample records.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "store/store.h"

namespace affmap::store::test {

/// A fresh folder under the system temp dir, removed with the fixture.
class TempDir {
 public:
  TempDir() {
    std::random_device seed;
    path_ = std::filesystem::temp_directory_path() /
            ("affmap-store-" + std::to_string(seed()) + "-" + std::to_string(seed()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A test fixture with a store opened on <tmp>/affmap.db.
class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override { Reopen(); }
  std::string DbPath() const { return (dir_.path() / "affmap.db").string(); }
  void Reopen() {
    store_.reset();
    StoreConfig config;
    config.path = DbPath();
    Result<std::unique_ptr<Store>> opened = Store::Open(config);
    ASSERT_TRUE(opened.ok()) << opened.status().ToString();
    store_ = std::move(opened).value();
  }

  TempDir dir_;
  std::unique_ptr<Store> store_;
};

/// A compressible fake PCD upload of about `points` * 16 bytes.
inline std::string CompressibleCloud(int points) {
  std::string cloud = "# .PCD v0.7\nFIELDS x y z rgb\nDATA binary\n";
  for (int i = 0; i < points; ++i) {
    const float xyz[4] = {static_cast<float>(i % 10) * 0.01f, 1.0f, 2.0f, 0.0f};
    cloud.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  }
  return cloud;
}

/// Random bytes that LZF cannot shrink.
inline std::string RandomBytes(size_t size, uint32_t seed) {
  std::mt19937 generator(seed);
  std::string bytes(size, '\0');
  for (char& b : bytes) b = static_cast<char>(generator());
  return bytes;
}

/// A scan of `map` with the given cloud.
inline ScanRecord SampleScan(const std::string& map, std::string cloud) {
  ScanRecord scan;
  scan.map = map;
  scan.name = "scan of " + map;
  scan.captured_at = "2026-01-02T03:04:05.678Z";
  scan.format = "pcd";
  scan.sensor_pose_json = R"({"t":[0,0,1],"q":[1,0,0,0]})";
  scan.base_pose_json = R"({"t":[1,2,0],"q":[1,0,0,0]})";
  scan.width = 4;
  scan.height = 3;
  scan.num_points = 12;
  scan.timings_json = R"({"decode":1.5})";
  scan.model_id = 0;
  scan.cloud_bytes = std::move(cloud);
  scan.point_segment = {-1, 0, 0, 1, 1, 1, -1, 2, 2, 2, 2, -1};
  return scan;
}

/// Segment `index` with distinctive values.
inline SegmentRecord SampleSegment(int32_t index) {
  SegmentRecord segment;
  segment.index_in_scan = index;
  for (int i = 0; i < kNumLabels; ++i) segment.probabilities[i] = 0.1f * (i + 1) + 0.01f * index;
  segment.entropy = 0.5 + index;
  segment.centroid = {1.0f + index, 2.0f, 3.0f};
  segment.bbox_min = {0.5f + index, 1.5f, 2.5f};
  segment.bbox_max = {1.5f + index, 2.5f, 3.5f};
  segment.num_points = 3 + index;
  segment.point_indices = {static_cast<uint32_t>(index), 7u, 4000000000u};
  segment.features = {0.25f, -1.5f, 3.0e10f, static_cast<float>(index)};
  return segment;
}

/// Inserts a scan of `map` with `count` segments; returns the scan id (0 on failure).
inline int64_t InsertSample(Store& store, const std::string& map, int count,
                            std::vector<SegmentRecord>* out = nullptr) {
  ScanRecord scan = SampleScan(map, CompressibleCloud(100));
  std::vector<SegmentRecord> segments;
  for (int i = 0; i < count; ++i) segments.push_back(SampleSegment(i));
  const Status status = store.InsertScan(scan, segments);
  EXPECT_TRUE(status.ok()) << status.ToString();
  if (out != nullptr) *out = segments;
  return status.ok() ? scan.id : 0;
}

}  // namespace affmap::store::test
