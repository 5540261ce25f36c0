// WriteBinary and FromBinary: round trips, and refusal of garbage, truncated data, a wrong
// resolution and trees that OctoMap's reader would trust to its harm.
#include <gtest/gtest.h>

#include "map/bt_format.h"
#include "map_test_util.h"

namespace affmap {
namespace {

using State = OccupancyAnswer::State;

std::string RoomViewBinary(std::unique_ptr<OccupancyMap>* keep = nullptr) {
  auto map = test::NewMap();
  EXPECT_TRUE(map->InsertScan(test::RoomView(), {0, 0, 0}).ok());
  std::string bytes = map->WriteBinary();
  if (keep != nullptr) *keep = std::move(map);
  return bytes;
}

ErrorCode FromBinaryCode(std::string_view bytes, OccupancyMapConfig config = {}) {
  return OccupancyMap::FromBinary(config, bytes).status().code();
}

/// .bt bytes with the given header values and node bits.
std::string Bt(uint64_t nodes, const std::string& data, const char* res = "0.05") {
  return std::string("# Octomap OcTree binary file\n# comment\nid OcTree\nsize ") +
         std::to_string(nodes) + "\nres " + res + "\ndata\n" + data;
}

TEST(Binary, RoundTripGivesTheSameAnswers) {
  std::unique_ptr<OccupancyMap> original;
  const std::string bytes = RoomViewBinary(&original);
  ASSERT_TRUE(bytes.starts_with("# Octomap OcTree binary file"));
  auto restored = OccupancyMap::FromBinary({}, bytes);
  ASSERT_TRUE(restored.ok()) << restored.status().ToString();
  const OccupancyMap& copy = **restored;
  EXPECT_EQ(copy.NumLeaves(), original->NumLeaves());
  EXPECT_EQ(copy.OccupiedVoxels(1u << 20), original->OccupiedVoxels(1u << 20));
  EXPECT_EQ(copy.WriteBinary(), bytes);
  size_t checked[3] = {0, 0, 0};
  for (float z = 0.0f; z < 6.5f; z += 0.031f) {
    for (float x = -2.2f; x < 2.7f; x += 0.097f) {
      const Eigen::Vector3f p(x, 0.37f * x, z);
      const OccupancyAnswer a = original->Query(p), b = copy.Query(p);
      EXPECT_EQ(a.state, b.state) << p.transpose();
      ++checked[static_cast<int>(a.state)];
    }
  }
  EXPECT_GT(checked[0], 100u);  // unknown, free and occupied points were all compared
  EXPECT_GT(checked[1], 100u);
  EXPECT_GT(checked[2], 5u);
  // .bt keeps the class only: leaves come back saturated.
  EXPECT_NEAR(copy.Query({0, 0, 1}).probability, 0.1192, 1e-4);
}

TEST(Binary, EmptyMapRoundTrip) {
  auto map = test::NewMap();
  auto restored = OccupancyMap::FromBinary({}, map->WriteBinary());
  ASSERT_TRUE(restored.ok()) << restored.status().ToString();
  EXPECT_EQ((*restored)->NumLeaves(), 0u);
  ASSERT_TRUE((*restored)->InsertScan(test::Wall(2.02f), {0, 0, 0}).ok());
  EXPECT_EQ((*restored)->Query({0, 0, 2.025f}).state, State::kOccupied);
}

TEST(Binary, RestoredMapTakesMoreScans) {
  auto restored = OccupancyMap::FromBinary({}, RoomViewBinary());
  ASSERT_TRUE(restored.ok());
  OccupancyMap& map = **restored;
  const Eigen::Vector3f p(0, 0, 2.025f);  // free in the room view, saturated once restored
  ASSERT_EQ(map.Query(p).state, State::kFree);
  const std::vector<Eigen::Vector3f> wall = test::Wall(2.02f);
  ASSERT_TRUE(map.InsertScan(wall, {0, 0, 0}).ok());
  EXPECT_EQ(map.Query(p).state, State::kFree);  // -2.0 + 0.85 in log-odds
  ASSERT_TRUE(map.InsertScan(wall, {0, 0, 0}).ok());
  ASSERT_TRUE(map.InsertScan(wall, {0, 0, 0}).ok());
  EXPECT_EQ(map.Query(p).state, State::kOccupied);
}

TEST(Binary, RefusesWrongResolution) {
  OccupancyMapConfig config;
  config.resolution_m = 0.1;
  EXPECT_EQ(FromBinaryCode(RoomViewBinary(), config), ErrorCode::kInvalidArgument);
}

TEST(Binary, RefusesGarbage) {
  EXPECT_EQ(FromBinaryCode(""), ErrorCode::kInvalidArgument);
  EXPECT_EQ(FromBinaryCode("hello"), ErrorCode::kInvalidArgument);
  EXPECT_EQ(FromBinaryCode(std::string(10000, '\xff')), ErrorCode::kInvalidArgument);
  EXPECT_EQ(FromBinaryCode("# Octomap OcTree binary file\nid OcTree\nsize 1\nres 0.05\n"),
            ErrorCode::kInvalidArgument);  // no data line
  EXPECT_EQ(FromBinaryCode(Bt(1, std::string(2, '\0'), "abc")), ErrorCode::kInvalidArgument);
  EXPECT_EQ(FromBinaryCode(Bt(1, std::string(2, '\0'), "nan")), ErrorCode::kInvalidArgument);
  std::string other = Bt(1, std::string(2, '\0'));
  other.replace(other.find("id OcTree"), 9, "id ColorOcTree");
  EXPECT_EQ(FromBinaryCode(other), ErrorCode::kInvalidArgument);
  std::string unknown_line = Bt(1, std::string(2, '\0'));
  unknown_line.insert(unknown_line.find("data"), "bogus 1\n");
  EXPECT_EQ(FromBinaryCode(unknown_line), ErrorCode::kInvalidArgument);
}

TEST(Binary, AcceptsAMinimalHandWrittenTree) {
  // Root with child 0 an occupied leaf ("01" in OctoMap's notation: low bit 0, high bit 1).
  auto map = OccupancyMap::FromBinary({}, Bt(2, std::string("\x02\x00", 2)));
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  EXPECT_EQ((*map)->NumLeaves(), 1u);
  // Child 0 of the root is the octant of negative x, y and z.
  EXPECT_EQ((*map)->Query({-5, -5, -5}).state, State::kOccupied);
  EXPECT_EQ((*map)->Query({5, 5, 5}).state, State::kUnknown);
}

TEST(Binary, RefusesTruncatedData) {
  const std::string bytes = RoomViewBinary();
  const size_t data = bytes.find("data\n") + 5;
  for (size_t keep :
       {data - 3, data, data + 1, data + (bytes.size() - data) / 2, bytes.size() - 1}) {
    EXPECT_EQ(FromBinaryCode(bytes.substr(0, keep)), ErrorCode::kInvalidArgument) << keep;
  }
}

TEST(Binary, RefusesTrailingBytesAndWrongNodeCounts) {
  const std::string bytes = RoomViewBinary();
  EXPECT_EQ(FromBinaryCode(bytes + "x"), ErrorCode::kInvalidArgument);
  EXPECT_EQ(FromBinaryCode(Bt(3, std::string("\x02\x00", 2))), ErrorCode::kInvalidArgument);
  EXPECT_EQ(FromBinaryCode(Bt(0, std::string("\x02\x00", 2))), ErrorCode::kInvalidArgument);
}

TEST(Binary, RefusesNestingBelowTheLeafLevel) {
  // Each node says "child 0 has children", 100000 levels deep: OctoMap's reader would recurse
  // (and overflow its stack on deeper input).
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += std::string("\x03\x00", 2);
  EXPECT_EQ(FromBinaryCode(Bt(100001, deep)), ErrorCode::kInvalidArgument);
  // 16 levels of nesting are legal only down to the leaves: 15 inner levels, then a leaf.
  std::string legal;
  for (int i = 0; i < 15; ++i) legal += std::string("\x03\x00", 2);
  legal += std::string("\x02\x00", 2);
  auto map = OccupancyMap::FromBinary({}, Bt(17, legal));
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  EXPECT_EQ((*map)->OccupiedVoxels(10).size(), 1u);
  std::string too_deep;
  for (int i = 0; i < 16; ++i) too_deep += std::string("\x03\x00", 2);
  too_deep += std::string("\x02\x00", 2);
  EXPECT_EQ(FromBinaryCode(Bt(18, too_deep)), ErrorCode::kInvalidArgument);
}

TEST(Binary, RefusesInnerNodesWithoutChildren) {
  EXPECT_EQ(FromBinaryCode(Bt(2, std::string("\x03\x00\x00\x00", 4))), ErrorCode::kInvalidArgument);
}

TEST(Binary, RefusesTooLargeInput) {
  EXPECT_EQ(FromBinaryCode(Bt(99'000'000, std::string(2, '\0'))), ErrorCode::kTooLarge);
  std::string huge = RoomViewBinary();
  huge.resize(map_internal::kMaxBtBytes + 1, '#');
  EXPECT_EQ(FromBinaryCode(huge), ErrorCode::kTooLarge);
}

/// Node bits of a complete tree: every node down to depth `inner_depth` has 8 inner children,
/// the nodes at that depth 8 free leaves.
void AppendCompleteTree(std::string& bits, int depth, int inner_depth) {
  if (depth == inner_depth) {
    bits += std::string("\x55\x55", 2);
    return;
  }
  bits += std::string("\xff\xff", 2);
  for (int child = 0; child < 8; ++child) AppendCompleteTree(bits, depth + 1, inner_depth);
}

TEST(Binary, RefusesTreesThatWouldTakeTooMuchMemory) {
  std::string bits;  // 2.4 million records (4.8 MB) declaring 19 million nodes
  AppendCompleteTree(bits, 0, 7);
  ASSERT_LT(bits.size(), map_internal::kMaxBtBytes);
  EXPECT_EQ(FromBinaryCode(Bt(1000, bits)), ErrorCode::kTooLarge);
  std::string small;  // the same shape 3 levels deep is fine
  AppendCompleteTree(small, 0, 3);
  auto map = OccupancyMap::FromBinary({}, Bt(1 + 8 + 64 + 512 + 4096, small));
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  EXPECT_EQ((*map)->Query({1, 2, 3}).state, State::kFree);
}

TEST(Binary, PrunedOccupiedLeavesListEachVoxel) {
  // A plain OcTree with a saturated, aligned 2x2x2 block: it prunes to one leaf.
  octomap::OcTree tree(0.05);
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy)
      for (int dz = 0; dz < 2; ++dz) {
        tree.setNodeValue(octomap::OcTreeKey(40000 + dx, 40000 + dy, 40000 + dz),
                          tree.getClampingThresMaxLog());
      }
  tree.prune();
  ASSERT_EQ(tree.getNumLeafNodes(), 1u);
  std::ostringstream out;
  ASSERT_TRUE(tree.writeBinaryConst(out));
  auto map = OccupancyMap::FromBinary({}, out.str());
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  const std::vector<Eigen::Vector3f> voxels = (*map)->OccupiedVoxels(100);
  ASSERT_EQ(voxels.size(), 8u);
  for (const Eigen::Vector3f& v : voxels) {
    octomap::OcTreeKey key;
    ASSERT_TRUE(tree.coordToKeyChecked(octomap::point3d(v.x(), v.y(), v.z()), key));
    EXPECT_GE(key[0], 40000);
    EXPECT_LE(key[0], 40001);
    EXPECT_GE(key[2], 40000);
    EXPECT_LE(key[2], 40001);
    EXPECT_EQ((*map)->Query(v).state, State::kOccupied);
  }
  EXPECT_EQ((*map)->OccupiedVoxels(3).size(), 3u);
}

}  // namespace
}  // namespace affmap
