// BuildKMeansTree: Algorithm 1, breadth first.
#include "grouping/kmeans_tree.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <unordered_set>

#include "grouping/two_means.h"

namespace affmap {
namespace {

/// SplitMix64 finaliser: spreads (seed, node id) over the generator's seed space.
uint64_t MixSeed(uint64_t seed, uint64_t node_id) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (node_id + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform index in [0, count) by rejection, identical on every standard library.
int UniformIndex(std::mt19937_64& rng, std::size_t count) {
  const uint64_t limit = std::mt19937_64::max() - std::mt19937_64::max() % count;
  uint64_t draw = rng();
  while (draw >= limit) draw = rng();
  return static_cast<int>(draw % count);
}

Status ValidateOptions(const KMeansTreeOptions& options) {
  if (!(options.convergence_threshold >= 0.0) || !std::isfinite(options.convergence_threshold)) {
    return {ErrorCode::kInvalidValue, "convergence_threshold must be finite and >= 0"};
  }
  if (options.max_iterations < 1) return {ErrorCode::kInvalidValue, "max_iterations must be >= 1"};
  if (options.max_depth < 0) return {ErrorCode::kInvalidValue, "max_depth must be >= 0"};
  return Status::Ok();
}

Status ValidateInputs(std::span<const LabelProbabilities> labels,
                      std::span<const int64_t> member_ids) {
  if (labels.size() != member_ids.size()) {
    return {ErrorCode::kInvalidArgument, std::to_string(labels.size()) + " label vectors but " +
                                             std::to_string(member_ids.size()) + " member ids"};
  }
  std::unordered_set<int64_t> seen;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!seen.insert(member_ids[i]).second) {
      return {ErrorCode::kInvalidArgument,
              "member id " + std::to_string(member_ids[i]) + " appears more than once"};
    }
    for (const float p : labels[i]) {
      if (!std::isfinite(p)) {
        return {ErrorCode::kInvalidValue,
                "member " + std::to_string(member_ids[i]) + " has a non-finite probability"};
      }
    }
  }
  return Status::Ok();
}

/// Builds the tree; holds the inputs and the member indices of each node.
class TreeBuilder {
 public:
  TreeBuilder(std::span<const LabelProbabilities> labels, std::span<const int64_t> member_ids,
              const KMeansTreeOptions& options)
      : member_ids_(member_ids), options_(options) {
    vectors_.reserve(labels.size());
    for (const LabelProbabilities& label : labels) {
      vectors_.push_back(
          Eigen::Map<const Eigen::Matrix<float, kNumLabels, 1>>(label.data()).cast<double>());
    }
  }

  /// Splits breadth first from the root; node ids follow creation order.
  std::vector<KMeansNode> Build() {
    std::vector<int> all(vectors_.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    AddNode(-1, 0, std::move(all));
    for (std::size_t id = 0; id < nodes_.size(); ++id) TrySplit(static_cast<int>(id));
    return std::move(nodes_);
  }

 private:
  /// Appends a node holding these member indices and returns its id.
  int AddNode(int parent, int depth, std::vector<int> indices) {
    KMeansNode node;
    node.id = static_cast<int>(nodes_.size());
    node.parent = parent;
    node.depth = depth;
    node.centroid = Centroid(indices);
    node.entropy = LabelEntropy(node.centroid, options_.entropy_form);
    for (const int index : indices) node.members.push_back(member_ids_[index]);
    nodes_.push_back(std::move(node));
    indices_.push_back(std::move(indices));
    return nodes_.back().id;
  }

  LabelProbabilities Centroid(const std::vector<int>& indices) const {
    LabelVector sum = LabelVector::Zero();
    for (const int index : indices) sum += vectors_[index];
    const LabelVector mean = sum / static_cast<double>(indices.size());
    LabelProbabilities centroid;
    for (int l = 0; l < kNumLabels; ++l) centroid[l] = static_cast<float>(mean[l]);
    return centroid;
  }

  /// Positions (within indices) of the members whose vector differs from the one at position.
  std::vector<int> DifferentFrom(const std::vector<int>& indices, int position) const {
    std::vector<int> different;
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (vectors_[indices[i]] != vectors_[indices[position]]) {
        different.push_back(static_cast<int>(i));
      }
    }
    return different;
  }

  bool IsTooSmallOrDeep(const KMeansNode& node) const {
    const std::size_t min_size = static_cast<std::size_t>(std::max(2, options_.min_node_size));
    return node.members.size() < min_size || node.depth >= options_.max_depth;
  }

  bool KeepsSplit(double parent, double first, double second) const {
    if (options_.split_rule == SplitRule::kEveryChildLower) {
      return first < parent && second < parent;
    }
    return first < parent || second < parent;
  }

  /// Algorithm 1 lines 2-16 for one node: split, then keep the children or make it a leaf.
  void TrySplit(int id) {
    if (IsTooSmallOrDeep(nodes_[id])) return;
    const std::vector<int>& indices = indices_[id];
    std::mt19937_64 rng(MixSeed(options_.seed, static_cast<uint64_t>(id)));
    const int first_seed = UniformIndex(rng, indices.size());
    const std::vector<int> candidates = DifferentFrom(indices, first_seed);
    if (candidates.empty()) return;  // identical members
    const int second_seed = candidates[UniformIndex(rng, candidates.size())];

    std::vector<LabelVector> points;
    points.reserve(indices.size());
    for (const int index : indices) points.push_back(vectors_[index]);
    const std::vector<uint8_t> clusters = TwoMeans(
        points, first_seed, second_seed, {options_.convergence_threshold, options_.max_iterations});

    std::array<std::vector<int>, 2> parts;
    for (std::size_t i = 0; i < indices.size(); ++i) parts[clusters[i]].push_back(indices[i]);
    const std::array<LabelProbabilities, 2> centroids = {Centroid(parts[0]), Centroid(parts[1])};
    const double parent_entropy = nodes_[id].entropy;
    if (!KeepsSplit(parent_entropy, LabelEntropy(centroids[0], options_.entropy_form),
                    LabelEntropy(centroids[1], options_.entropy_form))) {
      return;
    }
    const int depth = nodes_[id].depth + 1;
    const int first_child = AddNode(id, depth, std::move(parts[0]));
    const int second_child = AddNode(id, depth, std::move(parts[1]));
    nodes_[id].children = {first_child, second_child};
  }

  std::vector<LabelVector> vectors_;
  std::span<const int64_t> member_ids_;
  KMeansTreeOptions options_;
  std::vector<KMeansNode> nodes_;
  std::vector<std::vector<int>> indices_;  ///< member indices of each node
};

}  // namespace

Result<KMeansTree> BuildKMeansTree(std::span<const LabelProbabilities> labels,
                                   std::span<const int64_t> member_ids,
                                   const KMeansTreeOptions& options) {
  if (Status status = ValidateOptions(options); !status.ok()) return status;
  if (Status status = ValidateInputs(labels, member_ids); !status.ok()) return status;
  if (labels.empty()) return KMeansTree({}, options.entropy_form);
  return KMeansTree(TreeBuilder(labels, member_ids, options).Build(), options.entropy_form);
}

}  // namespace affmap
