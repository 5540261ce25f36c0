#include "segment_geometry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <span>

#include "voxel_index.h"

namespace affmap::plugins {

float SegmentStats::width_m() const { return std::sqrt(12.f * std::max(0.f, eigenvalues(1))); }

bool SegmentStats::planar() const { return eigenvalues(2) < 0.1f * eigenvalues(1); }

bool SegmentStats::horizontal(float min_abs_nz) const {
  return planar() && std::abs(pca_normal.z()) > min_abs_nz;
}

bool SegmentStats::vertical_plane(float max_abs_nz) const {
  return planar() && std::abs(pca_normal.z()) < max_abs_nz;
}

Eigen::Vector3f SegmentPoint(const affmap_segmented_view& view, uint32_t index) {
  const float* p = view.xyz_base + 3 * static_cast<size_t>(index);
  return {p[0], p[1], p[2]};
}

namespace {

SegmentStats StatsOf(const affmap_segmented_view& view, size_t segment,
                     const Eigen::Vector3f& sensor) {
  SegmentStats stats;
  const uint32_t begin = view.segment_offsets[segment], end = view.segment_offsets[segment + 1];
  stats.num_points = static_cast<int>(end - begin);
  if (stats.num_points == 0) return stats;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  Eigen::Vector3f normal_sum = Eigen::Vector3f::Zero();
  stats.min = Eigen::Vector3f::Constant(INFINITY);
  stats.max = Eigen::Vector3f::Constant(-INFINITY);
  const Eigen::Vector3f origin = SegmentPoint(view, view.segment_points[begin]);
  for (uint32_t i = begin; i < end; ++i) {
    const uint32_t index = view.segment_points[i];
    const Eigen::Vector3f p = SegmentPoint(view, index);
    const Eigen::Vector3d d = (p - origin).cast<double>();
    sum += d;
    outer += d * d.transpose();
    stats.min = stats.min.cwiseMin(p);
    stats.max = stats.max.cwiseMax(p);
    if (view.normal_base != nullptr) {
      const float* n = view.normal_base + 3 * static_cast<size_t>(index);
      if (std::isfinite(n[0])) normal_sum += Eigen::Vector3f(n[0], n[1], n[2]);
    }
  }
  const double count = stats.num_points;
  const Eigen::Vector3d mean = sum / count;
  stats.centroid = origin + mean.cast<float>();
  const Eigen::Matrix3d covariance = outer / count - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigen sorts ascending; store descending.
  for (int k = 0; k < 3; ++k) {
    stats.eigenvalues(k) = static_cast<float>(std::max(0.0, solver.eigenvalues()(2 - k)));
    stats.eigenvectors.col(k) = solver.eigenvectors().col(2 - k).cast<float>();
  }
  stats.pca_normal = stats.eigenvectors.col(2);
  if (stats.pca_normal.dot(sensor - stats.centroid) < 0) stats.pca_normal = -stats.pca_normal;
  stats.mean_normal =
      normal_sum.norm() > 1e-6f ? Eigen::Vector3f(normal_sum.normalized()) : stats.pca_normal;
  return stats;
}

}  // namespace

Eigen::Vector3f SensorOriginBase(const affmap_segmented_view& view) {
  if (view.sensor_origin_base == nullptr) return Eigen::Vector3f::Zero();
  return {view.sensor_origin_base[0], view.sensor_origin_base[1], view.sensor_origin_base[2]};
}

std::vector<SegmentStats> ComputeSegmentStats(const affmap_segmented_view& view) {
  const Eigen::Vector3f sensor = SensorOriginBase(view);
  std::vector<SegmentStats> stats(view.num_segments);
  for (size_t s = 0; s < view.num_segments; ++s) stats[s] = StatsOf(view, s, sensor);
  return stats;
}

Eigen::Vector3i VoxelOf(const Eigen::Vector3f& p, float resolution_m) {
  return {static_cast<int>(std::floor(p.x() / resolution_m)),
          static_cast<int>(std::floor(p.y() / resolution_m)),
          static_cast<int>(std::floor(p.z() / resolution_m))};
}

namespace {

/// Voxel key -> index, for one segment at a time: open addressing in arrays sized once for the
/// largest segment, emptied by moving to the next segment's stamp instead of clearing.
class SegmentCellSlots {
 public:
  explicit SegmentCellSlots(size_t max_cells) {
    const size_t capacity = OpenAddressingCapacity(max_cells);
    mask_ = capacity - 1;
    keys_.resize(capacity);
    values_.resize(capacity);
    stamps_.assign(capacity, 0);
  }
  /// Forgets every key (the next segment starts).
  void NextSegment() { ++stamp_; }
  /// The index stored for key, or stores and returns value when the key is new (inserted set).
  uint32_t FindOrInsert(int64_t key, uint32_t value, bool* inserted) {
    size_t slot = VoxelKeyHash(key) & mask_;
    while (stamps_[slot] == stamp_) {
      if (keys_[slot] == key) {
        *inserted = false;
        return values_[slot];
      }
      slot = (slot + 1) & mask_;
    }
    stamps_[slot] = stamp_;
    keys_[slot] = key;
    values_[slot] = value;
    *inserted = true;
    return value;
  }

