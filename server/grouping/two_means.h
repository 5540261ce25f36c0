// 2-means clustering of label vectors, the inner loop of Algorithm 1 (lines 2-10).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/labels.h"

namespace affmap {

/// A label vector in double precision.
using LabelVector = Eigen::Matrix<double, kNumLabels, 1>;

/// Stopping rules of TwoMeans.
struct TwoMeansOptions {
  double convergence_threshold = 0.0;  ///< d_th: stop when both clusters' mean spread <= this
  int max_iterations = 100;            ///< at most this many assign/update rounds
};

/// Splits points into clusters 0 and 1, starting from means points[first_seed] and
/// points[second_seed] (which must differ). Returns the cluster of each point; both clusters
/// are non-empty.
std::vector<uint8_t> TwoMeans(std::span<const LabelVector> points, int first_seed, int second_seed,
                              const TwoMeansOptions& options);

}  // namespace affmap
