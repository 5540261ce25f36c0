#include "grouping/two_means.h"

#include <algorithm>
#include <array>

namespace affmap {
namespace {

using Means = std::array<LabelVector, 2>;

/// Cluster 0 when strictly closer to the first mean, as in Algorithm 1 line 5, else 1.
std::vector<uint8_t> Assign(std::span<const LabelVector> points, const Means& means) {
  std::vector<uint8_t> clusters(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double to_first = (points[i] - means[0]).squaredNorm();
    const double to_second = (points[i] - means[1]).squaredNorm();
    clusters[i] = to_first < to_second ? 0 : 1;
  }
  return clusters;
}

/// Number of points in cluster 1.
std::size_t CountSecond(const std::vector<uint8_t>& clusters) {
  return std::count(clusters.begin(), clusters.end(), uint8_t{1});
}

/// The mean of each cluster (both must be non-empty).
Means UpdateMeans(std::span<const LabelVector> points, const std::vector<uint8_t>& clusters) {
  Means sums = {LabelVector::Zero(), LabelVector::Zero()};
  std::array<int, 2> counts = {0, 0};
  for (std::size_t i = 0; i < points.size(); ++i) {
    sums[clusters[i]] += points[i];
    ++counts[clusters[i]];
  }
  return {sums[0] / counts[0], sums[1] / counts[1]};
}

/// The larger of the two clusters' mean squared distance to their mean.
double LargestSpread(std::span<const LabelVector> points, const std::vector<uint8_t>& clusters,
                     const Means& means) {
  std::array<double, 2> sums = {0.0, 0.0};
  std::array<int, 2> counts = {0, 0};
  for (std::size_t i = 0; i < points.size(); ++i) {
    sums[clusters[i]] += (points[i] - means[clusters[i]]).squaredNorm();
    ++counts[clusters[i]];
  }
  return std::max(sums[0] / counts[0], sums[1] / counts[1]);
}

}  // namespace

std::vector<uint8_t> TwoMeans(std::span<const LabelVector> points, int first_seed, int second_seed,
                              const TwoMeansOptions& options) {
  Means means = {points[first_seed], points[second_seed]};
  std::vector<uint8_t> clusters = Assign(points, means);
  means = UpdateMeans(points, clusters);
  for (int iteration = 1; iteration < options.max_iterations; ++iteration) {
    if (LargestSpread(points, clusters, means) <= options.convergence_threshold) break;
    std::vector<uint8_t> next = Assign(points, means);
    const std::size_t second_size = CountSecond(next);
    // With two clusters a mean always keeps its own points unless the means coincide; keep
    // the last valid split rather than an empty cluster.
    if (next == clusters || second_size == 0 || second_size == next.size()) break;
    clusters = std::move(next);
    means = UpdateMeans(points, clusters);
  }
  return clusters;
}

}  // namespace affmap
