#include "occupancy_grid.h"

#include <algorithm>
#include <climits>

namespace affmap::plugins {
namespace {

/// Keys every voxel of a segment (VoxeliseSegments makes one per segment and cell).
std::vector<std::pair<int64_t, CellEntry>> KeyedEntries(const std::vector<SegmentVoxel>& voxels) {
  std::vector<std::pair<int64_t, CellEntry>> keyed;
  keyed.reserve(voxels.size());
  for (const SegmentVoxel& v : voxels) {
    keyed.push_back({VoxelKey(v.cell.x(), v.cell.y(), v.cell.z()), {v.segment, v.mean}});
  }
  return keyed;
}

/// The key of a cell's vertical column: its VoxelKey without the z bits.
int64_t ColumnKey(int64_t voxel_key) { return voxel_key & ~((int64_t{1} << 21) - 1); }

/// Every run's column key and run index, for the index of columns.
std::vector<std::pair<int64_t, uint32_t>> KeyedColumns(const VoxelIndex<CellEntry>& cells) {
  std::vector<std::pair<int64_t, uint32_t>> keyed;
  keyed.reserve(cells.runs().size());
  for (size_t r = 0; r < cells.runs().size(); ++r) {
    keyed.emplace_back(ColumnKey(cells.runs()[r].key), static_cast<uint32_t>(r));
  }
  return keyed;
}

/// Builds the rows of `axis` over the cells of the runs: the cells keyed with the axis's
/// coordinate in the low bits, sorted by those keys.
AxisRows BuildAxisRows(std::span<const Eigen::Vector3i> cells, int axis) {
  const int other = axis == 0 ? 1 : 0;
  std::vector<std::pair<int64_t, uint32_t>> keyed(cells.size());
  for (size_t r = 0; r < cells.size(); ++r) {
    const Eigen::Vector3i& c = cells[r];
    keyed[r] = {VoxelKey(c[other], c.z(), c[axis]), static_cast<uint32_t>(r)};
  }
  StableSortByVoxelKey(keyed);
  AxisRows rows;
  rows.order.resize(cells.size());
  rows.position.resize(cells.size());
  rows.row_key.resize(cells.size());
  for (size_t i = 0; i < keyed.size(); ++i) {
    rows.order[i] = keyed[i].second;
    rows.position[keyed[i].second] = static_cast<uint32_t>(i);
    rows.row_key[i] = keyed[i].first >> 21;  // the other two coordinates
  }
  return rows;
}

/// The cells of the runs, in run order.
std::vector<Eigen::Vector3i> RunCells(const VoxelIndex<CellEntry>& cells) {
  std::vector<Eigen::Vector3i> cell_of_run;
  cell_of_run.reserve(cells.runs().size());
  for (const auto& run : cells.runs()) cell_of_run.push_back(VoxelOfKey(run.key));
  return cell_of_run;
}

/// Distinct pairs (a, b), a < b, of segments. Tens of thousands of adjacent cell pairs repeat a
/// few hundred segment pairs: up to kDenseLimit segments a bit per pair drops the repeats as they
/// come; beyond, they are sorted out at the end.
class SegmentPairSet {
 public:
  explicit SegmentPairSet(size_t num_segments)
      : num_segments_(num_segments), dense_(num_segments <= kDenseLimit) {
    if (dense_) seen_.assign((num_segments * num_segments + 63) / 64, 0);
  }
  /// Adds the pair of two different segments, in either order.
  void Add(uint32_t a, uint32_t b) {
    if (a > b) std::swap(a, b);
    if (dense_) {
      const size_t bit = size_t{a} * num_segments_ + b;
      const uint64_t mask = uint64_t{1} << (bit & 63);
      if (seen_[bit >> 6] & mask) return;
      seen_[bit >> 6] |= mask;
    }
    pairs_.emplace_back(a, b);
  }
  /// The distinct pairs, sorted.
  std::vector<std::pair<uint32_t, uint32_t>> TakeSorted() {
    std::sort(pairs_.begin(), pairs_.end());
    pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
    return std::move(pairs_);
  }