 private:
  std::vector<int64_t> keys_;
  std::vector<uint32_t> values_;
  std::vector<uint32_t> stamps_;
  uint32_t stamp_ = 1;
  size_t mask_ = 0;
};

}  // namespace

std::vector<SegmentVoxel> VoxeliseSegments(const affmap_segmented_view& view, float resolution_m) {
  size_t largest = 0;
  for (size_t s = 0; s < view.num_segments; ++s) {
    largest = std::max<size_t>(largest, view.segment_offsets[s + 1] - view.segment_offsets[s]);
  }
  SegmentCellSlots slots(largest);
  std::vector<SegmentVoxel> voxels;
  std::vector<int> counts;
  for (size_t s = 0; s < view.num_segments; ++s) {
    slots.NextSegment();
    const size_t first = voxels.size();
    for (uint32_t i = view.segment_offsets[s]; i < view.segment_offsets[s + 1]; ++i) {
      const Eigen::Vector3f p = SegmentPoint(view, view.segment_points[i]);
      const Eigen::Vector3i cell = VoxelOf(p, resolution_m);
      bool inserted = false;
      const uint32_t v = slots.FindOrInsert(VoxelKey(cell.x(), cell.y(), cell.z()),
                                            static_cast<uint32_t>(voxels.size()), &inserted);
      if (inserted) {
        voxels.push_back({cell, p, static_cast<uint32_t>(s)});
        counts.push_back(1);
      } else {
        voxels[v].mean += p;
        ++counts[v];
      }
    }
    for (size_t v = first; v < voxels.size(); ++v) voxels[v].mean /= static_cast<float>(counts[v]);
  }
  return voxels;
}

std::vector<std::vector<SegmentNeighbour>> FindNeighbourSegments(
    const std::vector<SegmentVoxel>& voxels, size_t num_segments, float threshold_m) {
  std::vector<std::pair<int64_t, uint32_t>> keyed;
  keyed.reserve(voxels.size());
  for (uint32_t v = 0; v < voxels.size(); ++v) {
    const Eigen::Vector3i b = VoxelOf(voxels[v].mean, threshold_m);
    keyed.emplace_back(VoxelKey(b.x(), b.y(), b.z()), v);
  }
  const VoxelIndex<uint32_t> buckets(std::move(keyed));
  // Per segment a (voxels come grouped by segment), the nearest squared distance to each later
  // segment in a dense scratch row, flushed into nearest when the next segment starts.
  std::vector<std::vector<std::pair<uint32_t, float>>> nearest(num_segments);
  std::vector<float> best_d2(num_segments, INFINITY);
  std::vector<uint32_t> touched;
  const auto flush = [&](uint32_t a) {
    std::sort(touched.begin(), touched.end());
    for (uint32_t b : touched) {
      nearest[a].emplace_back(b, best_d2[b]);
      best_d2[b] = INFINITY;
    }
    touched.clear();
  };
  const float threshold2 = threshold_m * threshold_m;
  Eigen::Vector3i last_bucket;
  std::array<std::span<const uint32_t>, 27> around;  // the buckets around last_bucket
  for (size_t v = 0; v < voxels.size(); ++v) {
    const SegmentVoxel& voxel = voxels[v];
    if (v > 0 && voxels[v - 1].segment != voxel.segment) flush(voxels[v - 1].segment);
    const Eigen::Vector3i b = VoxelOf(voxel.mean, threshold_m);
    if (v == 0 || b != last_bucket) {  // consecutive voxels of a segment often share a bucket
      last_bucket = b;
      int n = 0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            around[n++] = buckets.Find(VoxelKey(b.x() + dx, b.y() + dy, b.z() + dz));
    }
    for (const std::span<const uint32_t> bucket : around) {
      for (uint32_t other : bucket) {
        const SegmentVoxel& o = voxels[other];
        if (o.segment <= voxel.segment) continue;
        const float d2 = (o.mean - voxel.mean).squaredNorm();
        if (d2 > threshold2) continue;
        if (best_d2[o.segment] == INFINITY) touched.push_back(o.segment);
        best_d2[o.segment] = std::min(best_d2[o.segment], d2);
      }
    }
  }
  if (!voxels.empty()) flush(voxels.back().segment);
  std::vector<std::vector<SegmentNeighbour>> neighbours(num_segments);
  for (uint32_t a = 0; a < num_segments; ++a) {
    for (const auto& [b, d2] : nearest[a]) {
      neighbours[a].push_back({b, std::sqrt(d2)});
      neighbours[b].push_back({a, std::sqrt(d2)});
    }
  }
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end(), [](const SegmentNeighbour& x, const SegmentNeighbour& y) {
      return x.segment < y.segment;
    });
  }
  return neighbours;
}

}  // namespace affmap::plugins
