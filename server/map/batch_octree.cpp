#include "map/batch_octree.h"

namespace affmap::map_internal {
namespace {

/// Child index of an update's voxel below a node whose children are at `level` (0 = leaves).
unsigned ChildIndex(VoxelUpdate update, unsigned level) {
  return static_cast<unsigned>((update >> (1 + 3 * level)) & 7);
}

}  // namespace

void BatchOcTree::ApplyUpdates(std::span<const VoxelUpdate> updates) {
  if (updates.empty()) return;
  bool created_root = false;
  if (root == nullptr) {
    root = new octomap::OcTreeNode();
    ++tree_size;
    created_root = true;
  }
  UpdateRecurs(root, created_root, 0, updates);
}

bool BatchOcTree::AllSaturated(const octomap::OcTreeNode* leaf,
                               std::span<const VoxelUpdate> updates) const {
  const float log_odds = leaf->getLogOdds();
  for (VoxelUpdate update : updates) {
    const float change = LogOddsUpdate(update);
    const bool saturated = (change >= 0 && log_odds >= clamping_thres_max) ||
                           (change <= 0 && log_odds <= clamping_thres_min);
    if (!saturated) return false;
  }
  return true;
}

void BatchOcTree::UpdateRecurs(octomap::OcTreeNode* node, bool node_just_created, unsigned depth,
                               std::span<const VoxelUpdate> updates) {
  if (depth == tree_depth) {  // a voxel: the sets hold each voxel once
    updateNodeLogOdds(node, LogOddsUpdate(updates.front()));
    return;
  }
  // A pruned leaf that every update would leave as it is stays pruned (updateNode's early abort).
  if (!node_just_created && !nodeHasChildren(node) && AllSaturated(node, updates)) return;

  const unsigned level = tree_depth - 1 - depth;
  size_t begin = 0;
  while (begin < updates.size()) {
    const unsigned child = ChildIndex(updates[begin], level);
    size_t end = begin + 1;
    while (end < updates.size() && ChildIndex(updates[end], level) == child) ++end;
    bool created = false;
    if (!nodeChildExists(node, child)) {
      if (!nodeHasChildren(node) && !node_just_created) {
        expandNode(node);  // a pruned leaf: its children take its value
      } else {
        createNodeChild(node, child);
        created = true;
      }
    }
    UpdateRecurs(getNodeChild(node, child), created, depth + 1,
                 updates.subspan(begin, end - begin));
    begin = end;
  }
  if (!pruneNode(node)) node->updateOccupancyChildren();
}

}  // namespace affmap::map_internal
