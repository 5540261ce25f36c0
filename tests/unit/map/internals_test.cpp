// The module's private pieces: Morton codes against OctoMap's child indices, the voxel set.
#include <gtest/gtest.h>

#include <random>

#include "map/morton_voxel_set.h"
#include "map_test_util.h"

namespace affmap {
namespace {

using map_internal::KeyOfMortonCode;
using map_internal::MortonCode;
using map_internal::MortonVoxelSet;

TEST(Morton, DigitsAreOctomapChildIndices) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> key(0, 65535);
  for (int i = 0; i < 1000; ++i) {
    const octomap::OcTreeKey k(key(rng), key(rng), key(rng));
    const uint64_t code = MortonCode(k);
    EXPECT_TRUE(KeyOfMortonCode(code) == k);
    for (unsigned level = 0; level < 16; ++level) {
      EXPECT_EQ((code >> (3 * level)) & 7, octomap::computeChildIdx(k, level));
    }
  }
}

TEST(MortonVoxelSet, MergesSortsAndPrefersOccupied) {
  MortonVoxelSet a, b;
  const octomap::OcTreeKey k1(100, 200, 300), k2(40000, 5, 65535), k3(101, 200, 300);
  a.InsertFree(k1);
  a.InsertFree(k2);
  b.InsertOccupied(k2);
  b.InsertFree(k3);
  b.InsertFree(k1);
  a.MergeFrom(b);
  const std::vector<uint64_t> updates = a.SortedUpdates();
  ASSERT_EQ(updates.size(), 3u);
  EXPECT_LT(updates[0], updates[1]);
  EXPECT_LT(updates[1], updates[2]);
  for (uint64_t u : updates) {
    const octomap::OcTreeKey k = KeyOfMortonCode(u >> 1);
    EXPECT_EQ((u & 1) != 0, k == k2);
  }
  EXPECT_EQ(a.OccupiedKeys().size(), 1u);
  EXPECT_TRUE(b.SortedUpdates().empty());
}

}  // namespace
}  // namespace affmap
