#include "view_visibility.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sdk/parallel.h"
#include "segment_geometry.h"

namespace affmap::plugins {
namespace {

/// Kinect-like depth noise: metres of deviation per square metre of range.
constexpr float kNoiseMPerM2 = 0.003f;

/// Each bin's least value over itself and its neighbours along one axis of a square grid of
/// cells x cells values (stride 1 along rows, cells along columns), clamped at the grid's edge.
std::vector<float> MinAlongAxis(const std::vector<float>& values, int cells, bool along_rows) {
  std::vector<float> out(values.size());
  const int step = along_rows ? 1 : cells;
  for (int r = 0; r < cells; ++r) {
    for (int c = 0; c < cells; ++c) {
      const int i = r * cells + c, at = along_rows ? c : r;
      float least = values[i];
      if (at > 0) least = std::min(least, values[i - step]);
      if (at + 1 < cells) least = std::min(least, values[i + step]);
      out[i] = least;
    }
  }
  return out;
}

}  // namespace

ViewVisibility::ViewVisibility(const affmap_segmented_view& view, int threads, int face_cells)
    : origin_base_(SensorOriginBase(view)), face_cells_(face_cells) {
  if (face_cells < 1) throw std::invalid_argument("a cube map face needs at least one bin");
  if (threads < 1) throw std::invalid_argument("a cube map needs at least one thread");
  // Each thread bins its own block of points; the blocks' minima are then merged.
  std::vector<Faces> partial(static_cast<size_t>(threads));
  sdk::RunOnThreads(threads - 1, [&](int part) {
    const size_t first = view.num_points * part / threads;
    const size_t end = view.num_points * (part + 1) / threads;
    partial[part] = NearestPerBin(view, first, end);
  });
  for (int face = 0; face < 6; ++face) {
    std::vector<float>& merged = partial[0][face];
    for (size_t part = 1; part < partial.size(); ++part) {
      std::vector<float>& other = partial[part][face];
      if (merged.empty()) {
        merged.swap(other);
      } else if (!other.empty()) {
        for (size_t i = 0; i < merged.size(); ++i) merged[i] = std::min(merged[i], other[i]);
      }
    }
    if (merged.empty()) continue;
    nearest_around_m2_[face] =
        MinAlongAxis(MinAlongAxis(merged, face_cells_, true), face_cells_, false);
  }
}

ViewVisibility::Faces ViewVisibility::NearestPerBin(const affmap_segmented_view& view, size_t first,
                                                    size_t end) const {
  const size_t face_bins = static_cast<size_t>(face_cells_) * static_cast<size_t>(face_cells_);
  Faces nearest_m2;
  for (size_t i = first; i < end; ++i) {
    const Eigen::Vector3f ray =
        Eigen::Map<const Eigen::Vector3f>(view.xyz_base + 3 * i) - origin_base_;
    if (!ray.allFinite()) continue;
    int face = 0, bin = 0;
    if (!BinOf(ray, face, bin)) continue;
    std::vector<float>& bins = nearest_m2[face];
    if (bins.empty()) bins.assign(face_bins, INFINITY);
    bins[bin] = std::min(bins[bin], ray.squaredNorm());
  }
  return nearest_m2;
}

bool ViewVisibility::BinOf(const Eigen::Vector3f& ray, int& face, int& bin) const {
  Eigen::Index axis = 0;
  const float major = ray.cwiseAbs().maxCoeff(&axis);
  if (!(major > 0)) return false;
  face = 2 * static_cast<int>(axis) + (ray[axis] < 0 ? 1 : 0);
  const float u = ray[(axis + 1) % 3] / major, v = ray[(axis + 2) % 3] / major;  // in [-1, 1]
  const auto index = [this](float t) {
    return std::clamp(static_cast<int>((t + 1.f) * 0.5f * face_cells_), 0, face_cells_ - 1);
  };
  bin = index(v) * face_cells_ + index(u);
  return true;
}

Sight ViewVisibility::SightOf(const Eigen::Vector3f& point_base, float surface_tolerance_m) const {
  const Eigen::Vector3f ray = point_base - origin_base_;
  int face = 0, bin = 0;
  if (!ray.allFinite() || !BinOf(ray, face, bin)) return Sight::kNoReturn;
  const std::vector<float>& around = nearest_around_m2_[face];
  if (around.empty() || !std::isfinite(around[bin])) return Sight::kNoReturn;
  const float return_m = std::sqrt(around[bin]), range_m = ray.norm();
  const float tolerance_m = surface_tolerance_m + kNoiseMPerM2 * range_m * range_m;
  if (range_m < return_m - tolerance_m) return Sight::kFree;
  return range_m <= return_m + tolerance_m ? Sight::kSurface : Sight::kHidden;
}

}  // namespace affmap::plugins