 private:
  static constexpr size_t kDenseLimit = 4096;  ///< 2 MB of bits
  size_t num_segments_;
  bool dense_;
  std::vector<uint64_t> seen_;
  std::vector<std::pair<uint32_t, uint32_t>> pairs_;
};

/// Adds the pairs of segments of the entries of two cells (or of one cell, when same) that
/// differ.
void AddSegmentPairs(std::span<const CellEntry> cell, std::span<const CellEntry> other, bool same,
                     SegmentPairSet& pairs) {
  if (!same && cell.size() == 1 && other.size() == 1 && cell[0].segment == other[0].segment) {
    return;  // the common case inside a segment
  }
  for (size_t i = 0; i < cell.size(); ++i) {
    for (size_t j = same ? i + 1 : 0; j < other.size(); ++j) {
      if (cell[i].segment != other[j].segment) pairs.Add(cell[i].segment, other[j].segment);
    }
  }
}

/// For sorted keys and an offset, the index of the first key >= keys[i] + offset, per i. A merge
/// whose steps do not branch on the data, whose comparisons are as unpredictable as the geometry.
void LowerBoundsOfShifted(std::span<const int64_t> keys, int64_t offset,
                          std::vector<uint32_t>& lower) {
  const size_t n = keys.size();
  lower.assign(n, static_cast<uint32_t>(n));
  size_t i = 0, j = 0;
  while (i < n && j < n) {
    lower[i] = static_cast<uint32_t>(j);
    const bool found = ShiftedVoxelKey(keys[i], offset) <= keys[j];
    i += found;
    j += !found;
  }
}

}  // namespace

OccupancyGrid::OccupancyGrid(const std::vector<SegmentVoxel>& voxels)
    : cells_(KeyedEntries(voxels)), columns_(KeyedColumns(cells_)) {
  const std::vector<Eigen::Vector3i> cells = RunCells(cells_);
  for (int axis = 0; axis < 2; ++axis) rows_[axis] = BuildAxisRows(cells, axis);
}

std::span<const uint32_t> OccupancyGrid::ColumnFrom(const Eigen::Vector3i& c) const {
  const int64_t key = VoxelKey(c.x(), c.y(), c.z());
  const std::span<const uint32_t> column = columns_.Find(ColumnKey(key));
  const auto runs = cells_.runs();
  const auto first = std::lower_bound(column.begin(), column.end(), key,
                                      [&](uint32_t r, int64_t k) { return runs[r].key < k; });
  return column.subspan(static_cast<size_t>(first - column.begin()));
}

// Half of the 26 neighbours of a cell are met from the cell: the one above it, and the three
// cells at z - 1 .. z + 1 of the columns (x + 1, y), (x - 1, y + 1), (x, y + 1) and
// (x + 1, y + 1). A column's three are consecutive keys, found for every cell by one merge of the
// sorted keys with themselves shifted: memory read in order, where a hash lookup per neighbour
// waits on a miss.
std::vector<std::pair<uint32_t, uint32_t>> AdjacentPairs(const OccupancyGrid& grid,
                                                         size_t num_segments) {
  constexpr int kColumns[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const auto runs = grid.runs();
  const size_t n = runs.size();
  std::vector<int64_t> keys(n);
  for (size_t r = 0; r < n; ++r) keys[r] = runs[r].key;
  SegmentPairSet pairs(num_segments);
  for (size_t r = 0; r < n; ++r) {
    AddSegmentPairs(grid.items(runs[r]), grid.items(runs[r]), true, pairs);
    if (r + 1 < n && keys[r + 1] == ShiftedVoxelKey(keys[r], VoxelKeyOffset(0, 0, 1))) {
      AddSegmentPairs(grid.items(runs[r]), grid.items(runs[r + 1]), false, pairs);
    }
  }
  std::vector<uint32_t> lower;
  for (const auto& column : kColumns) {
    const int64_t centre = VoxelKeyOffset(column[0], column[1], 0);
    LowerBoundsOfShifted(keys, centre - 1, lower);
    for (size_t r = 0; r < n; ++r) {
      for (size_t k = lower[r]; k < std::min<size_t>(n, lower[r] + 3); ++k) {
        if (keys[k] > ShiftedVoxelKey(keys[r], centre + 1)) break;
        AddSegmentPairs(grid.items(runs[r]), grid.items(runs[k]), false, pairs);
      }
    }
  }
  return pairs.TakeSorted();
}

SurfaceLayers::SurfaceLayers(const OccupancyGrid& grid, const std::vector<bool>& is_surface,
                             const std::vector<int>& object_of) {
  const auto runs = grid.runs();
  std::vector<uint32_t> surface_runs;
  Eigen::Vector3i low = Eigen::Vector3i::Constant(INT_MAX), high = -low;
  for (uint32_t r = 0; r < runs.size(); ++r) {
    const auto entries = grid.items(runs[r]);
    if (std::none_of(entries.begin(), entries.end(),
                     [&](const CellEntry& e) { return is_surface[e.segment]; })) {
      continue;
    }
    surface_runs.push_back(r);
    const Eigen::Vector3i cell = VoxelOfKey(runs[r].key);
    low = low.cwiseMin(cell), high = high.cwiseMax(cell);
  }
  if (surface_runs.empty()) return;  // width_ 0: no column holds a surface
  origin_ = low;
  width_ = high.x() - low.x() + 1, depth_ = high.y() - low.y() + 1;
  if (static_cast<size_t>(width_) * depth_ > kMaxColumns) {
    unbounded_ = true;
    return;
  }
  masks_.assign(static_cast<size_t>(width_) * depth_, {0, 0});
  owners_.assign(masks_.size(), kNoOwner);
  for (uint32_t r : surface_runs) {
    const Eigen::Vector3i cell = VoxelOfKey(runs[r].key) - origin_;
    const size_t column = Column(cell.x(), cell.y());
    for (const CellEntry& e : grid.items(runs[r])) {
      if (!is_surface[e.segment]) continue;
      const int object = object_of[e.segment];
      owners_[column] = owners_[column] == kNoOwner || owners_[column] == object ? object : kShared;
    }
    if (cell.z() >= kLayers) {
      overflow_ = true;
      continue;
    }
    masks_[column][cell.z() / 64] |= uint64_t{1} << (cell.z() % 64);
  }
}

bool SurfaceLayers::MayHold(int x, int y, int z_low, int z_high, int object) const {
  if (unbounded_) return true;
  x -= origin_.x(), y -= origin_.y(), z_low -= origin_.z(), z_high -= origin_.z();
  if (x < 0 || y < 0 || x >= width_ || y >= depth_) return false;  // no surface there
  const int owner = owners_[Column(x, y)];
  if (owner == kNoOwner || owner == object) return false;  // no surface, or only its own
  if (z_high >= kLayers) return overflow_ || z_low < kLayers;
  const auto& mask = masks_[Column(x, y)];
  z_low = std::max(z_low, 0);
  for (int word = 0; word < 2; ++word) {
    const int low = std::max(z_low - 64 * word, 0), high = std::min(z_high - 64 * word, 63);
    if (low > high) continue;
    const uint64_t bits = (~uint64_t{0} >> (63 - high)) & (~uint64_t{0} << low);
    if (mask[word] & bits) return true;
  }
  return false;
}

}  // namespace affmap::plugins
