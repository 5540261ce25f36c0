// The in-memory read side of one map: a summary of every segment and object, kept in step with
// the store, so that segment and candidate queries never touch SQLite or wait for a pipeline.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "core/labels.h"
#include "core/status.h"
#include "grouping/entropy.h"
#include "store/store.h"

namespace affmap {

/// What queries need of one segment (map frame).
struct SegmentSummary {
  int64_t id = 0;
  int64_t scan_id = 0;
  int32_t index_in_scan = 0;  ///< the pipeline's segment index within its scan
  LabelProbabilities probabilities{};
  double entropy = 0;
  store::Vec3 centroid{};
  store::Vec3 bbox_min{}, bbox_max{};
  uint32_t num_points = 0;
  int64_t object_id = 0;   ///< 0: none
  float scan_yaw_rad = 0;  ///< heading of the base that scanned it, in the map frame
  std::optional<store::LabelRecord> labels;
};

/// What queries need of one object.
struct ObjectSummary {
  int64_t id = 0;
  LabelProbabilities probabilities{};
  double entropy = 0;
  int64_t num_points = 0;
  store::Vec3 centroid{};
  store::Vec3 bbox_min{}, bbox_max{};
  std::vector<int64_t> members;  ///< segment ids, ascending
  std::vector<int64_t> scans;    ///< scan ids, ascending
};

/// Filters of a segment list.
struct SegmentFilter {
  std::optional<int64_t> scan;
  std::optional<int> affordance;  ///< with min_probability
  float min_probability = 0;
  std::optional<std::array<float, 6>> bbox;  ///< min x y z, max x y z: centroid inside
  int limit = 100;
  int offset = 0;
};

/// A robot standing at (x, y) facing yaw, in the map frame.
struct RobotPose2d {
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

/// Options of a candidate query.
struct CandidateQuery {
  int affordance = kLiftable;
  bool objects = false;  ///< rank objects instead of segments
  int limit = 10;
  float min_probability = 0;
  std::optional<RobotPose2d> robot_pose;
  EntropyForm entropy_form = EntropyForm::kBernoulli;
};

/// One ranked candidate.
struct CandidateAnswer {
  int64_t id = 0;
  float probability = 0;
  double entropy = 0;
  double score = 0;
  store::Vec3 centroid{};
};

/// The read model of one map. Readers take an immutable snapshot (a shared pointer copied under
/// a tiny lock) and never wait for a writer; a writer copies the snapshot, changes the copy and
/// publishes it, so a steady query load cannot starve uploads. Rankings without a robot pose are
/// cached per snapshot, affordance and level.
class MapReadModel {
 public:
  MapReadModel();
  /// Adds segments (in linear time when their ids are above every id held, as uploads' are).
  void AddSegments(std::vector<SegmentSummary> segments);
  /// Drops a scan's segments.
  void RemoveScan(int64_t scan_id);
  /// Sets the labels of some segments.
  void SetLabels(std::span<const int64_t> segment_ids, const store::LabelRecord& labels);
  /// Replaces new probabilities and entropies (re-scoring).
  void SetScores(std::span<const store::SegmentScore> scores);
  /// Replaces the objects; segments take their object ids.
  void SetObjects(std::vector<ObjectSummary> objects);
  /// Drops the removed objects and puts the upserted ones in place (replacing any of the same
  /// id); their segments take the new object ids, the removed ones' other segments none.
  void ReplaceObjects(std::span<const int64_t> removed_ids, std::vector<ObjectSummary> upserted);

  /// A page of segments (id ascending) and the total that pass the filter.
  std::vector<SegmentSummary> Query(const SegmentFilter& filter, int64_t* total) const;
  /// One segment.
  std::optional<SegmentSummary> Segment(int64_t id) const;
  /// Every segment (a copy).
  std::vector<SegmentSummary> AllSegments() const;
  /// The segments of these ids that are held (copies), id ascending.
  std::vector<SegmentSummary> Segments(std::span<const int64_t> ids) const;
  /// A page of objects (id ascending) and the total.
  std::vector<ObjectSummary> Objects(int limit, int offset, int64_t* total) const;
  /// One object.
  std::optional<ObjectSummary> Object(int64_t id) const;
  /// Ranked candidates.
  Result<std::vector<CandidateAnswer>> Candidates(const CandidateQuery& query) const;
  /// Number of segments and of objects.
  size_t NumSegments() const;
  size_t NumObjects() const;

 private:
  struct Snapshot;
  std::shared_ptr<const Snapshot> Current() const;
  /// Copies the current snapshot, lets change() edit the copy, publishes it.
  void Modify(const std::function<void(Snapshot&)>& change);

  mutable std::mutex pointer_mutex_;  ///< guards data_ (the pointer only)
  std::mutex writer_mutex_;           ///< one writer at a time
  std::shared_ptr<const Snapshot> data_;
};

}  // namespace affmap
