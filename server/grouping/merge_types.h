// Data types of the multi-view merge (section V): keys, input segments, options, objects.
#pragma once

#include <Eigen/Core>
#include <compare>
#include <cstdint>
#include <vector>

#include "core/labels.h"
#include "grouping/entropy.h"

namespace affmap {

/// Which segment of which view; ordered by view, then segment id.
struct SegmentKey {
  int view_index = 0;
  int64_t segment_id = 0;
  auto operator<=>(const SegmentKey&) const = default;
};

/// One segment of a view, as handed to the merge.
struct ViewSegment {
  int64_t segment_id = 0;                 ///< unique within its view
  std::vector<Eigen::Vector3f> points_m;  ///< common frame, metres; may be a downsampled sample
  LabelProbabilities probabilities{};     ///< classifier output for the segment
  int64_t point_count = 0;                ///< weight in object means; 0: points_m.size()
};

/// All segments of one view (for MergeAllPairs).
struct MergeView {
  int view_index = 0;
  std::vector<ViewSegment> segments;
};

/// When two segments belong to the same object.
struct MergeOptions {
  /// Linked only if the shortest point-to-point distance is <= this (metres, > 0).
  float proximity_m = 0.05f;
  /// ... and the Euclidean distance of the label vectors is <= this (>= 0).
  float similarity = 0.7f;
  EntropyForm entropy_form = EntropyForm::kBernoulli;  ///< form of MergedObject::entropy
};

/// One object: a connected component of the "linked" relation.
struct MergedObject {
  /// Stable id: the insertion serial of the smallest member key (serials count segments in the
  /// order they were added, from 0). It changes only when that key leaves the object.
  int64_t id = 0;
  std::vector<SegmentKey> members;     ///< ascending
  LabelProbabilities probabilities{};  ///< mean of the members' vectors, weighted by point count
  double entropy = 0.0;                ///< LabelEntropy(probabilities, form)
  int64_t num_points = 0;              ///< sum of the members' point counts
  bool operator==(const MergedObject&) const = default;
};

}  // namespace affmap
