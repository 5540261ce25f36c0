// Uploads: meta and cloud checked, the pipeline run, the scan stored durably, its segments
// merged into objects; then (after the answer) its rays cast into the map's octree.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <limits>
#include <map>
#include <set>

#include "cloud_io/cloud_decode.h"
#include "service/service_internal.h"
#include "store/clock.h"

namespace affmap {
namespace {

using Clock = std::chrono::steady_clock;

double MillisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// A pose of the meta JSON, identity when absent; errors name the field.
Result<Pose> MetaPose(const nlohmann::json& meta, const char* key) {
  if (!meta.contains(key)) return Pose{};
  auto pose = PoseFromJson(meta[key]);
  if (!pose.ok())
    return Status(pose.status().code(), std::string(key) + ": " + pose.status().message());
  return pose;
}

std::string MetaString(const nlohmann::json& meta, const char* key) {
  auto it = meta.find(key);
  return it != meta.end() && it->is_string() ? it->get<std::string>() : std::string();
}

/// Per segment of a view: every point's index, the map-frame bbox, and merge samples.
struct SegmentGeometry {
  std::vector<uint32_t> point_indices;
  store::Vec3 bbox_min{}, bbox_max{};
  std::vector<Eigen::Vector3f> samples_map;
};

std::vector<SegmentGeometry> GatherSegments(const std::vector<int32_t>& point_segment,
                                            const std::vector<Eigen::Vector3f>& points_map,
                                            int num_segments, int max_samples) {
  std::vector<SegmentGeometry> segments(num_segments);
  const float inf = std::numeric_limits<float>::infinity();
  for (auto& s : segments) {
    s.bbox_min = {inf, inf, inf};
    s.bbox_max = {-inf, -inf, -inf};
  }
  for (uint32_t i = 0; i < point_segment.size(); ++i) {
    const int32_t s = point_segment[i];
    if (s < 0 || s >= num_segments) continue;
    SegmentGeometry& g = segments[s];
    g.point_indices.push_back(i);
    for (int axis = 0; axis < 3; ++axis) {
      g.bbox_min[axis] = std::min(g.bbox_min[axis], points_map[i][axis]);
      g.bbox_max[axis] = std::max(g.bbox_max[axis], points_map[i][axis]);
    }
  }
  for (auto& g : segments) {
    const size_t stride = std::max<size_t>(1, g.point_indices.size() / std::max(max_samples, 1));
    for (size_t k = 0; k < g.point_indices.size(); k += stride) {
      g.samples_map.push_back(points_map[g.point_indices[k]]);
    }
  }
  return segments;
}

}  // namespace

Result<UploadResult> AffmapService::Upload(UploadRequest request) {
  if (draining_) return Status(ErrorCode::kUnavailable, "the server is shutting down");
  auto promise = std::make_shared<std::promise<Result<UploadResult>>>();
  auto future = promise->get_future();
  auto shared = std::make_shared<UploadRequest>(std::move(request));
  const bool accepted = uploads_->TrySubmit([this, promise, shared] {
    std::function<void()> after;
    try {
      promise->set_value(Ingest(*shared, &after));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "affmapd: upload failed: %s\n", e.what());
      promise->set_value(Status(ErrorCode::kInternal, "the upload failed unexpectedly"));
      return;
    }
    if (after) after();
  });
  if (!accepted) {
    return Status(ErrorCode::kUnavailable,
                  "the upload queue is full (" + std::to_string(uploads_->Depth()) + " uploads)");
  }
  return future.get();
}

