#include "grouping/kmeans_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <vector>

namespace affmap {
namespace {

using Group = std::vector<int64_t>;

const LabelProbabilities kFloor = {0, 0, 0, 0, 0, 0};
const LabelProbabilities kBox = {1, 1, 1, 1, 1, 0.1f};
const LabelProbabilities kUnsure = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};

/// Keys as view * 100000 + segment.
const Group kFloorIds = {0, 1, 2};
const Group kBoxIds = {100000, 100001, 100002};
const Group kUnsureIds = {200000, 200001};

struct Members {
  std::vector<LabelProbabilities> labels;
  std::vector<int64_t> ids;
};

/// 3 floor-like, 3 box-like and 2 uncertain vectors, interleaved.
Members HandMadeSet() {
  Members set;
  const auto add = [&](const LabelProbabilities& label, int64_t id) {
    set.labels.push_back(label);
    set.ids.push_back(id);
  };
  add(kFloor, 0), add(kBox, 100000), add(kUnsure, 200000), add(kFloor, 1);
  add(kBox, 100001), add(kUnsure, 200001), add(kBox, 100002), add(kFloor, 2);
  return set;
}

Members RandomSet(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  Members set;
  for (int i = 0; i < count; ++i) {
    LabelProbabilities label;
    for (float& p : label) p = uniform(rng);
    set.labels.push_back(label);
    set.ids.push_back(1000 + 7 * i);
  }
  return set;
}

KMeansTree Build(const Members& set, const KMeansTreeOptions& options = {}) {
  Result<KMeansTree> tree = BuildKMeansTree(set.labels, set.ids, options);
  EXPECT_TRUE(tree.ok()) << tree.status().ToString();
  return tree.ok() ? std::move(tree).value() : KMeansTree();
}

/// Groups with sorted members, sorted by first member.
std::set<Group> Normalised(std::vector<Group> groups) {
  for (Group& group : groups) std::sort(group.begin(), group.end());
  return {groups.begin(), groups.end()};
}

Group Joined(const Group& a, const Group& b) {
  Group joined = a;
  joined.insert(joined.end(), b.begin(), b.end());
  std::sort(joined.begin(), joined.end());
  return joined;
}

std::vector<Group> LeafGroups(const KMeansTree& tree) {
  std::vector<Group> groups;
  for (const int id : tree.Leaves()) groups.push_back(tree.node(id).members);
  return groups;
}

TEST(KMeansTree, HandMadeSetSplitsIntoFloorBoxAndUncertain) {
  for (uint64_t seed = 0; seed < 20; ++seed) {
    KMeansTreeOptions options;
    options.seed = seed;
    const KMeansTree tree = Build(HandMadeSet(), options);
    EXPECT_EQ(Normalised(LeafGroups(tree)), (std::set<Group>{kFloorIds, kBoxIds, kUnsureIds}))
        << "seed " << seed;
    EXPECT_EQ(tree.Depth(), 2);
    EXPECT_EQ(tree.nodes().size(), 5u);
  }
}

TEST(KMeansTree, DepthPartitions) {
  const KMeansTree tree = Build(HandMadeSet());
  EXPECT_EQ(Normalised(tree.PartitionAtDepth(0)),
            (std::set<Group>{Joined(Joined(kFloorIds, kBoxIds), kUnsureIds)}));
  // The uncertain vectors are slightly closer to the boxes (1.19) than to the floor (1.22), but
  // which group 2-means peels off first depends on the two random seeds.
  const std::set<Group> depth1 = Normalised(tree.PartitionAtDepth(1));
  const std::set<Group> floor_first = {kFloorIds, Joined(kBoxIds, kUnsureIds)};
  const std::set<Group> box_first = {kBoxIds, Joined(kFloorIds, kUnsureIds)};
  EXPECT_TRUE(depth1 == floor_first || depth1 == box_first);
  const std::set<Group> leaves = {kFloorIds, kBoxIds, kUnsureIds};
  EXPECT_EQ(Normalised(tree.PartitionAtDepth(2)), leaves);
  EXPECT_EQ(Normalised(tree.PartitionAtDepth(7)), leaves);
  // A depth-1 leaf stays in the deeper partitions.
  EXPECT_EQ(tree.NodesAtDepth(2).size(), 3u);
}

TEST(KMeansTree, NodesHaveCentroidsAndEntropiesByHand) {
  const KMeansTree tree = Build(HandMadeSet());
  const KMeansNode& root = tree.node(0);
  EXPECT_EQ(root.parent, -1);
  EXPECT_EQ(root.depth, 0);
  for (int l = 0; l < 5; ++l) EXPECT_FLOAT_EQ(root.centroid[l], 0.5f);
  EXPECT_FLOAT_EQ(root.centroid[5], (0.3f + 1.0f) / 8);
  EXPECT_NEAR(root.entropy, LabelEntropy(root.centroid), 1e-12);
  const double q = root.centroid[5];
  EXPECT_NEAR(root.entropy, 5 * std::log(2.0) - q * std::log(q) - (1 - q) * std::log(1 - q), 1e-9);
  for (const KMeansNode& node : tree.nodes()) {
    for (const int child : node.children) {
      EXPECT_EQ(tree.node(child).parent, node.id);
      EXPECT_EQ(tree.node(child).depth, node.depth + 1);
    }
  }
}

TEST(KMeansTree, LowestEntropyLeavesAndPaths) {
  const KMeansTree tree = Build(HandMadeSet());
  const std::vector<int> lowest = tree.LowestEntropyLeaves();
  ASSERT_EQ(lowest.size(), 3u);
  EXPECT_EQ(Normalised({tree.node(lowest[0]).members}), (std::set<Group>{kFloorIds}));
  EXPECT_EQ(Normalised({tree.node(lowest[1]).members}), (std::set<Group>{kBoxIds}));
  EXPECT_EQ(tree.node(lowest[0]).entropy, 0.0);
  EXPECT_NEAR(tree.node(lowest[1]).entropy, 0.325083, 1e-6);  // H(0.1)
  EXPECT_NEAR(tree.node(lowest[2]).entropy, 6 * std::log(2.0), 1e-9);
  EXPECT_EQ(tree.LowestEntropyLeaves(1), std::vector<int>{lowest[0]});

  // Fig. 8b: along the path of a box segment, the entropy falls at every split.
  const std::vector<double> path = tree.EntropyPathOf(100001);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_GT(path[0], path[1]);
  EXPECT_GT(path[1], path[2]);
  EXPECT_TRUE(tree.EntropyPathOf(42).empty());
}

TEST(KMeansTree, MeanEntropyPerDepth) {
  const KMeansTree tree = Build(HandMadeSet());
  const std::vector<double> means = tree.MeanEntropyPerDepth();
  ASSERT_EQ(means.size(), 3u);
  EXPECT_NEAR(means[0], tree.node(0).entropy, 1e-12);
  EXPECT_NEAR(means[2], (0.0 + 0.325083 + 6 * std::log(2.0)) / 3, 1e-6);
}

TEST(KMeansTree, EveryChildLowerRefusesTheUncertainSplit) {
  KMeansTreeOptions options;
  options.split_rule = SplitRule::kEveryChildLower;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    options.seed = seed;
    const KMeansTree tree = Build(HandMadeSet(), options);
    // Separating the uncertain vectors raises that child's entropy above its parent's.
    EXPECT_EQ(tree.Leaves().size(), 2u);
    EXPECT_EQ(tree.Depth(), 1);
  }
}

