// Reads: scans from the store, segments, objects and candidates from the read models,
// occupancy from the octrees.
#include <cmath>
#include <cstring>

#include "grouping/kmeans_tree.h"
#include "service/service_internal.h"

namespace affmap {
namespace {

/// Global segment ids of a scan, by index in the scan.
std::vector<int64_t> SegmentIdsByIndex(const MapReadModel& reads, int64_t scan_id) {
  SegmentFilter filter;
  filter.scan = scan_id;
  filter.limit = std::numeric_limits<int>::max();
  std::vector<int64_t> ids;
  for (const auto& s : reads.Query(filter, nullptr)) {
    if (s.index_in_scan >= static_cast<int>(ids.size())) ids.resize(s.index_in_scan + 1, -1);
    ids[s.index_in_scan] = s.id;
  }
  return ids;
}

void AppendLittleEndian(std::string& out, const void* value, size_t size) {
  out.append(static_cast<const char*>(value), size);  // x86-64 and aarch64 are little-endian
}

}  // namespace

Result<std::vector<store::ScanRecord>> AffmapService::ListScans(const std::string& map, int limit,
                                                                int offset, int64_t* total) const {
  if (auto state = MapOrError(map); !state.ok()) return state.status();
  return store_->ListScans(map, limit, offset, total);
}

Result<store::ScanRecord> AffmapService::GetScan(const std::string& map, int64_t id) const {
  if (auto state = MapOrError(map); !state.ok()) return state.status();
  return store_->GetScan(map, id);
}

Result<store::ScanRecord> AffmapService::Segmentation(const std::string& map, int64_t id) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  auto scan = store_->GetScan(map, id, {.cloud = false, .point_segment = true});
  if (!scan.ok()) return scan.status();
  const std::vector<int64_t> ids = SegmentIdsByIndex((*state)->reads, id);
  for (int32_t& segment : scan->point_segment) {
    if (segment >= 0 && segment < static_cast<int32_t>(ids.size())) {
      segment = static_cast<int32_t>(ids[segment]);
    } else {
      segment = -1;
    }
  }
  return scan;
}

Result<std::string> AffmapService::CloudBinary(const std::string& map, int64_t id,
                                               size_t max_points) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  auto scan = store_->GetScan(map, id, {.cloud = true, .point_segment = true});
  if (!scan.ok()) return scan.status();
  auto geometry = internal::GeometryOf(*scan, config_.decode);
  if (!geometry.ok()) return geometry.status();
  const std::vector<int64_t> ids = SegmentIdsByIndex((*state)->reads, id);
  std::vector<uint32_t> valid;
  for (uint32_t i = 0; i < geometry->points_map.size(); ++i) {
    if (geometry->points_map[i].allFinite()) valid.push_back(i);
  }
  const size_t stride =
      max_points == 0 || valid.size() <= max_points ? 1 : (valid.size() + max_points - 1) / max_points;
  const uint32_t count = static_cast<uint32_t>((valid.size() + stride - 1) / stride);
  std::string out = "AFMC";
  const uint32_t version = 1;
  AppendLittleEndian(out, &version, 4);
  AppendLittleEndian(out, &count, 4);
  out.reserve(12 + size_t{count} * 20);
  for (size_t k = 0; k < valid.size(); k += stride) {
    const uint32_t i = valid[k];
    AppendLittleEndian(out, geometry->points_map[i].data(), 12);
    const int32_t local = i < geometry->point_segment.size() ? geometry->point_segment[i] : -1;
    const int32_t segment =
        local >= 0 && local < static_cast<int32_t>(ids.size()) ? static_cast<int32_t>(ids[local]) : -1;
    AppendLittleEndian(out, &segment, 4);
    const uint32_t rgb = i < geometry->rgb.size() ? geometry->rgb[i] : 0x808080u;
    AppendLittleEndian(out, &rgb, 4);
  }
  return out;
}

Result<std::vector<SegmentSummary>> AffmapService::Segments(const std::string& map,
                                                            const SegmentFilter& filter,
                                                            int64_t* total) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  return (*state)->reads.Query(filter, total);
}

