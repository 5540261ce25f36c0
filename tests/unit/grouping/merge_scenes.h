// Synthetic segments for the multi-view merge tests.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "grouping/merge_types.h"

namespace affmap::test {

/// Label vector of a box (pushable, liftable, not graspable).
inline constexpr LabelProbabilities kBoxLabels = {0.9f, 0.9f, 0.85f, 0.9f, 0.8f, 0.2f};

/// Six segments, one per face of an axis-aligned cube of edge edge_m centred at center_m,
/// each sampled on a square grid of spacing spacing_m; ids first_id..first_id+5.
std::vector<ViewSegment> BoxFaceSegments(const Eigen::Vector3f& center_m, float edge_m,
                                         float spacing_m, const LabelProbabilities& labels,
                                         int64_t first_id);

/// Views of random blobs in a 2 m cube: num_segments per view, 5..30 points each within 0.08 m
/// of a random centre, labels near one of four prototypes. Deterministic in seed.
std::vector<MergeView> RandomScene(int num_views, int num_segments, uint64_t seed);

}  // namespace affmap::test
