#include "api/json_views.h"

#include <algorithm>

#include "learning/model_file.h"

namespace affmap::api {
namespace {

nlohmann::json Vec3Json(const store::Vec3& v) { return {v[0], v[1], v[2]}; }

nlohmann::json ParseOr(const std::string& text, nlohmann::json fallback) {
  if (text.empty()) return fallback;
  auto json = nlohmann::json::parse(text, nullptr, false);
  return json.is_discarded() ? fallback : json;
}

nlohmann::json NullIfEmpty(const std::string& text) {
  return text.empty() ? nlohmann::json(nullptr) : nlohmann::json(text);
}

}  // namespace

nlohmann::json ProbabilitiesJson(const LabelProbabilities& probabilities) {
  nlohmann::json json = nlohmann::json::object();
  for (int l = 0; l < kNumLabels; ++l) json[std::string(kLabelNames[l])] = probabilities[l];
  return json;
}

nlohmann::json LabelsJson(const store::LabelRecord& labels) {
  nlohmann::json json = nlohmann::json::object();
  for (int l = 0; l < kNumLabels; ++l) json[std::string(kLabelNames[l])] = labels.labels[l];
  json["by"] = labels.by;
  json["at"] = labels.at;
  return json;
}

nlohmann::json MapJson(const MapInfo& map) {
  return {{"name", map.record.name},         {"num_scans", map.num_scans},
          {"num_segments", map.num_segments}, {"num_objects", map.num_objects},
          {"octree_pending_scans", map.octree_pending_scans},
          {"resolution_m", map.record.resolution_m}, {"max_range_m", map.record.max_range_m},
          {"created_at", map.record.created_at}};
}

nlohmann::json ScanJson(const store::ScanRecord& scan) {
  return {{"id", scan.id},
          {"map", scan.map},
          {"name", scan.name},
          {"captured_at", NullIfEmpty(scan.captured_at)},
          {"received_at", scan.received_at},
          {"format", scan.format},
          {"bytes", scan.bytes},
          {"width", scan.width},
          {"height", scan.height},
          {"num_points", scan.num_points},
          {"num_segments", scan.num_segments},
          {"sensor_pose", ParseOr(scan.sensor_pose_json, nullptr)},
          {"base_pose", ParseOr(scan.base_pose_json, nullptr)},
          {"timings_ms", ParseOr(scan.timings_json, nlohmann::json::object())},
          {"model_id", scan.model_id}};
}

nlohmann::json SegmentJson(const SegmentSummary& s) {
  return {{"id", s.id},
          {"scan", s.scan_id},
          {"object", s.object_id != 0 ? nlohmann::json(s.object_id) : nlohmann::json(nullptr)},
          {"probabilities", ProbabilitiesJson(s.probabilities)},
          {"entropy", s.entropy},
          {"centroid", Vec3Json(s.centroid)},
          {"bbox", {{"min", Vec3Json(s.bbox_min)}, {"max", Vec3Json(s.bbox_max)}}},
          {"num_points", s.num_points},
          {"labels", s.labels ? LabelsJson(*s.labels) : nlohmann::json(nullptr)}};
}

nlohmann::json ObjectJson(const ObjectSummary& o) {
  return {{"id", o.id},
          {"probabilities", ProbabilitiesJson(o.probabilities)},
          {"entropy", o.entropy},
          {"num_points", o.num_points},
          {"centroid", Vec3Json(o.centroid)},
          {"bbox", {{"min", Vec3Json(o.bbox_min)}, {"max", Vec3Json(o.bbox_max)}}},
          {"members", o.members},
          {"scans", o.scans}};
}

nlohmann::json ModelJson(const store::ModelRecord& model, bool active) {
  nlohmann::json json = {{"id", model.id},
                         {"name", model.name},
                         {"source", model.source},
                         {"created_at", model.created_at},
                         {"active", active},
                         {"metrics", ParseOr(model.metrics_json, nullptr)}};
  if (!model.model_json.empty()) {
    if (auto file = ParseModelFile(model.model_json); file.ok()) {
      json["classifier"] = file->classifier_name;
      json["num_features"] = file->feature_names.size();
      json["num_members"] = std::max<size_t>(1, file->members.size());
    }
  }
  return json;
}

nlohmann::json JobJson(const store::JobRecord& job) {
  return {{"id", job.id},
          {"kind", job.kind},
          {"state", job.state},
          {"progress", job.progress},
          {"message", job.message},
          {"created_at", job.created_at},
          {"updated_at", job.updated_at},
          {"result", ParseOr(job.result_json, nullptr)},
          {"error", ParseOr(job.error_json, nullptr)}};
}

nlohmann::json UploadJson(const UploadResult& upload) {
  return {{"id", upload.id},
          {"map", upload.map},
          {"num_points", upload.num_points},
          {"num_segments", upload.num_segments},
          {"timings_ms", upload.timings_ms}};
}

nlohmann::json PageJson(const char* key, nlohmann::json items, int64_t total, int limit,
                        int offset) {
  return {{key, std::move(items)}, {"total", total}, {"limit", limit}, {"offset", offset}};
}

}  // namespace affmap::api
