// Ray casting of one scan into the sets of free and occupied voxels, without touching a tree.
// Private to module map. Gives the same sets as OcTree::computeDiscreteUpdate (end points
// snapped to their voxel centres, one ray per end voxel), for finite in-space points.
#pragma once

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "map/morton_voxel_set.h"

namespace affmap::map_internal {

/// The key of a point, or false when it is not finite or outside the key space (checked
/// before any conversion: OctoMap's own conversion is undefined for huge values).
bool KeyOfPoint(const octomap::OcTree& key_space, const octomap::point3d& point,
                octomap::OcTreeKey& key);

/// What one scan changes.
struct ScanUpdate {
  std::vector<VoxelUpdate> updates;  ///< sorted by Morton code; occupied wins over free
  size_t points_used = 0;            ///< finite points inside the key space
};

/// Casts a ray from origin_map to each end voxel of the points; beams longer than max_range_m
/// are cut to that length and give free space only. key_space is only read (its key maths),
/// so it must not be modified meanwhile; origin_map must be inside the key space.
ScanUpdate CastScan(const octomap::OcTree& key_space, std::span<const Eigen::Vector3f> points_map,
                    const octomap::point3d& origin_map, double max_range_m, int num_threads);

}  // namespace affmap::map_internal
