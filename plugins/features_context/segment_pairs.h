// The learned half of the object grouping. Nearby movable segments are paired, each pair gets
// the features below, a boosted-trees model (grouping_model.h) gives the probability that the
// two belong to one object, and average linkage on those probabilities forms the objects.
// Base frame, metres.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sdk/affmap_plugin.h"
#include "segment_geometry.h"

namespace affmap::plugins {

/// Two segments of one view, a < b.
struct SegmentPair {
  uint32_t a = 0, b = 0;
};

/// What the pair features read besides the two segments' statistics.
struct PairContext {
  const std::vector<SegmentStats>& stats;
  const std::vector<Eigen::Vector3f>& mean_rgb;  ///< per segment, 0..255; empty without colour
  float stack_tolerance_m = 0.03f;               ///< HypothesisConfig::stack_tolerance_m
  float surface_step_m = 0.015f;                 ///< HypothesisConfig::surface_step_m
  float grip_max_width_m = 0.08f;                ///< the robot profile's grip_max_width
};

/// Names of the pair features, in the order PairFeatures writes them.
const std::vector<std::string>& PairFeatureNames();

/// Mean colour of each segment's points (0..255 per channel); empty when the view has none.
std::vector<Eigen::Vector3f> SegmentMeanColours(const affmap_segmented_view& view);

/// Pairs of segments both marked in `candidate` whose bounding boxes are at most max_gap_m
/// apart (Euclidean norm of the per-axis gaps), in (a, b) order.
std::vector<SegmentPair> NearbyPairs(const std::vector<SegmentStats>& stats,
                                     const std::vector<bool>& candidate, float max_gap_m);

/// Writes PairFeatureNames().size() features of the pair into out. `adjacent`: their voxels
/// touch; `rules_join`: the rule-based grouping put them in one object.
void PairFeatures(const PairContext& context, SegmentPair pair, bool adjacent, bool rules_join,
                  float* out);

/// Average-linkage clustering: starting from one cluster per segment, repeatedly merges the
/// two clusters whose candidate pairs have the highest mean probability, while that mean is at
/// least threshold. Pairs not listed do not count (they are neither for nor against a merge).
/// The two segments of a pair in `apart` never end in one cluster. Returns a cluster
/// representative per segment: the smallest segment id of its cluster. Throws
/// std::invalid_argument when the sizes disagree or a pair of either list names a segment out
/// of range or one segment twice.
std::vector<int> AverageLinkage(size_t num_segments, std::span<const SegmentPair> pairs,
                                std::span<const float> probabilities, float threshold,
                                std::span<const SegmentPair> apart = {});

}  // namespace affmap::plugins
