// WriteSnapshot and FromSnapshot: the server's own octree snapshots keep every probability.
#include <gtest/gtest.h>

#include "map_test_util.h"

namespace affmap {
namespace {

TEST(Snapshot, RoundTripKeepsProbabilitiesAndTakesMoreScans) {
  auto original = test::NewMap();
  ASSERT_TRUE(original->InsertScan(test::RoomView(), {0, 0, 0}).ok());
  ASSERT_TRUE(original->InsertScan(test::Wall(2.02f), {0, 0, 0}).ok());
  const std::string snapshot = original->WriteSnapshot().value();
  auto restored = OccupancyMap::FromSnapshot({}, snapshot);
  ASSERT_TRUE(restored.ok()) << restored.status().ToString();
  EXPECT_EQ((*restored)->NumLeaves(), original->NumLeaves());
  EXPECT_EQ((*restored)->WriteSnapshot().value(), snapshot);
  size_t known = 0;
  for (float z = 0.0f; z < 6.5f; z += 0.043f) {
    for (float x = -2.2f; x < 2.7f; x += 0.097f) {
      const Eigen::Vector3f p(x, 0.21f * x, z);
      const OccupancyAnswer a = original->Query(p), b = (*restored)->Query(p);
      ASSERT_EQ(a.state, b.state) << p.transpose();
      EXPECT_DOUBLE_EQ(a.probability, b.probability) << p.transpose();
      known += a.state != OccupancyAnswer::State::kUnknown;
    }
  }
  EXPECT_GT(known, 100u);
  // One more scan into both gives the same tree again.
  ASSERT_TRUE(original->InsertScan(test::Wall(2.5f), {0, 0, 0}).ok());
  ASSERT_TRUE((*restored)->InsertScan(test::Wall(2.5f), {0, 0, 0}).ok());
  EXPECT_EQ((*restored)->WriteSnapshot().value(), original->WriteSnapshot().value());
}

TEST(Snapshot, RefusesOtherBytesAndOtherResolutions) {
  auto map = test::NewMap();
  ASSERT_TRUE(map->InsertScan(test::Wall(2.02f), {0, 0, 0}).ok());
  const std::string snapshot = map->WriteSnapshot().value();
  EXPECT_FALSE(OccupancyMap::FromSnapshot({}, map->WriteBinary()).ok());
  EXPECT_FALSE(OccupancyMap::FromSnapshot({}, "affmap-octree 1 0.05 12\n").ok());
  EXPECT_FALSE(OccupancyMap::FromSnapshot({}, snapshot.substr(0, snapshot.size() / 2)).ok());
  OccupancyMapConfig finer;
  finer.resolution_m = 0.02;
  EXPECT_FALSE(OccupancyMap::FromSnapshot(finer, snapshot).ok());
  auto empty = test::NewMap();
  EXPECT_TRUE(OccupancyMap::FromSnapshot({}, empty->WriteSnapshot().value()).ok());
}

TEST(Snapshot, RefusesNodeDataThatWouldRecurseTooDeepOrRunPastTheEnd) {
  // 60,000 nodes each with one child: OctoMap's reader would recurse 60,000 deep.
  std::string chain = "affmap-octree 1 0.05 60000\n";
  for (int i = 0; i < 60000; ++i) chain += std::string("\x00\x00\x00\x3f\x01", 5);
  EXPECT_EQ(OccupancyMap::FromSnapshot({}, chain).status().code(), ErrorCode::kInvalidArgument);
  // A root promising eight children that are not there.
  const std::string promise = "affmap-octree 1 0.05 1\n" + std::string("\x00\x00\x00\x3f\xff", 5);
  EXPECT_EQ(OccupancyMap::FromSnapshot({}, promise).status().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace affmap
