// Small valid examples of every response body of docs/server-api.md, and the one-field edits
// that make each of them invalid.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace affmap::schema_test {

using nlohmann::json;

inline json Probabilities(double p) {
  return {{"pushable_forward", p}, {"pushable_backward", p}, {"pushable_left", p},
          {"pushable_right", p},   {"liftable", p},          {"graspable", p}};
}

inline json Pose() { return {{"t", {0.5, -1, 0}}, {"q", {1, 0, 0, 0}}}; }

inline json LabelsExample() {
  return {{"pushable_forward", true}, {"pushable_backward", true},
          {"pushable_left", false},   {"pushable_right", false},
          {"liftable", true},         {"graspable", false},
          {"by", "anonymous"},        {"at", "2026-12-12T01:02:03.456Z"}};
}

inline json MapExample() {
  return {{"name", "office"},          {"num_scans", 2},
          {"num_segments", 31},        {"num_objects", 12},
          {"octree_pending_scans", 0}, {"resolution_m", 0.05},
          {"max_range_m", 5},          {"created_at", "2026-12-12T01:02:03Z"}};
}

inline json ScanExample() {
  return {{"id", 7},
          {"map", "office"},
          {"name", "view 3"},
          {"captured_at", nullptr},
          {"received_at", "2026-12-12T01:02:03.456Z"},
          {"format", "pcd"},
          {"bytes", 4915200},
          {"width", 640},
          {"height", 480},
          {"num_points", 254000},
          {"num_segments", 17},
          {"sensor_pose", Pose()},
          {"base_pose", Pose()},
          {"timings_ms", {{"decode", 12.5}, {"segment", 220}}},
          {"model_id", 1}};
}

inline json SegmentExample() {
  return {{"id", 41},
          {"scan", 7},
          {"object", nullptr},
          {"probabilities", Probabilities(0.25)},
          {"entropy", 3.1},
          {"centroid", {1, 2, 0.5}},
          {"bbox", {{"min", {0.8, 1.7, 0}}, {"max", {1.2, 2.3, 1}}}},
          {"num_points", 1200},
          {"labels", LabelsExample()}};
}

inline json ObjectExample() {
  return {{"id", 3},
          {"probabilities", Probabilities(0.75)},
          {"entropy", 2.0},
          {"num_points", 2400},
          {"centroid", {1, 2, 0.5}},
          {"bbox", {{"min", {0, 0, 0}}, {"max", {1, 1, 1}}}},
          {"members", {41, 58}},
          {"scans", {7, 9}}};
}

inline json Table2Example() {
  json labels = json::array();
  for (const char* label : {"pushable_forward", "pushable_backward", "pushable_left",
                            "pushable_right", "liftable", "graspable"}) {
    labels.push_back({{"label", label},
                      {"tp", 10},
                      {"fp", 2},
                      {"fn", 3},
                      {"tn", 40},
                      {"precision", 0.83},
                      {"recall", 0.77},
                      {"weighted_precision", 0.9},
                      {"weighted_recall", 0.91}});
  }
  return {{"threshold", 0.5},
          {"segments", 55},
          {"labels", labels},
          {"average",
           {{"precision", 0.83},
            {"recall", 0.77},
            {"weighted_precision", 0.9},
            {"weighted_recall", 0.91}}}};
}

inline json JobExample() {
  return {{"id", 5},
          {"kind", "train"},
          {"state", "succeeded"},
          {"progress", 1.0},
          {"message", "done"},
          {"created_at", "2026-12-12T01:02:03Z"},
          {"updated_at", "2026-12-12T01:05:00Z"},
          {"result", {{"model_id", 2}, {"table2", Table2Example()}}},
          {"error", nullptr}};
}

inline json ModelExample() {
  return {{"id", 2},
          {"name", "office v2"},
          {"classifier", "logreg"},
          {"created_at", "2026-12-12T01:05:00Z"},
          {"active", true},
          {"num_features", 19},
          {"num_members", 1},
          {"metrics", Table2Example()},
          {"source", "trained"}};
}

inline json NodeExample(int id, int parent, bool leaf) {
  return {{"id", id},
          {"parent", parent},
          {"depth", parent < 0 ? 0 : 1},
          {"entropy", 1.5},
          {"centroid", Probabilities(0.5)},
          {"members", {41, 58}},
          {"children", leaf ? json::array() : json{1}},
          {"leaf", leaf}};
}

