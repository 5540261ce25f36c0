// An OcTree that applies a whole scan's voxel updates in one walk down the tree. Private to
// module map.
#pragma once

#include <octomap/OcTree.h>

#include <span>

#include "map/morton_voxel_set.h"

namespace affmap::map_internal {

/// octomap::OcTree plus a batch update; it reads, writes and answers as an OcTree.
class BatchOcTree : public octomap::OcTree {
 public:
  /// An empty tree with leaves of resolution_m.
  explicit BatchOcTree(double resolution_m) : octomap::OcTree(resolution_m) {}

  /// Applies updates sorted by Morton code, each voxel at most once: the leaf values come out
  /// as updateNode(key, occupied) would leave them key by key (log-odds with clamping, the
  /// early abort on saturated pruned leaves, pruning). One descent per subtree instead of one
  /// (two, with the early-abort search) per key.
  void ApplyUpdates(std::span<const VoxelUpdate> updates);

 private:
  void UpdateRecurs(octomap::OcTreeNode* node, bool node_just_created, unsigned depth,
                    std::span<const VoxelUpdate> updates);
  /// True when no update would change a saturated leaf (what updateNode's early abort tests).
  bool AllSaturated(const octomap::OcTreeNode* leaf, std::span<const VoxelUpdate> updates) const;
  float LogOddsUpdate(VoxelUpdate update) const {
    return (update & 1) != 0 ? prob_hit_log : prob_miss_log;
  }
};

}  // namespace affmap::map_internal