TEST(KMeansTree, PaperFormFindsTheSameGroups) {
  KMeansTreeOptions options;
  options.entropy_form = EntropyForm::kPaper;
  const KMeansTree tree = Build(HandMadeSet(), options);
  EXPECT_EQ(Normalised(LeafGroups(tree)), (std::set<Group>{kFloorIds, kBoxIds, kUnsureIds}));
  EXPECT_NEAR(tree.node(0).entropy, LabelEntropy(tree.node(0).centroid, EntropyForm::kPaper),
              1e-12);
}

TEST(KMeansTree, SameSeedSameTreeOtherSeedsDiffer) {
  const Members set = RandomSet(200, 5);
  KMeansTreeOptions options;
  options.seed = 1234;
  const nlohmann::json first = KMeansTreeToJson(Build(set, options));
  EXPECT_EQ(KMeansTreeToJson(Build(set, options)), first);
  bool some_differ = false;
  for (uint64_t seed = 0; seed < 10 && !some_differ; ++seed) {
    options.seed = seed;
    some_differ = KMeansTreeToJson(Build(set, options)) != first;
  }
  EXPECT_TRUE(some_differ);
}

TEST(KMeansTree, EveryDepthPartitionsAllMembers) {
  const Members set = RandomSet(150, 9);
  const KMeansTree tree = Build(set);
  const std::set<int64_t> all(set.ids.begin(), set.ids.end());
  for (int depth = 0; depth <= tree.Depth() + 1; ++depth) {
    std::multiset<int64_t> seen;
    for (const Group& group : tree.PartitionAtDepth(depth)) seen.insert(group.begin(), group.end());
    EXPECT_EQ(seen.size(), all.size()) << "depth " << depth;
    EXPECT_EQ(std::set<int64_t>(seen.begin(), seen.end()), all) << "depth " << depth;
  }
  EXPECT_EQ(tree.MeanEntropyPerDepth().size(), static_cast<std::size_t>(tree.Depth() + 1));
}

