// Quantile bins per feature column: the split candidates of the boosted trees.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace affmap::gbt {

/// Rows x cols bin indices, column-major so that one feature's bins are contiguous.
using BinMatrix = Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

/// Per feature, the ascending split thresholds: bin b holds values in (edge[b-1], edge[b]].
struct FeatureBins {
  std::vector<std::vector<float>> edges_per_feature;

  /// Thresholds from the training values of each column: midpoints between neighbouring
  /// distinct values, thinned to at most max_bins - 1 by quantile (max_bins in [2, 256]).
  static FeatureBins Fit(const Eigen::MatrixXf& features, int max_bins);
  /// The bin of every value: the number of edges strictly below it.
  BinMatrix Apply(const Eigen::MatrixXf& features) const;
  /// The bins feature col has (edges + 1).
  int num_bins(int col) const { return static_cast<int>(edges_per_feature[col].size()) + 1; }
};

}  // namespace affmap::gbt
