// Section V: segments of several views, in one common frame, grouped into objects by proximity
// in space and similarity of their label vectors (parameters of VI-C: 0.05 m and 0.7).
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <set>
#include <span>
#include <vector>

#include "core/status.h"
#include "grouping/merge_segments.h"
#include "grouping/merge_types.h"
#include "grouping/point_grid.h"
#include "grouping/union_find.h"

namespace affmap {

/// The incremental merge. Each AddView compares only the new segments, against the stored ones
/// and against each other, through a spatial hash of the stored points (cell = proximity_m):
/// the work per view is about its own points times the points in their 27 neighbouring cells.
class MultiViewMerger {
 public:
  /// A merger with no views; options are checked by AddView.
  explicit MultiViewMerger(MergeOptions options = {});

  /// Adds the segments of a view and links them. Nothing changes on error: kInvalidValue for
  /// bad options, non-finite values or a negative point_count; kInvalidArgument for a segment
  /// without points or a repeated segment id; kConflict when the view is already present.
  Status AddView(int view_index, std::vector<ViewSegment> segments);
  /// Removes a view and re-links the remaining segments from scratch (kNotFound if absent).
  Status RemoveView(int view_index);

  /// The objects, ordered by their smallest member key.
  std::vector<MergedObject> Objects() const;
  /// The objects that hold a segment of the view, as Objects() has them: after AddView, the only
  /// ones it changed (adding a view only joins objects, so every object it absorbed is now part
  /// of one of these).
  std::vector<MergedObject> ObjectsOfView(int view_index) const;
  /// The views present, ascending.
  std::vector<int> Views() const;
  /// Number of stored segments.
  std::size_t NumSegments() const { return segments_.size(); }
  /// Point-to-point distance tests made so far (for benchmarks and scaling tests).
  int64_t PointPairChecks() const { return point_pair_checks_; }
  /// The options given at construction.
  const MergeOptions& options() const { return options_; }

 private:
  /// Links stored segment `index` to every earlier one it touches, then indexes its points.
  void LinkAndIndex(int index);

  MergeOptions options_;
  std::set<int> views_;
  std::vector<StoredSegment> segments_;  ///< in insertion order; index = union-find element
  UnionFind components_;
  SegmentPointGrid grid_;
  int64_t next_serial_ = 0;
  int64_t point_pair_checks_ = 0;
};

/// Reference merge for tests and benchmarks: adds the views in order (same serials as a
/// MultiViewMerger fed the same AddView calls) and tests every pair of segments directly.
/// Returns the same objects as MultiViewMerger::Objects(); the same errors as AddView.
Result<std::vector<MergedObject>> MergeAllPairs(std::span<const MergeView> views,
                                                const MergeOptions& options = {});

/// [{"id", "members": [[view, segment], ...], "probabilities": {label: p}, "entropy",
/// "num_points"}, ...].
nlohmann::json MergedObjectsToJson(std::span<const MergedObject> objects);

}  // namespace affmap
