// The baseline: the PCL region-growing tutorial pipeline, stage by stage. PCL stays in
// pcl_baseline.cpp; this header shows none of it.
#pragma once

#include <cstddef>
#include <memory>

#include "core/cloud.h"

namespace affmap::bench {

/// The tutorial's parameters.
inline constexpr int kNormalNeighbours = 50;   ///< NormalEstimationOMP k
inline constexpr int kNormalThreads = 2;       ///< NormalEstimationOMP threads
inline constexpr int kGrowNeighbours = 30;     ///< RegionGrowing neighbours
inline constexpr double kSmoothnessDeg = 3.0;  ///< RegionGrowing smoothness threshold
inline constexpr double kCurvature = 1.0;      ///< RegionGrowing curvature threshold
inline constexpr int kMinCluster = 50;         ///< RegionGrowing min cluster size
inline constexpr int kMaxCluster = 1000000;    ///< RegionGrowing max cluster size

/// The tutorial pipeline on one cloud. Normals and region growing run on a dense cloud of the
/// finite points (not on the organised cloud with indices: pcl#6348 makes RegionGrowing read
/// out of bounds with a partial index set in PCL 1.13).
class PclBaseline {
 public:
  /// Copies x y z into a pcl::PointCloud<pcl::PointXYZ>, NaN and organisation kept, as
  /// pcl::io::loadPCDFile would give it.
  explicit PclBaseline(const Cloud& cloud);
  ~PclBaseline();
  PclBaseline(const PclBaseline&) = delete;
  PclBaseline& operator=(const PclBaseline&) = delete;

  /// pcl::removeNaNFromPointCloud into a dense cloud; returns its size.
  size_t RemoveNaN();
  /// NormalEstimationOMP (k = 50, 2 threads) of the finite points; call RemoveNaN first.
  void EstimateNormals();
  /// RegionGrowing of the finite points with their normals; returns the number of clusters.
  /// Call EstimateNormals first.
  size_t GrowRegions();
  /// The three stages, with one k-d tree shared by normals and growing as in the tutorial;
  /// returns the number of clusters.
  size_t RunFrame();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace affmap::bench
