// A map's live state rebuilt from the store at start, and small shared helpers.
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "cloud_io/cloud_decode.h"
#include "service/service_internal.h"

namespace affmap::internal {

Result<Pose> PoseFromText(const std::string& text) {
  if (text.empty()) return Pose{};
  auto json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded()) return Status(ErrorCode::kInternal, "stored pose is not JSON");
  return PoseFromJson(json);
}

double YawOf(const Pose& pose) {
  const Eigen::Vector3d forward = pose.q * Eigen::Vector3d::UnitX();
  return std::atan2(forward.y(), forward.x());
}

OccupancyMapConfig OctreeConfigOf(const store::MapRecord& record, const ServiceConfig& config) {
  OccupancyMapConfig octree = config.map;
  octree.resolution_m = record.resolution_m;
  octree.max_range_m = record.max_range_m;
  return octree;
}

ObjectSummary SummariseObject(const store::ObjectRecord& object,
                              const std::vector<SegmentSummary>& segments_by_id, EntropyForm form) {
  ObjectSummary summary;
  summary.id = object.id;
  summary.probabilities = object.probabilities;
  summary.entropy = object.entropy;
  summary.num_points = object.num_points;
  summary.members = object.member_segments;
  std::sort(summary.members.begin(), summary.members.end());
  const float inf = std::numeric_limits<float>::infinity();
  summary.bbox_min = {inf, inf, inf};
  summary.bbox_max = {-inf, -inf, -inf};
  double weight = 0;
  std::array<double, 3> weighted{};
  std::array<double, kNumLabels> weighted_probabilities{};
  for (int64_t member : summary.members) {
    auto it = std::lower_bound(segments_by_id.begin(), segments_by_id.end(), member,
                               [](const SegmentSummary& s, int64_t id) { return s.id < id; });
    if (it == segments_by_id.end() || it->id != member) continue;
    summary.scans.push_back(it->scan_id);
    for (int l = 0; l < kNumLabels; ++l) {
      weighted_probabilities[l] += it->probabilities[l] * static_cast<double>(it->num_points);
    }
    for (int axis = 0; axis < 3; ++axis) {
      weighted[axis] += it->centroid[axis] * it->num_points;
      summary.bbox_min[axis] = std::min(summary.bbox_min[axis], it->bbox_min[axis]);
      summary.bbox_max[axis] = std::max(summary.bbox_max[axis], it->bbox_max[axis]);
    }
    weight += it->num_points;
  }
  if (weight > 0) {
    for (int axis = 0; axis < 3; ++axis) summary.centroid[axis] = weighted[axis] / weight;
    for (int l = 0; l < kNumLabels; ++l) {
      summary.probabilities[l] = static_cast<float>(weighted_probabilities[l] / weight);
    }
    summary.entropy = LabelEntropy(summary.probabilities, form);
  }
  std::sort(summary.scans.begin(), summary.scans.end());
  summary.scans.erase(std::unique(summary.scans.begin(), summary.scans.end()), summary.scans.end());
  return summary;
}

namespace {

Result<std::vector<SegmentSummary>> LoadSegmentSummaries(const store::Store& store,
                                                         const std::string& map) {
  auto segments = store.ListSegments(map);
  if (!segments.ok()) return segments.status();
  int64_t total = 0;
  auto scans = store.ListScans(map, std::numeric_limits<int>::max(), 0, &total);
  if (!scans.ok()) return scans.status();
  std::unordered_map<int64_t, float> yaw_of_scan;
  for (const auto& scan : *scans) {
    auto pose = PoseFromText(scan.base_pose_json);
    yaw_of_scan[scan.id] = pose.ok() ? static_cast<float>(YawOf(*pose)) : 0.0f;
  }
  std::vector<SegmentSummary> summaries;
  summaries.reserve(segments->size());
  for (const auto& record : *segments) {
    SegmentSummary s;
    s.id = record.id;
    s.scan_id = record.scan_id;
    s.index_in_scan = record.index_in_scan;
    s.probabilities = record.probabilities;
    s.entropy = record.entropy;
    s.centroid = record.centroid;
    s.bbox_min = record.bbox_min;
    s.bbox_max = record.bbox_max;
    s.num_points = record.num_points;
    s.object_id = record.object_id.value_or(0);
    s.scan_yaw_rad = yaw_of_scan[record.scan_id];
    s.labels = record.labels;
    summaries.push_back(std::move(s));
  }
  return summaries;
}

}  // namespace

Result<std::shared_ptr<MapState>> LoadMapState(const store::Store& store,
                                               const store::MapRecord& record,
                                               const ServiceConfig& config) {
  auto state = std::make_shared<MapState>();
  state->record = record;
  auto summaries = LoadSegmentSummaries(store, record.name);
  if (!summaries.ok()) return summaries.status();
  auto objects = store.ListObjects(record.name);
  if (!objects.ok()) return objects.status();
  std::vector<ObjectSummary> object_summaries;
  for (const auto& object : *objects) {
    object_summaries.push_back(SummariseObject(object, *summaries, config.entropy_form));
  }
  state->reads.AddSegments(std::move(summaries).value());
  state->reads.SetObjects(std::move(object_summaries));

  const OccupancyMapConfig octree_config = OctreeConfigOf(record, config);
  if (auto snapshot = store.LoadOctree(record.name); snapshot.ok()) {
    auto octree = OccupancyMap::FromSnapshot(octree_config, snapshot->first);
    if (octree.ok()) {
      state->SetOctree(std::move(octree).value());
      state->octree_last_scan_id = snapshot->second;
    } else {
      std::fprintf(stderr,
                   "affmapd: map %s: octree snapshot not used (%s); rebuilding it from the scans\n",
                   record.name.c_str(), octree.status().ToString().c_str());
    }
  }
  if (!state->Octree()) {
    auto octree = OccupancyMap::Create(octree_config);
    if (!octree.ok()) return octree.status();
    state->SetOctree(std::move(octree).value());
    state->octree_last_scan_id = 0;
  }
  return state;
}

Result<ScanGeometry> GeometryOf(const store::ScanRecord& scan, const DecodeLimits& limits) {
  auto cloud = DecodeCloud(
      std::span(reinterpret_cast<const uint8_t*>(scan.cloud_bytes.data()), scan.cloud_bytes.size()),
      limits);
  if (!cloud.ok()) return cloud.status();
  auto sensor = PoseFromText(scan.sensor_pose_json);
  if (!sensor.ok()) return sensor.status();
  auto base = PoseFromText(scan.base_pose_json);
  if (!base.ok()) return base.status();
  const Eigen::Isometry3f T_map_sensor = base->Compose(*sensor).ToIsometry().cast<float>();
  ScanGeometry geometry;
  geometry.points_map.reserve(cloud->points.size());
  for (const auto& p : cloud->points) geometry.points_map.push_back(T_map_sensor * p);
  geometry.point_segment = scan.point_segment;
  geometry.rgb = std::move(cloud->rgb);
  geometry.sensor_origin_map = T_map_sensor.translation();
  return geometry;
}

}  // namespace affmap::internal
