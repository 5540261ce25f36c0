// The paper's Algorithm 1: iterative 2-means clustering of label vectors for entropy
// minimisation (section IV), as a binary tree whose depths are successive segmentations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <vector>

#include "core/labels.h"
#include "core/status.h"
#include "grouping/entropy.h"

namespace affmap {

/// When a 2-means split of a node is kept.
///
/// The entropy of a set is the entropy of its centroid, and the parent centroid is the
/// member-weighted mean of the two child centroids. Both entropy forms are strictly concave, so
/// (Jensen) H(parent) > min(H(child 1), H(child 2)) whenever the child centroids differ:
/// kAnyChildLower therefore keeps every split of distinct vectors and the tree ends only at
/// identical members, min_node_size or max_depth. kEveryChildLower can refuse a split, as the
/// paper reports for its two tables in VI-B.
enum class SplitRule {
  kAnyChildLower,    ///< keep when H(S) > H(S^1) or H(S) > H(S^2) (Fig. 6 caption); default
  kEveryChildLower,  ///< keep only when H(S) > H(S^1) and H(S) > H(S^2)
};

/// Parameters of BuildKMeansTree.
struct KMeansTreeOptions {
  uint64_t seed = 1;  ///< seeds the random choice of the two initial means
  /// d_th of Algorithm 1: 2-means stops once, in each of the two clusters, the mean squared
  /// Euclidean distance of the members to their mean is <= this. 0: run until no member moves.
  double convergence_threshold = 0.0;
  int max_iterations = 100;  ///< at most this many assign/update rounds per split (>= 1)
  int max_depth = 16;        ///< nodes at this depth (root: 0) are leaves (>= 0)
  int min_node_size = 2;     ///< nodes with fewer members are leaves (values below 2 act as 2)
  EntropyForm entropy_form = EntropyForm::kBernoulli;  ///< form of every node entropy
  SplitRule split_rule = SplitRule::kAnyChildLower;    ///< when a split is kept
};

/// One set S of Algorithm 1.
struct KMeansNode {
  int id = 0;                     ///< index in KMeansTree::nodes(); ids grow depth by depth
  int parent = -1;                ///< parent node id, -1 for the root
  int depth = 0;                  ///< 0 for the root
  std::vector<int64_t> members;   ///< member ids, in input order
  LabelProbabilities centroid{};  ///< mean label vector of the members
  double entropy = 0.0;           ///< LabelEntropy(centroid, form)
  std::vector<int> children;      ///< none (leaf) or two node ids
};

/// The result of Algorithm 1. Every query works on node ids (indices into nodes()).
class KMeansTree {
 public:
  /// An empty tree (no members).
  KMeansTree() = default;
  /// A tree made of these nodes; node i must have id i and node 0 must be the root.
  KMeansTree(std::vector<KMeansNode> nodes, EntropyForm form);

  /// All nodes, parents before children, depth by depth.
  const std::vector<KMeansNode>& nodes() const { return nodes_; }
  /// The node with this id (must exist).
  const KMeansNode& node(int id) const { return nodes_[id]; }
  /// The form all node entropies were computed in.
  EntropyForm entropy_form() const { return form_; }
  /// Depth of the deepest node; -1 for an empty tree.
  int Depth() const;

  /// The segmentation at a depth: the nodes at that depth plus the leaves above it, by id.
  /// Together they hold every member exactly once. Depths beyond Depth() give the leaves.
  std::vector<int> NodesAtDepth(int depth) const;
  /// Members of each node of NodesAtDepth(depth), in the same order.
  std::vector<std::vector<int64_t>> PartitionAtDepth(int depth) const;
  /// All leaves, by id.
  std::vector<int> Leaves() const;
  /// Up to count leaves (0: all), lowest entropy first, ties by id.
  std::vector<int> LowestEntropyLeaves(std::size_t count = 0) const;
  /// For each depth 0..Depth(): the unweighted mean entropy of NodesAtDepth(depth) (Fig. 8b).
  std::vector<double> MeanEntropyPerDepth() const;
  /// Entropy of the node holding member_id at each depth from the root down to its leaf
  /// (Fig. 8b for one segment); empty when the id is not a member.
  std::vector<double> EntropyPathOf(int64_t member_id) const;

 private:
  std::vector<KMeansNode> nodes_;
  EntropyForm form_ = EntropyForm::kBernoulli;
};

/// Runs Algorithm 1 on labels[i] with member id member_ids[i]. Starting from one set of all
/// members, a node is split by 2-means and the split is kept per options.split_rule; each kept
/// child is split again. A node is a leaf when it has fewer than max(2, min_node_size) members,
/// all its label vectors are identical, it is at max_depth, or its split is refused.
/// 2-means: the initial means are two members with different label vectors, drawn from
/// std::mt19937_64 seeded from (options.seed, node id); a member goes to the first mean when
/// strictly closer (squared Euclidean distance), else to the second; means are then updated;
/// this repeats until no member moves, convergence_threshold is met or max_iterations is reached.
/// The same inputs and seed give the same tree. Empty input gives an empty tree.
/// Errors: kInvalidArgument when the sizes differ or an id repeats; kInvalidValue for a
/// non-finite probability or options out of range.
Result<KMeansTree> BuildKMeansTree(std::span<const LabelProbabilities> labels,
                                   std::span<const int64_t> member_ids,
                                   const KMeansTreeOptions& options = {});

/// {"entropy_form": ..., "depth": ..., "mean_entropy_per_depth": [...], "nodes": [{"id",
/// "parent", "depth", "members", "centroid", "entropy", "children", "leaf"}, ...]}; centroids
/// are objects keyed by label name.
nlohmann::json KMeansTreeToJson(const KMeansTree& tree);

}  // namespace affmap
