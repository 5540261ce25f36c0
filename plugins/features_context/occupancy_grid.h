// The voxel grid the object hypotheses are measured on: which segments occupy each cell, the
// occupied cells of each column and row, the pairs of segments in adjacent cells, and where the
// horizontal surfaces lie. Base frame, cells of HypothesisConfig::voxel_m.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "segment_geometry.h"
#include "voxel_index.h"

namespace affmap::plugins {

/// One segment's presence in a voxel: the segment and the mean of its points there.
struct CellEntry {
  uint32_t segment = 0;
  Eigen::Vector3f mean;
};

/// The occupied cells along the rows of one horizontal axis (0: x, 1: y): run indices ordered
/// by the cell's other two coordinates, then along the axis, so that a cell's nearest occupied
/// neighbours along the axis lie next to it in `order`.
struct AxisRows {
  std::vector<uint32_t> order;     ///< run indices, row by row, along the axis
  std::vector<uint32_t> position;  ///< per run index, its place in order
  std::vector<int64_t> row_key;    ///< per place in order, the row (the other two coordinates)
};

/// Which segments occupy each voxel, and where their points lie in it; the occupied cells of
/// each vertical column, bottom up; and those of each row along x and along y.
class OccupancyGrid {
 public:
  /// Indexes the voxels (one per segment and cell, as VoxeliseSegments makes them).
  explicit OccupancyGrid(const std::vector<SegmentVoxel>& voxels);
  /// Every occupied cell's run of entries, in increasing key order.
  auto runs() const { return cells_.runs(); }
  /// A run's entries.
  std::span<const CellEntry> items(const VoxelIndex<CellEntry>::Run& run) const {
    return cells_.items(run);
  }
  /// The indices into runs() of the occupied cells of c's column from c's height up, by
  /// increasing z.
  std::span<const uint32_t> ColumnFrom(const Eigen::Vector3i& c) const;
  /// Calls visit(run index) for each occupied cell of run r's row along `axis` (0: x,
  /// 1: y) that lies 1 to max_steps cells from it in the direction `sign` (+1 or -1), nearest
  /// first.
  template <typename Visit>
  void ForEachAlongRow(uint32_t r, int axis, int sign, int max_steps, Visit&& visit) const {
    const AxisRows& rows = rows_[axis];
    const auto runs = cells_.runs();
    const int64_t row = rows.row_key[rows.position[r]];
    const int from = VoxelOfKey(runs[r].key)[axis];
    const auto last = static_cast<ptrdiff_t>(rows.order.size()) - 1;
    for (ptrdiff_t i = static_cast<ptrdiff_t>(rows.position[r]) + sign; i >= 0 && i <= last;
         i += sign) {
      if (rows.row_key[i] != row) return;
      const int steps = (VoxelOfKey(runs[rows.order[i]].key)[axis] - from) * sign;
      if (steps > max_steps) return;
      visit(rows.order[i]);
    }
  }

 private:
  VoxelIndex<CellEntry> cells_;   ///< the entries of each occupied cell, by cell key
  VoxelIndex<uint32_t> columns_;  ///< per column key, its cells' run indices bottom up
  std::array<AxisRows, 2> rows_;  ///< the occupied cells along x and along y
};

/// Pairs (a, b), a < b, of the num_segments segments with voxels in the same or adjacent cells
/// (26-neighbourhood), sorted.
std::vector<std::pair<uint32_t, uint32_t>> AdjacentPairs(const OccupancyGrid& grid,
                                                         size_t num_segments);

/// Which layers of each column hold a point of a horizontal movable segment, and whose they
/// are: a dense map over the surfaces' extent from above, one bit per layer for 128 layers from
/// the lowest and the one object owning them all (or none when several do), so that the slab
/// search looks a column up only where another object's slab may be.
class SurfaceLayers {
 public:
  /// No surfaces: MayHold always says no.
  SurfaceLayers() = default;
  /// Marks the cells of the grid holding an entry of a segment s with is_surface[s], each owned
  /// by the object object_of[s]. The map spans the surfaces' extent only; beyond kMaxColumns
  /// columns (stray far points) it is not built and MayHold always says yes.
  SurfaceLayers(const OccupancyGrid& grid, const std::vector<bool>& is_surface,
                const std::vector<int>& object_of);

  /// False only when no cell of column (x, y) from layer z_low to z_high holds a surface of an
  /// object other than `object`.
  bool MayHold(int x, int y, int z_low, int z_high, int object) const;

 private:
  static constexpr int kLayers = 128;  ///< layers a column's mask holds, from origin_.z()
  static constexpr size_t kMaxColumns = size_t{1} << 21;  ///< 40 MB; 29 x 29 m of 2 cm cells
  static constexpr int kNoOwner = -1, kShared = -2;
  size_t Column(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }

  Eigen::Vector3i origin_ = Eigen::Vector3i::Zero();  ///< the lowest surface cell's corner
  int width_ = 0, depth_ = 0;                         ///< columns along x and y
  /// Per column, bit z % 64 of word z / 64 set when layer origin_.z() + z holds a surface.
  std::vector<std::array<uint64_t, 2>> masks_;
  std::vector<int> owners_;  ///< per column: the surfaces' one object, kNoOwner or kShared
  bool overflow_ = false;    ///< a surface lies above the 128 layers
  bool unbounded_ = false;   ///< the surfaces spread over more than kMaxColumns: no map
};

}  // namespace affmap::plugins
