// MergeAllPairs: the quadratic reference of the multi-view merge.
#include <set>

#include "grouping/multiview_merge.h"

namespace affmap {
namespace {

/// The segments of all views in AddView order, or the first validation error.
Result<std::vector<StoredSegment>> StoreAll(std::span<const MergeView> views) {
  std::set<int> present;
  std::vector<StoredSegment> segments;
  for (const MergeView& view : views) {
    if (Status status = ValidateView(view.view_index, view.segments, present); !status.ok()) {
      return status;
    }
    present.insert(view.view_index);
    for (const ViewSegment& segment : view.segments) {
      const auto serial = static_cast<int64_t>(segments.size());
      segments.push_back(ToStoredSegment(view.view_index, segment, serial));
    }
  }
  return segments;
}

bool Linked(const StoredSegment& a, const StoredSegment& b, const MergeOptions& options) {
  const double proximity_m = options.proximity_m;
  int64_t checks = 0;
  return LabelsSimilar(a.probabilities, b.probabilities, options.similarity) &&
         AnyPointsWithin(a.points_m, b.points_m, proximity_m * proximity_m, &checks);
}

}  // namespace

Result<std::vector<MergedObject>> MergeAllPairs(std::span<const MergeView> views,
                                                const MergeOptions& options) {
  if (Status status = ValidateMergeOptions(options); !status.ok()) return status;
  Result<std::vector<StoredSegment>> stored = StoreAll(views);
  if (!stored.ok()) return stored.status();
  const std::vector<StoredSegment>& segments = *stored;
  UnionFind components;
  for (std::size_t i = 0; i < segments.size(); ++i) components.Add();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    for (std::size_t j = i + 1; j < segments.size(); ++j) {
      if (Linked(segments[i], segments[j], options)) {
        components.Union(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  std::vector<int> component_of(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    component_of[i] = components.Find(static_cast<int>(i));
  }
  return CollectObjects(segments, component_of, options.entropy_form);
}

}  // namespace affmap