TEST(KMeansTree, AnyChildLowerSplitsDistinctVectorsDownToSingletons) {
  // Entropy is concave, so some child is always below its parent (see SplitRule).
  const Members set = RandomSet(60, 3);
  KMeansTreeOptions options;
  options.max_depth = 100;
  const KMeansTree tree = Build(set, options);
  for (const int id : tree.Leaves()) EXPECT_EQ(tree.node(id).members.size(), 1u);
}

TEST(KMeansTree, DepthAndSizeLimits) {
  const Members set = RandomSet(100, 4);
  KMeansTreeOptions options;
  options.max_depth = 2;
  EXPECT_EQ(Build(set, options).Depth(), 2);
  options.max_depth = 0;
  EXPECT_EQ(Build(set, options).nodes().size(), 1u);
  options.max_depth = 100;
  options.min_node_size = 10;
  const KMeansTree limited = Build(set, options);
  for (const KMeansNode& node : limited.nodes()) {
    if (!node.children.empty()) {
      EXPECT_GE(node.members.size(), 10u);
    }
  }
}

TEST(KMeansTree, IdenticalSingleAndEmptySetsAreLeaves) {
  Members same;
  for (int i = 0; i < 5; ++i) same.labels.push_back(kBox), same.ids.push_back(i);
  EXPECT_EQ(Build(same).nodes().size(), 1u);
  Members one;
  one.labels = {kBox};
  one.ids = {9};
  const KMeansTree single = Build(one);
  ASSERT_EQ(single.Leaves(), std::vector<int>{0});
  EXPECT_EQ(single.node(0).members, Group{9});
  const KMeansTree empty = Build(Members{});
  EXPECT_EQ(empty.Depth(), -1);
  EXPECT_TRUE(empty.Leaves().empty());
  EXPECT_TRUE(empty.MeanEntropyPerDepth().empty());
  EXPECT_TRUE(empty.EntropyPathOf(0).empty());
}

TEST(KMeansTree, RejectsBadInput) {
  const Members set = HandMadeSet();
  const std::vector<int64_t> short_ids(set.ids.begin(), set.ids.end() - 1);
  EXPECT_EQ(BuildKMeansTree(set.labels, short_ids).status().code(), ErrorCode::kInvalidArgument);
  std::vector<int64_t> repeated = set.ids;
  repeated[1] = repeated[0];
  EXPECT_EQ(BuildKMeansTree(set.labels, repeated).status().code(), ErrorCode::kInvalidArgument);
  std::vector<LabelProbabilities> with_nan = set.labels;
  with_nan[3][2] = std::nanf("");
  EXPECT_EQ(BuildKMeansTree(with_nan, set.ids).status().code(), ErrorCode::kInvalidValue);
  KMeansTreeOptions options;
  options.max_iterations = 0;
  EXPECT_EQ(BuildKMeansTree(set.labels, set.ids, options).status().code(),
            ErrorCode::kInvalidValue);
  options = {};
  options.convergence_threshold = -1;
  EXPECT_EQ(BuildKMeansTree(set.labels, set.ids, options).status().code(),
            ErrorCode::kInvalidValue);
}

TEST(KMeansTree, JsonExport) {
  const KMeansTree tree = Build(HandMadeSet());
  const nlohmann::json json = KMeansTreeToJson(tree);
  EXPECT_EQ(json["entropy_form"], "bernoulli");
  EXPECT_EQ(json["depth"], 2);
  ASSERT_EQ(json["nodes"].size(), 5u);
  const nlohmann::json& root = json["nodes"][0];
  EXPECT_EQ(root["parent"], -1);
  EXPECT_EQ(root["members"].size(), 8u);
  EXPECT_EQ(root["children"].size(), 2u);
  EXPECT_FALSE(root["leaf"].get<bool>());
  EXPECT_NEAR(root["centroid"]["liftable"].get<double>(), 0.5, 1e-7);
  EXPECT_EQ(json["mean_entropy_per_depth"].size(), 3u);
}

}  // namespace
}  // namespace affmap
