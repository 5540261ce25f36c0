// The map's insertion against plain OctoMap: the same free and occupied sets as
// computeDiscreteUpdate, and the same leaves as insertPointCloud(discretize = true), scan after
// scan (probabilities compared exactly).
#include <gtest/gtest.h>

#include <random>

#include "cloud_io/cloud_decode.h"
#include "map/batch_octree.h"
#include "map/scan_rays.h"
#include "map_test_util.h"

namespace affmap {
namespace {

using map_internal::BatchOcTree;
using map_internal::CastScan;
using map_internal::KeyOfMortonCode;

constexpr double kResolution = 0.05;
constexpr double kRange = 5.0;

octomap::point3d Octo(const Eigen::Vector3f& p) { return {p.x(), p.y(), p.z()}; }

/// Runs the scans through plain OctoMap, the module's internals and the public map, and
/// checks that all three agree after each scan.
void ExpectSameAsOctomap(const std::vector<std::vector<Eigen::Vector3f>>& scans,
                         const std::vector<Eigen::Vector3f>& origins) {
  const octomap::OcTree key_space(kResolution);
  octomap::OcTree reference(kResolution);
  BatchOcTree batch(kResolution);
  auto map = test::NewMap();
  for (size_t s = 0; s < scans.size(); ++s) {
    SCOPED_TRACE("scan " + std::to_string(s));
    const octomap::Pointcloud cloud = test::ToOctomapCloud(scans[s]);
    reference.insertPointCloud(cloud, Octo(origins[s]), kRange, false, true);
    const map_internal::ScanUpdate update =
        CastScan(key_space, scans[s], Octo(origins[s]), kRange, 2);
    EXPECT_EQ(update.points_used, cloud.size());
    batch.ApplyUpdates(update.updates);
    ASSERT_TRUE(map->InsertScan(scans[s], origins[s]).ok());

    EXPECT_EQ(test::Mismatches(reference, batch, /*exact=*/true), 0u);
    EXPECT_EQ(test::Mismatches(reference, *test::TreeOf(*map), /*exact=*/false), 0u);
    EXPECT_GT(reference.getNumLeafNodes(), 0u);
    EXPECT_EQ(batch.getNumLeafNodes(), reference.getNumLeafNodes());
    EXPECT_EQ(map->NumLeaves(), reference.getNumLeafNodes());
    std::ostringstream reference_bt;
    ASSERT_TRUE(reference.writeBinaryConst(reference_bt));
    EXPECT_TRUE(map->WriteBinary() == reference_bt.str());  // the same tree, node for node
  }
}

/// Keys of `a` that `b` lacks (KeySet is a std::tr1::unordered_set: no operator==).
size_t Missing(const octomap::KeySet& a, const octomap::KeySet& b) {
  size_t missing = 0;
  for (const octomap::OcTreeKey& key : a) missing += b.count(key) == 0 ? 1 : 0;
  return missing;
}

/// The update sets of one scan equal computeDiscreteUpdate's.
void ExpectSameSets(const std::vector<Eigen::Vector3f>& scan, const Eigen::Vector3f& origin) {
  const octomap::OcTree key_space(kResolution);
  octomap::OcTree reference(kResolution);
  octomap::KeySet free_ref, occupied_ref;
  reference.computeDiscreteUpdate(test::ToOctomapCloud(scan), Octo(origin), free_ref, occupied_ref,
                                  kRange);
  const map_internal::ScanUpdate update = CastScan(key_space, scan, Octo(origin), kRange, 2);
  octomap::KeySet free, occupied;
  for (size_t i = 0; i < update.updates.size(); ++i) {
    if (i > 0) {
      ASSERT_LT(update.updates[i - 1], update.updates[i]);  // sorted, each voxel once
    }
    const octomap::OcTreeKey key = KeyOfMortonCode(update.updates[i] >> 1);
    ((update.updates[i] & 1) != 0 ? occupied : free).insert(key);
  }
  EXPECT_GT(free_ref.size(), 0u);
  EXPECT_EQ(free.size(), free_ref.size());
  EXPECT_EQ(occupied.size(), occupied_ref.size());
  EXPECT_EQ(Missing(free, free_ref), 0u);
  EXPECT_EQ(Missing(occupied, occupied_ref), 0u);
}

std::vector<Eigen::Vector3f> RandomPoints(const Eigen::Vector3f& centre, size_t n, float half_m,
                                          unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-half_m, half_m);
  std::vector<Eigen::Vector3f> points;
  for (size_t i = 0; i < n; ++i) points.push_back(centre + Eigen::Vector3f(u(rng), u(rng), u(rng)));
  return points;
}

std::vector<Eigen::Vector3f> Moved(std::vector<Eigen::Vector3f> points, const Eigen::Vector3f& by) {
  for (Eigen::Vector3f& p : points) p += by;
  return points;
}

TEST(Equivalence, RoomViewSets) { ExpectSameSets(test::RoomView(), {0, 0, 0}); }

TEST(Equivalence, RandomPointsSets) {
  const Eigen::Vector3f origin(-12.3f, 4.1f, 0.7f);
  ExpectSameSets(RandomPoints(origin, 5000, 7.0f, 1), origin);
}

TEST(Equivalence, RoomViewsFromThreePlacesAndRepeats) {
  const std::vector<Eigen::Vector3f> origins = {{0, 0, 0}, {0.3f, 0, 0.2f}, {-0.5f, 0.1f, 0.4f},
                                                {0, 0, 0}, {0, 0, 0},       {0, 0, 0},
                                                {0, 0, 0}, {0, 0, 0}};
  std::vector<std::vector<Eigen::Vector3f>> scans;
  for (const Eigen::Vector3f& origin : origins) scans.push_back(Moved(test::RoomView(), origin));
  ExpectSameAsOctomap(scans, origins);
}

TEST(Equivalence, RandomScansAroundTheKeySpaceCentre) {
  // Points on both sides of 0, where the octree's top-level children meet.
  std::vector<std::vector<Eigen::Vector3f>> scans;
  std::vector<Eigen::Vector3f> origins;
  for (unsigned s = 0; s < 3; ++s) {
    origins.emplace_back(0.1f * s, -0.05f * s, 0.02f);
    scans.push_back(RandomPoints(origins.back(), 2000, 6.0f, 10 + s));
  }
  ExpectSameAsOctomap(scans, origins);
}

TEST(Equivalence, Office1) {
  const auto path = test::SharedDataDir() / "real/office1.pcd";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  auto cloud = ReadCloudFile(path);
  ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
  ExpectSameSets(cloud->points, {0, 0, 0});
  ExpectSameAsOctomap({cloud->points, cloud->points}, {{0, 0, 0}, {0, 0, 0}});
  auto map = test::NewMap();
  auto used = map->InsertScan(cloud->points, {0, 0, 0});
  ASSERT_TRUE(used.ok());
  EXPECT_EQ(*used, 254456u);  // the README's valid points
}

}  // namespace
}  // namespace affmap