Result<UploadResult> AffmapService::Ingest(const UploadRequest& request,
                                           std::function<void()>* after) {
  auto sensor_pose = MetaPose(request.meta, "sensor_pose");
  if (!sensor_pose.ok()) return sensor_pose.status();
  auto base_pose = MetaPose(request.meta, "base_pose");
  if (!base_pose.ok()) return base_pose.status();

  StageTimings timings;
  auto start = Clock::now();
  const auto* bytes = reinterpret_cast<const uint8_t*>(request.cloud_bytes.data());
  auto decoded = DecodeCloudWithInfo(std::span(bytes, request.cloud_bytes.size()), config_.decode);
  if (!decoded.ok()) return Status(decoded.status().code(), "cloud: " + decoded.status().message());
  timings["decode"] = MillisecondsSince(start);

  // From taking the model to storing and merging its scores, no swap of the active model.
  const ModelSwapGate::UploadPass pass(swap_gate_);
  const std::shared_ptr<const ActiveModel> active = runtime_->Active();
  SegmentedView segmented;
  Eigen::MatrixXf features;
  auto prediction =
      PredictView(decoded->cloud, *sensor_pose, active->model.file().robot_profile,
                  runtime_->extractor(), active->model, runtime_->options(), &segmented, &features);
  if (!prediction.ok()) return prediction.status();
  timings.insert(prediction->timings_ms.begin(), prediction->timings_ms.end());

  auto state_or = EnsureMapState(request.map);
  if (!state_or.ok()) return state_or.status();
  MapState& state = **state_or;

  start = Clock::now();
  const Eigen::Isometry3f T_map_base = base_pose->ToIsometry().cast<float>();
  auto points_map = std::make_shared<std::vector<Eigen::Vector3f>>();
  points_map->reserve(segmented.points_base.size());
  for (const auto& p : segmented.points_base) points_map->push_back(T_map_base * p);
  const int num_segments = static_cast<int>(prediction->segments.size());
  std::vector<SegmentGeometry> geometry = GatherSegments(prediction->point_segment, *points_map,
                                                         num_segments, config_.merge_sample_points);

  store::ScanRecord scan;
  scan.map = request.map;
  scan.name = MetaString(request.meta, "name");
  scan.captured_at = MetaString(request.meta, "captured_at");
  scan.received_at = store::NowRfc3339();
  scan.format = decoded->info.format == CloudFormat::kPcd ? "pcd" : "ply";
  scan.sensor_pose_json = PoseToJson(*sensor_pose).dump();
  scan.base_pose_json = PoseToJson(*base_pose).dump();
  scan.width = decoded->cloud.width;
  scan.height = decoded->cloud.height;
  scan.num_points = static_cast<uint32_t>(decoded->cloud.size());
  scan.num_segments = num_segments;
  scan.bytes = request.cloud_bytes.size();
  scan.model_id = active->id;
  scan.cloud_bytes = request.cloud_bytes;
  scan.point_segment = prediction->point_segment;

  std::vector<store::SegmentRecord> records(num_segments);
  for (int s = 0; s < num_segments; ++s) {
    const SegmentPrediction& p = prediction->segments[s];
    store::SegmentRecord& r = records[s];
    r.map = request.map;
    r.index_in_scan = s;
    r.probabilities = p.probabilities;
    r.entropy = p.entropy;
    const Eigen::Vector3f centroid = T_map_base * p.centroid_base;
    r.centroid = {centroid.x(), centroid.y(), centroid.z()};
    r.bbox_min = geometry[s].bbox_min;
    r.bbox_max = geometry[s].bbox_max;
    r.num_points = p.num_points;
    r.point_indices = std::move(geometry[s].point_indices);
    r.features.resize(features.cols());
    for (Eigen::Index c = 0; c < features.cols(); ++c) r.features[c] = features(s, c);
  }

  scan.timings_json = nlohmann::json(timings).dump();
  std::lock_guard merge_lock(state.merge_mutex);
  if (Status stored = store_->InsertScan(scan, records); !stored.ok()) return stored;
  timings["store"] = MillisecondsSince(start);
  {
    std::lock_guard octree_lock(state.octree_mutex);
    state.octree_pending.insert(scan.id);
  }

  const float yaw = static_cast<float>(internal::YawOf(*base_pose));
  std::vector<SegmentSummary> summaries;
  std::vector<ViewSegment> merge_segments;
  for (int s = 0; s < num_segments; ++s) {
    const store::SegmentRecord& r = records[s];
    summaries.push_back({r.id, scan.id, r.index_in_scan, r.probabilities, r.entropy, r.centroid,
                         r.bbox_min, r.bbox_max, r.num_points, 0, yaw, std::nullopt});
    merge_segments.push_back({r.id, std::move(geometry[s].samples_map), r.probabilities,
                              static_cast<int64_t>(r.num_points)});
  }
  state.reads.AddSegments(std::move(summaries));
  start = Clock::now();
  if (Status merged = MergeScan(state, scan.id, std::move(merge_segments)); !merged.ok()) {
    std::fprintf(stderr, "affmapd: merge of scan %lld failed: %s\n",
                 static_cast<long long>(scan.id), merged.ToString().c_str());
  }
  timings["merge"] = MillisecondsSince(start);
  {
    std::lock_guard lock(stage_mutex_);
    for (const auto& [stage, ms] : timings) {
      stage_totals_[stage].first += ms;
      ++stage_totals_[stage].second;
    }
  }

  const Eigen::Vector3f origin_map = T_map_base * segmented.sensor_origin_base;
  const int64_t scan_id = scan.id;
  std::shared_ptr<MapState> state_ptr = *state_or;
  *after = [this, state_ptr, scan_id, points_map, origin_map] {
    InsertIntoOctree(*state_ptr, scan_id, *points_map, origin_map);
  };
  return UploadResult{scan.id, request.map, scan.num_points, scan.num_segments, timings};
}

