// The voxel index of the feature plugins: its counting sort against std::stable_sort, and lookups.
#include "voxel_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "segment_geometry.h"

namespace affmap::plugins {
namespace {

/// count (key, index) pairs with cells drawn from [-span, span) per axis: many repeated keys.
std::vector<std::pair<int64_t, int>> RandomKeyed(int count, int span, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> coordinate(-span, span - 1);
  std::vector<std::pair<int64_t, int>> keyed;
  for (int i = 0; i < count; ++i) {
    keyed.emplace_back(VoxelKey(coordinate(random), coordinate(random), coordinate(random)), i);
  }
  return keyed;
}

void ExpectSortedAsStableSort(std::vector<std::pair<int64_t, int>> keyed) {
  auto expected = keyed;
  std::stable_sort(expected.begin(), expected.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  StableSortByVoxelKey(keyed);
  EXPECT_EQ(keyed, expected);
}

TEST(VoxelIndexTest, CountingSortKeepsTheOrderOfEqualKeys) {
  ExpectSortedAsStableSort(RandomKeyed(5000, 6, 1));    // negative and positive cells
  ExpectSortedAsStableSort(RandomKeyed(3000, 400, 2));  // a room's range
  auto flat = RandomKeyed(2000, 8, 3);                  // one z only: that pass is skipped
  for (auto& [key, index] : flat) key &= ~((int64_t{1} << 21) - 1);
  ExpectSortedAsStableSort(flat);
  // A field spanning more than 2^16 values takes std::stable_sort.
  auto wide = RandomKeyed(1000, 4, 4);
  wide.emplace_back(VoxelKey(0, 200000, 0), 1000);
  wide.emplace_back(VoxelKey(0, -200000, 0), 1001);
  ExpectSortedAsStableSort(wide);
  ExpectSortedAsStableSort({});
}

TEST(VoxelIndexTest, FindsEachKeysItemsInTheirGivenOrder) {
  const auto keyed = RandomKeyed(4000, 5, 5);
  const VoxelIndex<int> index(keyed);
  size_t items = 0;
  int64_t previous_key = INT64_MIN;
  for (const auto& run : index.runs()) {
    EXPECT_GT(run.key, previous_key);
    previous_key = run.key;
    const auto found = index.Find(run.key);
    ASSERT_EQ(found.size(), run.count);
    EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));  // indices: the given order
    for (int i : found) EXPECT_EQ(keyed[i].first, run.key);
    items += found.size();
  }
  EXPECT_EQ(items, keyed.size());
  EXPECT_TRUE(index.Find(VoxelKey(100, 100, 100)).empty());
}

}  // namespace
}  // namespace affmap::plugins