Result<SegmentDetail> AffmapService::Segment(const std::string& map, int64_t id) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  auto summary = (*state)->reads.Segment(id);
  if (!summary) {
    return Status(ErrorCode::kNotFound,
                  "segment " + std::to_string(id) + " not found in map '" + map + "'");
  }
  auto record = store_->GetSegment(map, id);
  if (!record.ok()) return record.status();
  SegmentDetail detail{*summary, {}};
  const auto& names = FeatureNames();
  for (size_t i = 0; i < names.size() && i < record->features.size(); ++i) {
    detail.features.emplace_back(names[i], record->features[i]);
  }
  return detail;
}

Result<std::vector<int64_t>> AffmapService::PutLabels(const std::string& map, int64_t segment_id,
                                                      const store::LabelRecord& labels,
                                                      bool whole_object) {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  auto segment = (*state)->reads.Segment(segment_id);
  if (!segment) {
    return Status(ErrorCode::kNotFound,
                  "segment " + std::to_string(segment_id) + " not found in map '" + map + "'");
  }
  // Under the map's lock, so that a scan deleted meanwhile cannot take members from under us.
  std::lock_guard merge_lock((*state)->merge_mutex);
  std::vector<int64_t> ids = {segment_id};
  if (whole_object && segment->object_id != 0) {
    if (auto object = (*state)->reads.Object(segment->object_id)) ids = object->members;
  }
  std::erase_if(ids, [&](int64_t id) { return !(*state)->reads.Segment(id).has_value(); });
  if (ids.empty()) {
    return Status(ErrorCode::kNotFound,
                  "segment " + std::to_string(segment_id) + " not found in map '" + map + "'");
  }
  if (Status stored = store_->PutLabels(map, ids, labels); !stored.ok()) return stored;
  (*state)->reads.SetLabels(ids, labels);
  return ids;
}

Result<std::vector<CandidateAnswer>> AffmapService::Candidates(const std::string& map,
                                                               const CandidateQuery& query) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  CandidateQuery with_form = query;
  with_form.entropy_form = config_.entropy_form;
  return (*state)->reads.Candidates(with_form);
}

Result<std::vector<ObjectSummary>> AffmapService::Objects(const std::string& map, int limit,
                                                          int offset, int64_t* total) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  return (*state)->reads.Objects(limit, offset, total);
}

Result<ObjectSummary> AffmapService::Object(const std::string& map, int64_t id) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  auto object = (*state)->reads.Object(id);
  if (!object) {
    return Status(ErrorCode::kNotFound,
                  "object " + std::to_string(id) + " not found in map '" + map + "'");
  }
  return *object;
}

Result<nlohmann::json> AffmapService::Tree(const std::string& map,
                                           const KMeansTreeOptions& tree_options) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  std::vector<LabelProbabilities> labels;
  std::vector<int64_t> members;
  for (const auto& s : (*state)->reads.AllSegments()) {
    labels.push_back(s.probabilities);
    members.push_back(s.id);
  }
  KMeansTreeOptions options = tree_options;
  options.entropy_form = config_.entropy_form;
  auto tree = BuildKMeansTree(labels, members, options);
  if (!tree.ok()) return tree.status();
  nlohmann::json json = KMeansTreeToJson(*tree);
  json["map"] = map;
  return json;
}

Result<std::string> AffmapService::OctomapBinary(const std::string& map) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  return (*state)->Octree()->WriteBinary();
}

Result<OccupancyAnswer> AffmapService::Occupancy(const std::string& map,
                                                 const Eigen::Vector3f& point) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  return (*state)->Octree()->Query(point);
}

Result<std::vector<Eigen::Vector3f>> AffmapService::Voxels(const std::string& map,
                                                           size_t max_voxels) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  return (*state)->Octree()->OccupiedVoxels(max_voxels);
}

Result<double> AffmapService::Resolution(const std::string& map) const {
  auto state = MapOrError(map);
  if (!state.ok()) return state.status();
  return (*state)->record.resolution_m;
}

}  // namespace affmap