void AffmapService::InsertIntoOctree(MapState& state, int64_t scan_id,
                                     const std::vector<Eigen::Vector3f>& points_map,
                                     const Eigen::Vector3f& origin_map) {
  if (auto inserted = state.Octree()->InsertScan(points_map, origin_map); !inserted.ok()) {
    std::fprintf(stderr, "affmapd: octree insertion of scan %lld failed: %s\n",
                 static_cast<long long>(scan_id), inserted.status().ToString().c_str());
  }
  std::lock_guard lock(state.octree_mutex);
  state.octree_pending.erase(scan_id);
  state.octree_last_scan_id = std::max(state.octree_last_scan_id, scan_id);
  ++state.scans_since_octree_save;
  const size_t due = std::max<size_t>(kMinScansPerOctreeSnapshot,
                                      state.Octree()->NumNodes() / kOctreeNodesPerSnapshotScan);
  if (static_cast<size_t>(state.scans_since_octree_save) >= due) SaveOctreeLocked(state);
}

void AffmapService::SaveOctreeLocked(MapState& state) {
  const int64_t complete = state.OctreeCompleteUpTo();
  // Counted from now on success or failure: a failing snapshot is tried again only when the
  // next one is due, not on every upload.
  state.scans_since_octree_save = 0;
  Result<std::string> snapshot = state.Octree()->WriteSnapshot();
  Status saved = snapshot.ok() ? store_->SaveOctree(state.record.name, *snapshot, complete)
                               : snapshot.status();
  if (!saved.ok()) {
    std::fprintf(stderr, "affmapd: octree snapshot of map %s failed: %s\n",
                 state.record.name.c_str(), saved.ToString().c_str());
  }
}

Status AffmapService::MergeScan(MapState& state, int64_t scan_id,
                                std::vector<ViewSegment> segments) {
  // A merger rebuilt from the stored scans is published whole: the stored objects may have
  // been grouped under other probabilities (before a re-scoring).
  const bool rebuilt = !state.merger;
  if (rebuilt) {
    if (Status status = RebuildMerger(state, scan_id); !status.ok()) return status;
  }
  Status merged = state.merger->AddView(static_cast<int>(scan_id), std::move(segments));
  if (merged.ok()) merged = rebuilt ? PublishObjects(state) : PublishObjectsOfScan(state, scan_id);
  // The per-scan publication trusts the published objects to be the merger's before the scan:
  // after a failure they may not be, so the next upload rebuilds and publishes whole.
  if (!merged.ok()) state.merger.reset();
  return merged;
}

