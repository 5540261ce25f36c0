// InsertScan and the queries on synthetic scans: free along the rays, occupied at the ends,
// unknown behind; the range cut; invalid points skipped and counted; config checks.
#include <gtest/gtest.h>

#include <limits>

#include "map_test_util.h"

namespace affmap {
namespace {

using State = OccupancyAnswer::State;
const Eigen::Vector3f kOrigin(0, 0, 0);

TEST(OccupancyMapConfig, Validates) {
  EXPECT_TRUE(OccupancyMapConfig{}.Validate().ok());
  OccupancyMapConfig config;
  config.resolution_m = 0.001;
  EXPECT_EQ(config.Validate().code(), ErrorCode::kInvalidValue);
  config = {};
  config.max_range_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(config.Validate().code(), ErrorCode::kInvalidValue);
  config = {};
  config.probability_hit = 1.0;
  EXPECT_EQ(config.Validate().code(), ErrorCode::kInvalidValue);
  EXPECT_FALSE(OccupancyMap::Create(config).ok());
}

TEST(OccupancyStateName, NamesStates) {
  EXPECT_STREQ(OccupancyStateName(State::kUnknown), "unknown");
  EXPECT_STREQ(OccupancyStateName(State::kFree), "free");
  EXPECT_STREQ(OccupancyStateName(State::kOccupied), "occupied");
}

TEST(InsertScan, EmptyMapIsUnknown) {
  auto map = test::NewMap();
  const OccupancyAnswer answer = map->Query({0, 0, 1});
  EXPECT_EQ(answer.state, State::kUnknown);
  EXPECT_EQ(answer.probability, -1);
  EXPECT_EQ(map->NumLeaves(), 0u);
  EXPECT_TRUE(map->OccupiedVoxels(100).empty());
}

TEST(InsertScan, WallIsOccupiedSpaceBeforeFreeBehindUnknown) {
  auto map = test::NewMap();
  const std::vector<Eigen::Vector3f> wall = test::Wall(2.02f);
  auto used = map->InsertScan(wall, kOrigin);
  ASSERT_TRUE(used.ok()) << used.status().ToString();
  EXPECT_EQ(*used, wall.size());

  for (float x : {-0.45f, 0.f, 0.3f}) {
    const OccupancyAnswer hit = map->Query({x, 0.1f, 2.025f});
    EXPECT_EQ(hit.state, State::kOccupied) << x;
    EXPECT_NEAR(hit.probability, 0.7, 1e-6);
  }
  for (float z : {0.1f, 1.0f, 1.9f}) {
    const OccupancyAnswer free = map->Query({0, 0, z});
    EXPECT_EQ(free.state, State::kFree) << z;
    EXPECT_NEAR(free.probability, 0.4, 1e-6);
  }
  EXPECT_EQ(map->Query({0, 0, 2.2f}).state, State::kUnknown);
  EXPECT_EQ(map->Query({0, 0, -1.0f}).state, State::kUnknown);
  EXPECT_EQ(map->Query({0.9f, 0, 1.0f}).state, State::kUnknown);  // outside the view
  EXPECT_GT(map->NumLeaves(), 0u);
  EXPECT_GT(map->NumNodes(), map->NumLeaves());

  // A second look raises the hit probability and lowers the free one.
  ASSERT_TRUE(map->InsertScan(wall, kOrigin).ok());
  EXPECT_GT(map->Query({0, 0, 2.025f}).probability, 0.8);
  EXPECT_LT(map->Query({0, 0, 1.0f}).probability, 0.35);
}

TEST(InsertScan, OccupiedVoxelsAreTheWallVoxels) {
  auto map = test::NewMap();
  ASSERT_TRUE(map->InsertScan(test::Wall(2.02f, 0.49f), kOrigin).ok());
  // x and y in [-0.49, 0.49] fall in the voxels -10..9.
  const std::vector<Eigen::Vector3f> voxels = map->OccupiedVoxels(100000);
  EXPECT_EQ(voxels.size(), 20u * 20u);
  for (const Eigen::Vector3f& v : voxels) {
    EXPECT_NEAR(v.z(), 2.025f, 1e-4);
    EXPECT_EQ(map->Query(v).state, State::kOccupied);
  }
  const std::vector<Eigen::Vector3f> few = map->OccupiedVoxels(10);
  ASSERT_EQ(few.size(), 10u);
  for (size_t i = 0; i < few.size(); ++i) EXPECT_EQ(few[i], voxels[i]);  // a fixed order
  EXPECT_TRUE(map->OccupiedVoxels(0).empty());
}

TEST(InsertScan, BeamsBeyondRangeGiveFreeSpaceOnly) {
  auto map = test::NewMap();  // max_range_m = 5
  ASSERT_TRUE(map->InsertScan(test::Wall(7.02f, 1.0f, 0.02f), kOrigin).ok());
  EXPECT_EQ(map->Query({0, 0, 7.025f}).state, State::kUnknown);
  EXPECT_EQ(map->Query({0, 0, 4.8f}).state, State::kFree);
  EXPECT_EQ(map->Query({0, 0, 5.3f}).state, State::kUnknown);
  EXPECT_TRUE(map->OccupiedVoxels(10).empty());
}

TEST(InsertScan, InvalidPointsAreSkippedAndCounted) {
  auto map = test::NewMap();
  std::vector<Eigen::Vector3f> points = test::Wall(2.02f, 0.2f, 0.05f);
  const size_t valid = points.size();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  points.insert(points.begin() + 3, Eigen::Vector3f(nan, 0, 1));
  points.emplace_back(0, inf, 1);
  points.emplace_back(-inf, -inf, -inf);
  points.emplace_back(1e30f, 0, 0);
  points.emplace_back(0, -3e38f, 0);
  points.emplace_back(2000, 0, 1);  // beyond the +-1638 m key space at 0.05 m
  auto used = map->InsertScan(points, kOrigin);
  ASSERT_TRUE(used.ok());
  EXPECT_EQ(*used, valid);
  EXPECT_EQ(map->Query({0, 0, 2.025f}).state, State::kOccupied);
  EXPECT_EQ(map->Query({nan, 0, 0}).state, State::kUnknown);
  EXPECT_EQ(map->Query({1e30f, 0, 0}).state, State::kUnknown);
}

TEST(InsertScan, KeySpaceDependsOnResolution) {
  OccupancyMapConfig config;
  config.resolution_m = 0.01;  // +-327 m
  auto map = test::NewMap(config);
  const std::vector<Eigen::Vector3f> points = {{0, 0, 1}, {400, 0, 0}, {300, 0, 0}};
  auto used = map->InsertScan(points, kOrigin);
  ASSERT_TRUE(used.ok());
  EXPECT_EQ(*used, 2u);
}

TEST(InsertScan, RefusesABadOrigin) {
  auto map = test::NewMap();
  const std::vector<Eigen::Vector3f> wall = test::Wall(2.02f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(map->InsertScan(wall, {nan, 0, 0}).status().code(), ErrorCode::kInvalidValue);
  EXPECT_EQ(map->InsertScan(wall, {0, std::numeric_limits<float>::infinity(), 0}).status().code(),
            ErrorCode::kInvalidValue);
  EXPECT_EQ(map->InsertScan(wall, {5000, 0, 0}).status().code(), ErrorCode::kInvalidValue);
  EXPECT_EQ(map->NumLeaves(), 0u);
}

TEST(InsertScan, EmptyScanChangesNothing) {
  auto map = test::NewMap();
  auto used = map->InsertScan({}, kOrigin);
  ASSERT_TRUE(used.ok());
  EXPECT_EQ(*used, 0u);
  EXPECT_EQ(map->NumLeaves(), 0u);
}

TEST(InsertScan, OffsetOriginAndClear) {
  auto map = test::NewMap();
  const Eigen::Vector3f origin(10.0f, -3.0f, 1.5f);
  std::vector<Eigen::Vector3f> wall = test::Wall(2.02f);
  for (Eigen::Vector3f& p : wall) p += origin;
  ASSERT_TRUE(map->InsertScan(wall, origin).ok());
  EXPECT_EQ(map->Query(origin + Eigen::Vector3f(0, 0, 2.025f)).state, State::kOccupied);
  EXPECT_EQ(map->Query(origin + Eigen::Vector3f(0, 0, 1.0f)).state, State::kFree);
  map->Clear();
  EXPECT_EQ(map->NumLeaves(), 0u);
  EXPECT_EQ(map->Query(origin + Eigen::Vector3f(0, 0, 2.025f)).state, State::kUnknown);
  ASSERT_TRUE(map->InsertScan(wall, origin).ok());
  EXPECT_EQ(map->Query(origin + Eigen::Vector3f(0, 0, 2.025f)).state, State::kOccupied);
}

TEST(InsertScan, SensorInsideTheWallVoxel) {
  auto map = test::NewMap();
  const std::vector<Eigen::Vector3f> points = {{0.01f, 0.01f, 0.01f}};
  ASSERT_TRUE(map->InsertScan(points, kOrigin).ok());
  EXPECT_EQ(map->Query({0.02f, 0.02f, 0.02f}).state, State::kOccupied);
}

}  // namespace
}  // namespace affmap
