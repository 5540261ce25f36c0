// The paper's Table I features (section III-B), one row per segment, in the robot base frame.
// Exact definitions, with lambda_0 >= lambda_1 >= lambda_2 the eigenvalues (m^2) of the
// segment's covariance (1/N sum (X - mean)(X - mean)^T):
//   scatter = lambda_0, linearity = lambda_0 - lambda_1, planarity = lambda_1 - lambda_2
//     (the paper's saliency features, in m^2), and the same three divided by lambda_0
//     (scale-free: sphericity lambda_2/lambda_0, (lambda_0-lambda_1)/lambda_0,
//     (lambda_1-lambda_2)/lambda_0);
//   normal_x/y/z: the mean of the point normals, normalised (the PCA normal when none);
//   span_x/y/z: max - min of the points along each base axis (m);
//   centroid_x/y/z: the mean point (m); z_min, z_max (m);
//   log_points: ln(1 + number of sample points);
//   occupancy_<layer>_<direction>: for every neighbouring segment (shortest distance at most
//     occupancy_threshold_m), the centroid-to-centroid vector is binned by layer (below: the
//     neighbour's centroid under this segment's z_min; above: over its z_max; level otherwise)
//     and horizontal direction in the base frame (front |angle| < 45 deg, left 45..135,
//     back, right); the bin holds the largest closeness 1 - distance / threshold (0 if none).
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "feature_plugin.h"
#include "segment_geometry.h"

namespace affmap::plugins {
namespace {

constexpr const char* kLayers[] = {"below", "level", "above"};
constexpr const char* kDirections[] = {"front", "left", "back", "right"};
constexpr size_t kUnaryFeatures = 19;

int HorizontalDirection(const Eigen::Vector3f& offset) {
  const float angle = std::atan2(offset.y(), offset.x());  // 0 = forward (+x), pi/2 = left
  const float quarter = static_cast<float>(M_PI / 4);
  if (std::abs(angle) < quarter) return 0;
  if (angle >= quarter && angle < 3 * quarter) return 1;
  if (angle <= -quarter && angle > -3 * quarter) return 3;
  return 2;
}

int Layer(const SegmentStats& self, const Eigen::Vector3f& other_centroid) {
  if (other_centroid.z() < self.min.z()) return 0;
  if (other_centroid.z() > self.max.z()) return 2;
  return 1;
}

class PaperFeatures {
 public:
  explicit PaperFeatures(const std::string& config_json) {
    const auto config = nlohmann::json::parse(config_json);
    threshold_m_ = config.value("occupancy_threshold_m", 0.10f);
    voxel_m_ = config.value("neighbour_voxel_m", 0.04f);
    if (!(threshold_m_ > 0.f && threshold_m_ < 2.f)) {
      throw std::invalid_argument("occupancy_threshold_m must be in (0, 2)");
    }
    if (!(voxel_m_ > 0.f && voxel_m_ <= threshold_m_)) {
      throw std::invalid_argument("neighbour_voxel_m must be in (0, occupancy_threshold_m]");
    }
    names_ = {"scatter", "linearity", "planarity", "sphericity_ratio", "linearity_ratio",
              "planarity_ratio", "normal_x", "normal_y", "normal_z", "span_x", "span_y",
              "span_z", "centroid_x", "centroid_y", "centroid_z", "z_min", "z_max",
              "log_points", "abs_normal_z"};
    for (const char* layer : kLayers) {
      for (const char* direction : kDirections) {
        names_.push_back(std::string("occupancy_") + layer + "_" + direction);
      }
    }
  }

  const std::vector<std::string>& names() const { return names_; }

  void Compute(const affmap_segmented_view& view, float* out) const {
    const std::vector<SegmentStats> stats = ComputeSegmentStats(view);
    const auto neighbours = FindNeighbourSegments(VoxeliseSegments(view, voxel_m_),
                                                  view.num_segments, threshold_m_);
    const size_t width = names_.size();
    for (size_t s = 0; s < view.num_segments; ++s) {
      float* row = out + s * width;
      WriteUnary(stats[s], row);
      WriteOccupancy(stats, s, neighbours[s], row + kUnaryFeatures);
    }
  }

 private:
  static void WriteUnary(const SegmentStats& s, float* row) {
    const Eigen::Vector3f& l = s.eigenvalues;
    const float l0 = std::max(l(0), 1e-12f);
    const Eigen::Vector3f span = s.max - s.min;
    const float values[kUnaryFeatures] = {
        l(0), l(0) - l(1), l(1) - l(2), l(2) / l0, (l(0) - l(1)) / l0, (l(1) - l(2)) / l0,
        s.mean_normal.x(), s.mean_normal.y(), s.mean_normal.z(), span.x(), span.y(), span.z(),
        s.centroid.x(), s.centroid.y(), s.centroid.z(), s.min.z(), s.max.z(),
        std::log1p(static_cast<float>(s.num_points)), std::abs(s.mean_normal.z())};
    std::copy(values, values + kUnaryFeatures, row);
  }

  void WriteOccupancy(const std::vector<SegmentStats>& stats, size_t self,
                      const std::vector<SegmentNeighbour>& neighbours, float* bins) const {
    std::fill(bins, bins + 12, 0.f);
    for (const SegmentNeighbour& n : neighbours) {
      const Eigen::Vector3f offset = stats[n.segment].centroid - stats[self].centroid;
      const int bin = 4 * Layer(stats[self], stats[n.segment].centroid) + HorizontalDirection(offset);
      bins[bin] = std::max(bins[bin], 1.f - n.distance_m / threshold_m_);
    }
  }

  float threshold_m_ = 0.10f;
  float voxel_m_ = 0.04f;
  std::vector<std::string> names_;
};

}  // namespace
}  // namespace affmap::plugins

AFFMAP_DEFINE_FEATURE_PLUGIN(features_paper, "1.0.0", affmap::plugins::PaperFeatures)
