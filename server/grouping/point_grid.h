// Spatial hash of segment points for the multi-view merge: finds the stored segments that come
// within a distance of a new segment, looking only at the 27 cells around each of its points.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

namespace affmap {

/// Integer coordinates of a grid cell.
struct GridCell {
  int64_t x = 0;
  int64_t y = 0;
  int64_t z = 0;
  bool operator==(const GridCell&) const = default;
};

/// Hash of a GridCell.
struct GridCellHash {
  std::size_t operator()(const GridCell& cell) const;
};

/// Points grouped by the cell they fall in.
using CellBuckets = std::unordered_map<GridCell, std::vector<Eigen::Vector3f>, GridCellHash>;

/// Points of many segments in cells of one size. Each cell stores its points with one run of
/// consecutive points per segment, so a whole segment can be skipped in one step.
class SegmentPointGrid {
 public:
  /// An empty grid whose cells are proximity_m (> 0) wide, plus a relative 1e-6 so that rounding
  /// can never put two points within proximity_m more than one cell apart.
  explicit SegmentPointGrid(double proximity_m = 0.05);

  /// Forgets every point.
  void Clear();
  /// Indexes the points of segment `segment` (an id chosen by the caller).
  void Insert(int segment, std::span<const Eigen::Vector3f> points_m);

  /// Calls on_near(s) for each indexed segment s that has a point within proximity_m of one of
  /// points_m and for which is_candidate(s) holds. is_candidate is asked before each run of s in
  /// the cells searched, so a caller whose is_candidate turns false after on_near(s) gets one
  /// call per segment and skips the remaining points of s. Adds the number of point-to-point
  /// tests made to *point_pair_checks.
  void ForEachNearSegment(std::span<const Eigen::Vector3f> points_m,
                          const std::function<bool(int)>& is_candidate,
                          const std::function<void(int)>& on_near,
                          int64_t* point_pair_checks) const;

 private:
  /// Consecutive points of one segment in a cell.
  struct Run {
    int segment = 0;
    uint32_t begin = 0;
    uint32_t end = 0;
  };
  /// The points of a cell and the runs that own them.
  struct Cell {
    std::vector<Eigen::Vector3f> points_m;
    std::vector<Run> runs;
  };

  GridCell CellOf(const Eigen::Vector3f& point_m) const;
  CellBuckets Bucket(std::span<const Eigen::Vector3f> points_m) const;
  /// ForEachNearSegment restricted to the stored runs of one cell.
  void SearchCell(const Cell& cell, std::span<const Eigen::Vector3f> own_points_m,
                  const std::function<bool(int)>& is_candidate,
                  const std::function<void(int)>& on_near, int64_t* point_pair_checks) const;

  double proximity_m_;
  double cell_size_m_;
  std::unordered_map<GridCell, Cell, GridCellHash> cells_;
};

}  // namespace affmap
