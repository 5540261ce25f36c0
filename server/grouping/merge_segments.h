// Pieces shared by the incremental and the all-pairs merge: stored segments, input checks,
// the two link tests and the assembly of objects from components.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <set>
#include <span>
#include <vector>

#include "core/status.h"
#include "grouping/merge_types.h"

namespace affmap {

/// A segment as kept by a merge.
struct StoredSegment {
  SegmentKey key;
  std::vector<Eigen::Vector3f> points_m;
  LabelProbabilities probabilities{};
  int64_t weight = 0;  ///< point count used in means (> 0)
  int64_t serial = 0;  ///< insertion order, for object ids
};

/// kInvalidValue unless proximity_m is finite and > 0 and similarity is finite and >= 0.
Status ValidateMergeOptions(const MergeOptions& options);
/// The AddView checks of one view against the views already present.
Status ValidateView(int view_index, std::span<const ViewSegment> segments,
                    const std::set<int>& present_views);
/// The stored form of an input segment (moves its points).
StoredSegment ToStoredSegment(int view_index, ViewSegment segment, int64_t serial);

/// Euclidean distance of the label vectors <= similarity.
bool LabelsSimilar(const LabelProbabilities& a, const LabelProbabilities& b, float similarity);
/// Distance of two points <= sqrt(proximity_squared_m2), computed in double.
bool PointsWithin(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double proximity_squared_m2);

/// True when some point of a is within sqrt(proximity_squared_m2) of some point of b; stops at
/// the first such pair. Adds the number of tests made to *checks.
bool AnyPointsWithin(std::span<const Eigen::Vector3f> a, std::span<const Eigen::Vector3f> b,
                     double proximity_squared_m2, int64_t* checks);

/// One object per distinct non-negative component_of value: members ascending, ordered by
/// smallest member. Segments whose component_of is negative are left out.
std::vector<MergedObject> CollectObjects(std::span<const StoredSegment> segments,
                                         std::span<const int> component_of, EntropyForm form);

}  // namespace affmap