/// A valid example of a response body and an edit that must fail with a message starting
/// with `expected`.
struct ResponseCase {
  std::string schema;    ///< a schema name for SchemaSet::Validate
  json valid;            ///< passes
  std::string pointer;   ///< JSON pointer of the field to edit
  json bad_value;        ///< the edit; a null json with erase = true removes the field
  bool erase;            ///< remove the field instead of replacing it
  std::string expected;  ///< prefix of the error message
};

inline std::vector<ResponseCase> ResponseCases() {
  const std::string c = "common.schema.json#/$defs/";
  json segment_detail = SegmentExample();
  segment_detail["features"] = {{"height_m", 0.4}, {"planarity", nullptr}};
  json model_detail = ModelExample();
  model_detail["feature_names"] = {"height_m", "planarity"};
  model_detail["training_options"] = {{"l2", 1.0}, {"positive_weight", 0.7}};
  model_detail["log_odds_offsets"] = {0.1, -0.2, 0.0, 0.0, 0.3, 0.0};
  model_detail["pipeline_differences"] = {
      "features_context.grouping: trained with \"rules\", this run uses its default"};
  json failed_job = JobExample();
  failed_job["state"] = "failed";
  failed_job["result"] = nullptr;
  failed_job["error"] = {{"code", "invalid_value"}, {"message", "no labelled segments"}};
  json candidate = {
      {"rank", 1},     {"kind", "segment"},      {"id", 41}, {"probability", 0.9}, {"entropy", 0.4},
      {"score", 0.85}, {"centroid", {1, 2, 0.5}}};
  json plugin = {{"name", "features_paper"},
                 {"kind", "features"},
                 {"version", "1.0.0"},
                 {"abi", "1.0"},
                 {"path", "/usr/lib/affmap/plugins/x.so"},
                 {"status", "loaded"},
                 {"error", nullptr},
                 {"features", {"height_m"}}};
  auto page = [](const char* key, json item) {
    return json{{key, {std::move(item)}}, {"total", 1}, {"limit", 100}, {"offset", 0}};
  };
  return {
      {c + "Map", MapExample(), "/resolution_m", 5, false, "resolution_m: must be <= 1"},
      {c + "Map", MapExample(), "/created_at", nullptr, true,
       "(root): missing required field 'created_at'"},
      {c + "Scan", ScanExample(), "/format", "las", false, "format: must be one of pcd, ply"},
      {c + "Scan",
       ScanExample(),
       "/sensor_pose/q",
       {1, 0, 0},
       false,
       "sensor_pose.q: expected 4 items, got 3"},
      {c + "Object", ObjectExample(), "/members", json::array(), false,
       "members: expected at least 1 items"},
      {c + "Job", JobExample(), "/state", "done", false,
       "state: must be one of queued, running, succeeded, failed"},
      {c + "Job", failed_job, "/error/code", 3, false, "error.code: expected string, got integer"},
      {c + "Job", JobExample(), "/result/table2/labels/2/tp", -1, false,
       "result.table2.labels[2].tp: must be >= 0, got -1"},
      {c + "error",
       {{"error", {{"code", "not_found"}, {"message", "no map 'x'"}}}},
       "/error/code",
       "missing",
       false,
       "error.code: must be one of bad_request"},
      {"maps_list.schema.json",
       {{"maps", {MapExample()}}},
       "/maps/0/name",
       "../etc",
       false,
       "maps[0].name: does not match pattern"},
      {"scan_created.schema.json",
       {{"id", 7},
        {"map", "office"},
        {"num_points", 254000},
        {"num_segments", 17},
        {"timings_ms", {{"decode", 12.5}}}},
       "/timings_ms/decode",
       -1,
       false,
       "timings_ms.decode: must be >= 0, got -1"},
      {"scans_list.schema.json", page("scans", ScanExample()), "/limit", 0, false,
       "limit: must be >= 1, got 0"},
      {"deleted.schema.json", {{"deleted", 7}}, "/deleted", 0, false, "deleted: must be >= 1"},
      {"segmentation.schema.json",
       {{"scan", 7}, {"width", 3}, {"height", 1}, {"point_segment", {41, -1, 41}}},
       "/point_segment/1",
       -2,
       false,
       "point_segment[1]: must be >= -1, got -2"},
      {"segments_list.schema.json", page("segments", SegmentExample()),
       "/segments/0/probabilities/liftable", 1.5, false,
       "segments[0].probabilities.liftable: must be <= 1, got 1.5"},
      {"segments_list.schema.json", page("segments", SegmentExample()), "/segments/0/labels/by",
       nullptr, true, "segments[0].labels: missing required field 'by'"},
      {"segment_detail.schema.json", segment_detail, "/features/height_m", "tall", false,
       "features.height_m: expected number or null, got string"},
      {"segment_detail.schema.json",
       segment_detail,
       "/bbox/max",
       {1, 2},
       false,
       "bbox.max: expected 3 items, got 2"},
      {"labels_updated.schema.json",
       {{"updated", {41, 58}}, {"labels", LabelsExample()}},
       "/labels/at",
       "noon",
       false,
       "labels.at: does not match pattern"},
      {"candidates.schema.json",
       {{"affordance", "liftable"},
        {"level", "segment"},
        {"robot_pose", {{"x", 1}, {"y", 2}, {"yaw", 0.5}}},
        {"candidates", {candidate}}},
       "/candidates/0/kind",
       "scan",
       false,
       "candidates[0].kind: must be one of segment, object"},
      {"candidates.schema.json",
       {{"affordance", "pushable_left"},
        {"level", "object"},
        {"robot_pose", nullptr},
        {"candidates", json::array()}},
       "/affordance",
       "sittable",
       false,
       "affordance: must be one of pushable_forward"},
      {"objects_list.schema.json", page("objects", ObjectExample()), "/objects/0/centroid", "here",
       false, "objects[0].centroid: expected array, got string"},
      {"tree.schema.json",
       {{"map", "office"},
        {"entropy_form", "paper"},
        {"depth", 1},
        {"mean_entropy_per_depth", {1.5, 1.5}},
        {"nodes", {NodeExample(0, -1, false), NodeExample(1, 0, true)}}},
       "/nodes/0/parent",
       -2,
       false,
       "nodes[0].parent: must be >= -1, got -2"},
      {"occupancy.schema.json",
       {{"x", 1},
        {"y", 2},
        {"z", 0.3},
        {"state", "occupied"},
        {"probability", 0.97},
        {"resolution_m", 0.05}},
       "/state",
       "solid",
       false,
       "state: must be one of occupied, free, unknown"},
      {"occupancy.schema.json",
       {{"x", 1},
        {"y", 2},
        {"z", 0.3},
        {"state", "unknown"},
        {"probability", nullptr},
        {"resolution_m", 0.05}},
       "/probability",
       2,
       false,
       "probability: must be <= 1, got 2"},
      {"voxels.schema.json",
       {{"resolution_m", 0.05}, {"voxels", {{0.025, 0.025, 0.025}}}},
       "/voxels/0",
       {1, 2},
       false,
       "voxels[0]: expected 3 items, got 2"},
      {"job_accepted.schema.json",
       {{"job", JobExample()}},
       "/job/kind",
       "predict",
       false,
       "job.kind: must be train"},
      {"models_list.schema.json",
       {{"models", {ModelExample()}}, {"active", 2}},
       "/models/0/source",
       "downloaded",
       false,
       "models[0].source: must be one of embedded, trained, file"},
      {"model_detail.schema.json", model_detail, "/feature_names", nullptr, true,
       "(root): missing required field 'feature_names'"},
      {"model_detail.schema.json", model_detail, "/training_options", json::array(), false,
       "training_options: expected object or null, got array"},
      {"model_detail.schema.json", model_detail, "/log_odds_offsets", json::array({0.5, 0.5}),
       false, "log_odds_offsets: expected 6 items, got 2"},
      {"model_detail.schema.json", model_detail, "/pipeline_differences/0", 3, false,
       "pipeline_differences[0]: expected string, got integer"},
      {"model_activated.schema.json",
       {{"model", ModelExample()}, {"rescored_segments", 31}},
       "/model/metrics/average/recall",
       1.2,
       false,
       "model.metrics.average.recall: must be <= 1"},
      {"plugins_list.schema.json",
       {{"plugins", {plugin}}},
       "/plugins/0/abi",
       "v1",
       false,
       "plugins[0].abi: does not match pattern"},
      {"health.schema.json",
       {{"status", "ok"},
        {"version", "0.1.0"},
        {"uptime_s", 12.5},
        {"maps", 2},
        {"queue_depth", 0}},
       "/status",
       "sick",
       false,
       "status: must be one of ok, draining"},
  };
}

}  // namespace affmap::schema_test
