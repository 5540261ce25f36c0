// Geometry shared by the feature plugins: per-segment statistics, a voxel index over the
// segments of a view, and neighbouring segments by shortest distance. Base frame throughout.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sdk/affmap_plugin.h"

namespace affmap::plugins {

/// Shape statistics of one segment's points.
struct SegmentStats {
  int num_points = 0;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  Eigen::Vector3f eigenvalues = Eigen::Vector3f::Zero();       ///< covariance, descending (m^2)
  Eigen::Matrix3f eigenvectors = Eigen::Matrix3f::Identity();  ///< columns match eigenvalues
  Eigen::Vector3f pca_normal =
      Eigen::Vector3f::UnitZ();  ///< smallest eigenvector, facing the sensor
  Eigen::Vector3f mean_normal =
      Eigen::Vector3f::UnitZ();                   ///< mean of point normals (unit), or pca_normal
  Eigen::Vector3f min = Eigen::Vector3f::Zero();  ///< axis-aligned bounds
  Eigen::Vector3f max = Eigen::Vector3f::Zero();

  /// Extent along the second principal axis, sqrt(12 lambda_1): a part's width (metres).
  float width_m() const;
  /// True when the points' variance across the best-fit plane is under a tenth of that along
  /// its narrower side.
  bool planar() const;
  /// True for a planar patch whose normal is within acos(min_abs_nz) of vertical.
  bool horizontal(float min_abs_nz = 0.85f) const;
  /// True for a planar patch whose normal is within asin(max_abs_nz) of horizontal (about 11
  /// degrees by default): a wall, a box's side.
  bool vertical_plane(float max_abs_nz = 0.2f) const;
};

/// Points of segment s: view.segment_points[view.segment_offsets[s] .. [s+1]).
Eigen::Vector3f SegmentPoint(const affmap_segmented_view& view, uint32_t index);

/// The view's sensor origin in the base frame (metres); the base frame's origin when the view
/// gives none.
Eigen::Vector3f SensorOriginBase(const affmap_segmented_view& view);

/// Statistics of every segment of the view.
std::vector<SegmentStats> ComputeSegmentStats(const affmap_segmented_view& view);

/// Integer voxel coordinates packed into one key (21 bits per axis). Inline: the context
/// features look keys up millions of times per view.
inline int64_t VoxelKey(int x, int y, int z) {
  constexpr int64_t kOffset = 1 << 20, kMask = (1 << 21) - 1;
  return (((x + kOffset) & kMask) << 42) | (((y + kOffset) & kMask) << 21) |
         ((z + kOffset) & kMask);
}
/// The cell of a VoxelKey.
inline Eigen::Vector3i VoxelOfKey(int64_t key) {
  constexpr int64_t kOffset = 1 << 20, kMask = (1 << 21) - 1;
  return Eigen::Vector3i(static_cast<int>(((key >> 42) & kMask) - kOffset),
                         static_cast<int>(((key >> 21) & kMask) - kOffset),
                         static_cast<int>((key & kMask) - kOffset));
}
/// What VoxelKey adds for a cell offset: VoxelKey(x + dx, y + dy, z + dz) equals
/// VoxelKey(x, y, z) + VoxelKeyOffset(dx, dy, dz) while every coordinate stays in its 21 bits, so
/// sorted keys shifted by an offset stay sorted.
inline int64_t VoxelKeyOffset(int dx, int dy, int dz) {
  return int64_t{dx} * (int64_t{1} << 42) + int64_t{dy} * (int64_t{1} << 21) + dz;
}
/// key + offset in modular arithmetic: a key at the edge of its 21 bits (cells some 20 km out)
/// must not overflow; such a shifted key matches no real neighbour, as the masked axes alias.
inline int64_t ShiftedVoxelKey(int64_t key, int64_t offset) {
  return static_cast<int64_t>(static_cast<uint64_t>(key) + static_cast<uint64_t>(offset));
}
/// The voxel of a point at a resolution.
Eigen::Vector3i VoxelOf(const Eigen::Vector3f& p, float resolution_m);

/// One voxel of one segment: the voxel-downsampled form of a view.
struct SegmentVoxel {
  Eigen::Vector3i cell;
  Eigen::Vector3f mean;  ///< mean of the segment's points in the voxel
  uint32_t segment;
};

/// Every (segment, voxel) pair with at least one point, at a resolution.
std::vector<SegmentVoxel> VoxeliseSegments(const affmap_segmented_view& view, float resolution_m);

/// A neighbouring segment and the shortest distance between the two (from voxel means).
struct SegmentNeighbour {
  uint32_t segment;
  float distance_m;
};

/// For each segment, the segments within threshold_m (shortest distance between their voxel
/// means at resolution_m), in increasing segment order. The voxels must come grouped by
/// segment, as VoxeliseSegments makes them.
std::vector<std::vector<SegmentNeighbour>> FindNeighbourSegments(
    const std::vector<SegmentVoxel>& voxels, size_t num_segments, float threshold_m);

}  // namespace affmap::plugins
