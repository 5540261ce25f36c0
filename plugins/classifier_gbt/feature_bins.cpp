#include "feature_bins.h"

#include <algorithm>

namespace affmap::gbt {
namespace {

/// Midpoints between neighbouring distinct values of sorted_values, at most max_edges of them,
/// spaced by rank so that each bin holds about the same number of rows.
std::vector<float> QuantileEdges(const std::vector<float>& sorted_values, int max_edges) {
  std::vector<float> distinct = sorted_values;
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<float> edges;
  if (distinct.size() <= static_cast<size_t>(max_edges) + 1) {
    for (size_t i = 0; i + 1 < distinct.size(); ++i) {
      edges.push_back(0.5f * (distinct[i] + distinct[i + 1]));
    }
    return edges;
  }
  const size_t n = sorted_values.size();
  for (int q = 1; q <= max_edges; ++q) {
    const float below = sorted_values[std::min(n - 1, n * q / (max_edges + 1))];
    const auto above = std::upper_bound(distinct.begin(), distinct.end(), below);
    if (above == distinct.end()) break;
    const float edge = 0.5f * (below + *above);
    if (edges.empty() || edge > edges.back()) edges.push_back(edge);
  }
  return edges;
}

}  // namespace

FeatureBins FeatureBins::Fit(const Eigen::MatrixXf& features, int max_bins) {
  FeatureBins bins;
  const int max_edges = std::clamp(max_bins, 2, 256) - 1;
  for (Eigen::Index col = 0; col < features.cols(); ++col) {
    std::vector<float> values(features.col(col).data(), features.col(col).data() + features.rows());
    std::sort(values.begin(), values.end());
    bins.edges_per_feature.push_back(QuantileEdges(values, max_edges));
  }
  return bins;
}

BinMatrix FeatureBins::Apply(const Eigen::MatrixXf& features) const {
  BinMatrix binned(features.rows(), features.cols());
  for (Eigen::Index col = 0; col < features.cols(); ++col) {
    const std::vector<float>& edges = edges_per_feature[col];
    for (Eigen::Index row = 0; row < features.rows(); ++row) {
      const auto bin = std::lower_bound(edges.begin(), edges.end(), features(row, col));
      binned(row, col) = static_cast<uint8_t>(bin - edges.begin());
    }
  }
  return binned;
}

}  // namespace affmap::gbt