namespace {

/// The store's records of merged objects, each under its smallest member segment id.
std::vector<store::ObjectRecord> ObjectRecordsOf(const std::string& map,
                                                 const std::vector<MergedObject>& objects) {
  std::vector<store::ObjectRecord> records;
  for (const MergedObject& object : objects) {
    store::ObjectRecord record;
    record.map = map;
    record.num_points = object.num_points;
    for (const SegmentKey& key : object.members) record.member_segments.push_back(key.segment_id);
    std::sort(record.member_segments.begin(), record.member_segments.end());
    record.id = record.member_segments.front();
    records.push_back(std::move(record));
  }
  return records;
}

/// The objects the members' segments belonged to that none of the records keeps: adding a view
/// only joins objects, so those were absorbed by one of the records.
std::vector<int64_t> AbsorbedObjectIds(const std::vector<store::ObjectRecord>& records,
                                       const std::vector<SegmentSummary>& members) {
  std::set<int64_t> kept;
  for (const store::ObjectRecord& record : records) kept.insert(record.id);
  std::set<int64_t> absorbed;
  for (const SegmentSummary& member : members) {
    if (member.object_id != 0 && !kept.contains(member.object_id))
      absorbed.insert(member.object_id);
  }
  return {absorbed.begin(), absorbed.end()};
}

/// Each record's summary from its members among segments (id ascending); the summary's
/// probabilities and entropy are copied back into the record.
std::vector<ObjectSummary> SummariseRecords(std::vector<store::ObjectRecord>& records,
                                            const std::vector<SegmentSummary>& segments,
                                            EntropyForm form) {
  std::vector<ObjectSummary> summaries;
  summaries.reserve(records.size());
  for (store::ObjectRecord& record : records) {
    summaries.push_back(internal::SummariseObject(record, segments, form));
    record.probabilities = summaries.back().probabilities;
    record.entropy = summaries.back().entropy;
  }
  return summaries;
}

}  // namespace

Status AffmapService::PublishObjects(MapState& state) {
  return StoreObjects(state, ObjectRecordsOf(state.record.name, state.merger->Objects()), false);
}

Status AffmapService::PublishObjectsOfScan(MapState& state, int64_t scan_id) {
  std::vector<store::ObjectRecord> records =
      ObjectRecordsOf(state.record.name, state.merger->ObjectsOfView(static_cast<int>(scan_id)));
  if (records.empty()) return Status::Ok();  // a scan without segments
  std::vector<int64_t> member_ids;
  for (const store::ObjectRecord& record : records) {
    member_ids.insert(member_ids.end(), record.member_segments.begin(),
                      record.member_segments.end());
  }
  const std::vector<SegmentSummary> members = state.reads.Segments(member_ids);
  std::vector<ObjectSummary> summaries = SummariseRecords(records, members, config_.entropy_form);
  const std::vector<int64_t> removed = AbsorbedObjectIds(records, members);
  if (Status stored = store_->UpdateObjects(state.record.name, records, removed); !stored.ok()) {
    return stored;
  }
  state.reads.ReplaceObjects(removed, std::move(summaries));
  return Status::Ok();
}

Status AffmapService::StoreObjects(MapState& state, std::vector<store::ObjectRecord> records,
                                   bool rewrite_all) {
  int64_t total = 0;
  std::map<int64_t, std::vector<int64_t>> previous;
  for (const ObjectSummary& object : state.reads.Objects(INT32_MAX, 0, &total)) {
    previous[object.id] = object.members;
  }
  for (auto& record : records) {
    std::sort(record.member_segments.begin(), record.member_segments.end());
  }
  std::vector<ObjectSummary> summaries =
      SummariseRecords(records, state.reads.AllSegments(), config_.entropy_form);
  std::vector<store::ObjectRecord> changed;
  for (const auto& record : records) {
    auto before = previous.find(record.id);
    const bool same = before != previous.end() && before->second == record.member_segments;
    if (before != previous.end()) previous.erase(before);
    if (rewrite_all || !same) changed.push_back(record);
  }
  std::vector<int64_t> removed;
  for (const auto& [id, members] : previous) removed.push_back(id);
  if (Status stored = store_->UpdateObjects(state.record.name, changed, removed); !stored.ok()) {
    return stored;
  }
  state.reads.SetObjects(std::move(summaries));
  return Status::Ok();
}

Status AffmapService::RescoreObjects(MapState& state) {
  std::lock_guard merge_lock(state.merge_mutex);
  int64_t total = 0;
  std::vector<store::ObjectRecord> records;
  for (const ObjectSummary& object : state.reads.Objects(INT32_MAX, 0, &total)) {
    store::ObjectRecord record;
    record.id = object.id;
    record.map = state.record.name;
    record.num_points = object.num_points;
    record.member_segments = object.members;
    records.push_back(std::move(record));
  }
  return StoreObjects(state, std::move(records), true);
}

