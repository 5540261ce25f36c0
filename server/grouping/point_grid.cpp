#include "grouping/point_grid.h"

#include <algorithm>
#include <cmath>

#include "grouping/merge_segments.h"

namespace affmap {
namespace {

/// Cell coordinates are clamped here; far-away points then share cells, which costs time only.
constexpr double kMaxCellIndex = 1099511627776.0;  // 2^40

int64_t CellIndex(double coordinate_m, double cell_size_m) {
  return static_cast<int64_t>(
      std::clamp(std::floor(coordinate_m / cell_size_m), -kMaxCellIndex, kMaxCellIndex));
}

}  // namespace

std::size_t GridCellHash::operator()(const GridCell& cell) const {
  uint64_t h = static_cast<uint64_t>(cell.x) * 0x9E3779B97F4A7C15ull;
  h ^= static_cast<uint64_t>(cell.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= static_cast<uint64_t>(cell.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  return static_cast<std::size_t>(h);
}

SegmentPointGrid::SegmentPointGrid(double proximity_m)
    : proximity_m_(proximity_m), cell_size_m_(proximity_m * (1.0 + 1e-6)) {}

void SegmentPointGrid::Clear() { cells_.clear(); }

GridCell SegmentPointGrid::CellOf(const Eigen::Vector3f& point_m) const {
  return {CellIndex(point_m.x(), cell_size_m_), CellIndex(point_m.y(), cell_size_m_),
          CellIndex(point_m.z(), cell_size_m_)};
}

CellBuckets SegmentPointGrid::Bucket(std::span<const Eigen::Vector3f> points_m) const {
  CellBuckets buckets;
  for (const Eigen::Vector3f& point : points_m) buckets[CellOf(point)].push_back(point);
  return buckets;
}

void SegmentPointGrid::Insert(int segment, std::span<const Eigen::Vector3f> points_m) {
  for (auto& [key, points] : Bucket(points_m)) {
    Cell& cell = cells_[key];
    const auto begin = static_cast<uint32_t>(cell.points_m.size());
    cell.points_m.insert(cell.points_m.end(), points.begin(), points.end());
    cell.runs.push_back({segment, begin, static_cast<uint32_t>(cell.points_m.size())});
  }
}

void SegmentPointGrid::SearchCell(const Cell& cell, std::span<const Eigen::Vector3f> own_points_m,
                                  const std::function<bool(int)>& is_candidate,
                                  const std::function<void(int)>& on_near,
                                  int64_t* point_pair_checks) const {
  const double proximity_squared_m2 = proximity_m_ * proximity_m_;
  for (const Run& run : cell.runs) {
    if (!is_candidate(run.segment)) continue;
    const std::span<const Eigen::Vector3f> stored(cell.points_m.data() + run.begin,
                                                  run.end - run.begin);
    if (AnyPointsWithin(own_points_m, stored, proximity_squared_m2, point_pair_checks)) {
      on_near(run.segment);
    }
  }
}

void SegmentPointGrid::ForEachNearSegment(std::span<const Eigen::Vector3f> points_m,
                                          const std::function<bool(int)>& is_candidate,
                                          const std::function<void(int)>& on_near,
                                          int64_t* point_pair_checks) const {
  for (const auto& [key, own_points] : Bucket(points_m)) {
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        for (int64_t dz = -1; dz <= 1; ++dz) {
          const auto found = cells_.find({key.x + dx, key.y + dy, key.z + dz});
          if (found == cells_.end()) continue;
          SearchCell(found->second, own_points, is_candidate, on_near, point_pair_checks);
        }
      }
    }
  }
}

}  // namespace affmap
