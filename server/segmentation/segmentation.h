// Segmentation of one view into smooth surface patches (region growing on normals and
// curvature, as the paper does), with a fast path for organised clouds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/cloud.h"
#include "core/status.h"

namespace affmap {

/// Parameters of region growing; every length in metres, every angle in degrees.
struct SegmentationConfig {
  /// Organised path: one cell per grid_step x grid_step pixels is segmented, the other pixels
  /// join the segment of their cell when close enough. 1 segments every pixel.
  int grid_step_px = 2;
  /// Neighbours join a region when their normals differ by less than this.
  double smoothness_angle_deg = 7.0;
  /// Points whose curvature (lambda_min / trace) is above this join a region but do not grow it.
  double curvature_threshold = 0.05;
  /// Two neighbouring points are connected when closer than
  /// base_distance_m + depth_distance_per_m2 * depth^2 (Kinect noise grows with depth squared).
  double neighbour_base_distance_m = 0.015;
  double neighbour_distance_per_depth2 = 0.010;
  /// Regions with fewer points (cells on the organised path) are dissolved.
  int min_segment_points = 12;
  /// Dissolved points are re-grouped by distance alone; groups at least this big become
  /// segments (small curved objects: cans, mugs, bottle necks). 0 disables it.
  int min_residual_points = 12;
  /// Organised path: a regrouped component stops growing at this distance from its first cell,
  /// so the touching legs and edges of two objects need not become one segment; the cells left
  /// out seed components of their own (dropped, like any, below min_residual_points). 0 leaves
  /// components unbounded; without the regroup (min_residual_points 0) it has no effect.
  double max_residual_radius_m = 0.0;
  /// Unorganised path: neighbours per point for normals and for growing.
  int unorganised_neighbours = 30;
  /// Organised path: threads for the per-cell normals and the pixel assignment (blocks of
  /// rows; the result does not depend on the count). 1 stays on the caller's thread.
  int threads = 2;

  /// Checks every value is in range; names the first that is not.
  Status Validate() const;
};

/// The segmentation of one cloud: a segment id per point (-1 where none) and, per segment, the
/// points that represent it (every point, or one per grid cell on the organised path).
struct Segmentation {
  std::vector<int32_t> point_segment;                  ///< one per cloud point, in cloud order
  std::vector<std::vector<uint32_t>> segment_samples;  ///< per segment: sample point indices
  std::vector<uint32_t> segment_point_counts;          ///< per segment: all its points
  std::vector<Eigen::Vector3f> normals_sensor;         ///< per cloud point; NaN where not computed
  int num_segments() const { return static_cast<int>(segment_samples.size()); }
};

/// Segments an organised cloud (width x height grid, sensor frame) with image-space neighbours.
Result<Segmentation> SegmentOrganised(const Cloud& cloud_sensor, const SegmentationConfig& config);
/// Segments any cloud with PCL's NormalEstimation and RegionGrowing (k nearest neighbours).
Result<Segmentation> SegmentWithPcl(const Cloud& cloud_sensor, const SegmentationConfig& config);
/// The organised path for organised clouds, PCL's otherwise.
Result<Segmentation> SegmentCloud(const Cloud& cloud_sensor, const SegmentationConfig& config);

}  // namespace affmap