Status AffmapService::RebuildMerger(MapState& state, int64_t skip_scan_id) {
  auto merger = std::make_unique<MultiViewMerger>(config_.merge);
  auto ids = store_->ScanIds(state.record.name);
  if (!ids.ok()) return ids.status();
  const std::vector<SegmentSummary> segments = state.reads.AllSegments();
  for (int64_t scan_id : *ids) {
    if (scan_id == skip_scan_id) continue;
    auto scan = store_->GetScan(state.record.name, scan_id, {.cloud = true, .point_segment = true});
    if (!scan.ok()) return scan.status();
    auto geometry = internal::GeometryOf(*scan, config_.decode);
    if (!geometry.ok()) return geometry.status();
    std::vector<ViewSegment> view;
    std::vector<const SegmentSummary*> by_index;
    for (const auto& s : segments) {
      if (s.scan_id != scan_id) continue;
      if (s.index_in_scan >= static_cast<int>(by_index.size()))
        by_index.resize(s.index_in_scan + 1);
      by_index[s.index_in_scan] = &s;
    }
    auto gathered = GatherSegments(geometry->point_segment, geometry->points_map,
                                   static_cast<int>(by_index.size()), config_.merge_sample_points);
    for (size_t index = 0; index < by_index.size(); ++index) {
      const SegmentSummary* s = by_index[index];
      if (s == nullptr || gathered[index].samples_map.empty()) continue;
      view.push_back({s->id, std::move(gathered[index].samples_map), s->probabilities,
                      static_cast<int64_t>(s->num_points)});
    }
    if (Status added = merger->AddView(static_cast<int>(scan_id), std::move(view)); !added.ok()) {
      return added;
    }
  }
  state.merger = std::move(merger);
  return Status::Ok();
}

Status AffmapService::RebuildOctree(MapState& state, int64_t after_scan_id) {
  auto ids = store_->ScanIds(state.record.name);
  if (!ids.ok()) return ids.status();
  std::shared_ptr<OccupancyMap> octree = state.Octree();
  if (after_scan_id == 0) {
    auto fresh = OccupancyMap::Create(internal::OctreeConfigOf(state.record, config_));
    if (!fresh.ok()) return fresh.status();
    octree = std::move(fresh).value();
  }
  int64_t last = after_scan_id;
  for (int64_t scan_id : *ids) {
    if (scan_id <= after_scan_id) continue;
    auto scan = store_->GetScan(state.record.name, scan_id, {.cloud = true, .point_segment = true});
    if (!scan.ok()) return scan.status();
    auto geometry = internal::GeometryOf(*scan, config_.decode);
    if (!geometry.ok()) return geometry.status();
    (void)octree->InsertScan(geometry->points_map, geometry->sensor_origin_map);
    last = scan_id;
  }
  state.SetOctree(octree);
  std::lock_guard lock(state.octree_mutex);
  state.octree_last_scan_id = last;
  if (last != after_scan_id) SaveOctreeLocked(state);
  return Status::Ok();
}

Status AffmapService::DeleteScan(const std::string& map, int64_t id) {
  auto state_or = MapOrError(map);
  if (!state_or.ok()) return state_or.status();
  MapState& state = **state_or;
  {
    std::lock_guard merge_lock(state.merge_mutex);
    if (Status deleted = store_->DeleteScan(map, id); !deleted.ok()) return deleted;
    state.reads.RemoveScan(id);
    Status merged =
        state.merger ? state.merger->RemoveView(static_cast<int>(id)) : RebuildMerger(state, 0);
    if (merged.ok()) merged = PublishObjects(state);
    if (!merged.ok()) {
      state.merger.reset();  // the next upload rebuilds and publishes whole
      std::fprintf(stderr, "affmapd: objects of map %s not updated: %s\n", map.c_str(),
                   merged.ToString().c_str());
    }
  }
  // A fresh octree from the remaining scans, swapped in whole: queries go on meanwhile.
  std::lock_guard merge_lock(state.merge_mutex);
  if (Status rebuilt = RebuildOctree(state, 0); !rebuilt.ok()) {
    std::fprintf(stderr, "affmapd: octree rebuild of map %s failed: %s\n", map.c_str(),
                 rebuilt.ToString().c_str());
  }
  return Status::Ok();
}

}  // namespace affmap
