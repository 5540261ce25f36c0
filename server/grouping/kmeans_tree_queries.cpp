// KMeansTree: the segmentations and entropies read off a built tree.
#include <algorithm>

#include "grouping/kmeans_tree.h"

namespace affmap {

KMeansTree::KMeansTree(std::vector<KMeansNode> nodes, EntropyForm form)
    : nodes_(std::move(nodes)), form_(form) {}

int KMeansTree::Depth() const {
  int depth = -1;
  for (const KMeansNode& node : nodes_) depth = std::max(depth, node.depth);
  return depth;
}

std::vector<int> KMeansTree::NodesAtDepth(int depth) const {
  std::vector<int> ids;
  for (const KMeansNode& node : nodes_) {
    const bool shallower_leaf = node.children.empty() && node.depth < depth;
    if (node.depth == depth || shallower_leaf) ids.push_back(node.id);
  }
  return ids;
}

std::vector<std::vector<int64_t>> KMeansTree::PartitionAtDepth(int depth) const {
  std::vector<std::vector<int64_t>> groups;
  for (const int id : NodesAtDepth(depth)) groups.push_back(nodes_[id].members);
  return groups;
}

std::vector<int> KMeansTree::Leaves() const {
  std::vector<int> ids;
  for (const KMeansNode& node : nodes_) {
    if (node.children.empty()) ids.push_back(node.id);
  }
  return ids;
}

std::vector<int> KMeansTree::LowestEntropyLeaves(std::size_t count) const {
  std::vector<int> ids = Leaves();
  std::stable_sort(ids.begin(), ids.end(),
                   [this](int a, int b) { return nodes_[a].entropy < nodes_[b].entropy; });
  if (count > 0 && ids.size() > count) ids.resize(count);
  return ids;
}

std::vector<double> KMeansTree::MeanEntropyPerDepth() const {
  std::vector<double> means;
  for (int depth = 0; depth <= Depth(); ++depth) {
    const std::vector<int> ids = NodesAtDepth(depth);
    double sum = 0.0;
    for (const int id : ids) sum += nodes_[id].entropy;
    means.push_back(sum / static_cast<double>(ids.size()));
  }
  return means;
}

std::vector<double> KMeansTree::EntropyPathOf(int64_t member_id) const {
  std::vector<double> path;
  if (nodes_.empty()) return path;
  const auto holds = [&](int id) {
    const std::vector<int64_t>& members = nodes_[id].members;
    return std::find(members.begin(), members.end(), member_id) != members.end();
  };
  int id = 0;
  if (!holds(id)) return path;
  while (true) {
    path.push_back(nodes_[id].entropy);
    const std::vector<int>& children = nodes_[id].children;
    if (children.empty()) break;
    id = holds(children[0]) ? children[0] : children[1];
  }
  return path;
}

}  // namespace affmap
