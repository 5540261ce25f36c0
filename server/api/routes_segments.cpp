// Segments, labels, candidates, objects, the tree and occupancy.
#include <numbers>

// Eigen (through the service) must come before httplib.h, whose <resolv.h> defines _res.
#include "api/api_server.h"
#include "api/json_views.h"
#include "api/query_params.h"
#include "api/route_helpers.h"
#include "map/occupancy_map.h"
#include "store/clock.h"

namespace affmap::api {
namespace {

Result<int> AffordanceParam(const httplib::Request& req, bool required) {
  auto name = TextParam(req, "affordance");
  if (!name) {
    if (required) return Status(ErrorCode::kInvalidArgument, "query parameter 'affordance' is required");
    return -1;
  }
  auto index = LabelIndexOf(*name);
  if (!index) {
    return Status(ErrorCode::kInvalidArgument,
                  "unknown affordance '" + *name + "': use one of pushable_forward, "
                  "pushable_backward, pushable_left, pushable_right, liftable, graspable");
  }
  return *index;
}

Result<SegmentFilter> SegmentFilterOf(const httplib::Request& req) {
  if (Status s = CheckParams(req, {"scan", "affordance", "min_p", "bbox", "limit", "offset"});
      !s.ok()) {
    return s;
  }
  SegmentFilter filter;
  auto scan = IntParam(req, "scan", 0, 1, INT64_MAX);
  auto affordance = AffordanceParam(req, false);
  auto min_p = NumberParam(req, "min_p", 0, 1);
  auto bbox = NumberListParam(req, "bbox", 6);
  auto limit = IntParam(req, "limit", 100, 1, 1000);
  auto offset = IntParam(req, "offset", 0, 0, 1'000'000'000);
  for (const Status& s : {scan.status(), affordance.status(), min_p.status(), bbox.status(),
                          limit.status(), offset.status()}) {
    if (!s.ok()) return s;
  }
  if (req.has_param("scan")) filter.scan = *scan;
  if (*affordance >= 0) filter.affordance = *affordance;
  if (*min_p && !filter.affordance) {
    return Status(ErrorCode::kInvalidArgument, "min_p needs an affordance");
  }
  filter.min_probability = static_cast<float>(min_p->value_or(0));
  if (*bbox) {
    std::array<float, 6> box;
    for (int i = 0; i < 6; ++i) box[i] = static_cast<float>((**bbox)[i]);
    filter.bbox = box;
  }
  filter.limit = static_cast<int>(*limit);
  filter.offset = static_cast<int>(*offset);
  return filter;
}

Result<CandidateQuery> CandidateQueryOf(const httplib::Request& req) {
  if (Status s = CheckParams(req, {"affordance", "limit", "level", "min_p", "robot_pose"}); !s.ok()) {
    return s;
  }
  CandidateQuery query;
  auto affordance = AffordanceParam(req, true);
  auto limit = IntParam(req, "limit", 10, 1, 1000);
  auto min_p = NumberParam(req, "min_p", 0, 1);
  auto pose = NumberListParam(req, "robot_pose", 3);
  for (const Status& s : {affordance.status(), limit.status(), min_p.status(), pose.status()}) {
    if (!s.ok()) return s;
  }
  const std::string level = TextParam(req, "level").value_or("segment");
  if (level != "segment" && level != "object") {
    return Status(ErrorCode::kInvalidArgument, "level must be segment or object");
  }
  query.affordance = *affordance;
  query.limit = static_cast<int>(*limit);
  query.objects = level == "object";
  query.min_probability = static_cast<float>(min_p->value_or(0));
  if (*pose) query.robot_pose = RobotPose2d{(**pose)[0], (**pose)[1], (**pose)[2]};
  return query;
}

Result<store::LabelRecord> LabelsOf(const nlohmann::json& body) {
  store::LabelRecord labels;
  const nlohmann::json& given = body["labels"];
  for (int l = 0; l < kNumLabels; ++l) {
    const std::string name(kLabelNames[l]);
    if (!given.contains(name) || !given[name].is_boolean()) {
      return Status(ErrorCode::kInvalidArgument, "labels." + name + " must be true or false");
    }
    labels.labels[l] = given[name].get<bool>();
  }
  return labels;
}

/// split=any (a split is kept when a child has lower entropy than its parent, the Fig. 6
/// caption; default) or every (when both have), max_depth (default 8), min_node_size (2).
Result<KMeansTreeOptions> TreeOptionsOf(const httplib::Request& req) {
  KMeansTreeOptions options;
  const std::string split = TextParam(req, "split").value_or("any");
  if (split != "any" && split != "every") {
    return Status(ErrorCode::kInvalidArgument, "split must be any or every");
  }
  options.split_rule = split == "any" ? SplitRule::kAnyChildLower : SplitRule::kEveryChildLower;
  auto depth = IntParam(req, "max_depth", 8, 0, 32);
  auto size = IntParam(req, "min_node_size", 2, 2, 1'000'000);
  if (!depth.ok()) return depth.status();
  if (!size.ok()) return size.status();
  options.max_depth = static_cast<int>(*depth);
  options.min_node_size = static_cast<int>(*size);
  return options;
}

}  // namespace

void ApiServer::RegisterSegmentRoutes() {
  Route("GET", kMapRoute + "/segments", "segments", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map)) return;
    auto filter = SegmentFilterOf(req);
    if (Failed(res, filter.status())) return;
    int64_t total = 0;
    auto segments = service_.Segments(map, *filter, &total);
    if (Failed(res, segments.status())) return;
    nlohmann::json items = nlohmann::json::array();
    for (const auto& s : *segments) items.push_back(SegmentJson(s));
    WriteJson(res, 200, PageJson("segments", items, total, filter->limit, filter->offset).dump());
  });
  Route("GET", kMapRoute + "/segments/([^/]+)", "segment", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
    auto id = PathId(req.matches[2], "segment");
    if (Failed(res, id.status())) return;
    auto detail = service_.Segment(map, *id);
    if (Failed(res, detail.status())) return;
    nlohmann::json json = SegmentJson(detail->summary);
    json["features"] = nlohmann::json::object();
    for (const auto& [name, value] : detail->features) json["features"][name] = value;
    WriteJson(res, 200, json.dump());
  });
  Route("PUT", kMapRoute + "/segments/([^/]+)/labels", "segment_labels", Role::kWrite,
        [this](const auto& req, auto& res) {
          std::string map;
          if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
          auto id = PathId(req.matches[2], "segment");
          if (Failed(res, id.status())) return;
          auto body = ReadJsonBody(req, "labels_put.schema.json");
          if (Failed(res, body.status())) return;
          auto labels = LabelsOf(*body);
          if (Failed(res, labels.status())) return;
          labels->by = RequestPrincipal();
          labels->at = store::NowRfc3339();
          const bool whole_object = body->value("apply_to", std::string("segment")) == "object";
          auto updated = service_.PutLabels(map, *id, *labels, whole_object);
          if (Failed(res, updated.status())) return;
          WriteJson(res, 200, nlohmann::json{{"updated", *updated}, {"labels", LabelsJson(*labels)}}.dump());
        });
  Route("GET", kMapRoute + "/candidates", "candidates", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map)) return;
    auto query = CandidateQueryOf(req);
    if (Failed(res, query.status())) return;
    auto ranked = service_.Candidates(map, *query);
    if (Failed(res, ranked.status())) return;
    nlohmann::json items = nlohmann::json::array();
    for (size_t i = 0; i < ranked->size(); ++i) {
      const CandidateAnswer& c = (*ranked)[i];
      items.push_back({{"rank", i + 1}, {"kind", query->objects ? "object" : "segment"},
                       {"id", c.id}, {"probability", c.probability}, {"entropy", c.entropy},
                       {"score", c.score}, {"centroid", {c.centroid[0], c.centroid[1], c.centroid[2]}}});
    }
    nlohmann::json pose = nullptr;
    if (query->robot_pose) {
      pose = {{"x", query->robot_pose->x_m}, {"y", query->robot_pose->y_m},
              {"yaw", query->robot_pose->yaw_rad}};
    }
    WriteJson(res, 200,
              nlohmann::json{{"affordance", std::string(kLabelNames[query->affordance])},
                             {"level", query->objects ? "object" : "segment"},
                             {"robot_pose", pose}, {"candidates", items}}
                  .dump());
  });
  Route("GET", kMapRoute + "/objects", "objects", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {"limit", "offset"}))) return;
    auto limit = IntParam(req, "limit", 100, 1, 1000);
    auto offset = IntParam(req, "offset", 0, 0, 1'000'000'000);
    if (Failed(res, limit.status()) || Failed(res, offset.status())) return;
    int64_t total = 0;
    auto objects = service_.Objects(map, *limit, *offset, &total);
    if (Failed(res, objects.status())) return;
    nlohmann::json items = nlohmann::json::array();
    for (const auto& o : *objects) items.push_back(ObjectJson(o));
    WriteJson(res, 200, PageJson("objects", items, total, *limit, *offset).dump());
  });
  Route("GET", kMapRoute + "/objects/([^/]+)", "object", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
    auto id = PathId(req.matches[2], "object");
    if (Failed(res, id.status())) return;
    auto object = service_.Object(map, *id);
    if (Failed(res, object.status())) return;
    WriteJson(res, 200, ObjectJson(*object).dump());
  });
  Route("GET", kMapRoute + "/tree", "tree", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) ||
        Failed(res, CheckParams(req, {"split", "max_depth", "min_node_size"}))) {
      return;
    }
    auto options = TreeOptionsOf(req);
    if (Failed(res, options.status())) return;
    auto tree = service_.Tree(map, *options);
    if (Failed(res, tree.status())) return;
    WriteJson(res, 200, tree->dump());
  });
  Route("GET", kMapRoute + "/octomap", "octomap", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
    auto bt = service_.OctomapBinary(map);
    if (Failed(res, bt.status())) return;
    res.status = 200;
    res.set_header("Content-Disposition", "attachment; filename=\"" + map + ".bt\"");
    res.set_content(std::move(bt).value(), "application/octet-stream");
  });
  Route("GET", kMapRoute + "/occupancy", "occupancy", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {"x", "y", "z"}))) return;
    auto x = NumberParam(req, "x", -1e4, 1e4);
    auto y = NumberParam(req, "y", -1e4, 1e4);
    auto z = NumberParam(req, "z", -1e4, 1e4);
    for (const Status& s : {x.status(), y.status(), z.status()}) {
      if (Failed(res, s)) return;
    }
    if (!*x || !*y || !*z) {
      WriteError(res, 400, "query parameters x, y and z are required");
      return;
    }
    auto answer = service_.Occupancy(map, Eigen::Vector3f(**x, **y, **z));
    if (Failed(res, answer.status())) return;
    const auto resolution = service_.Resolution(map);
    WriteJson(res, 200,
              nlohmann::json{{"x", **x}, {"y", **y}, {"z", **z},
                             {"state", OccupancyStateName(answer->state)},
                             {"probability", answer->probability < 0
                                                 ? nlohmann::json(nullptr)
                                                 : nlohmann::json(answer->probability)},
                             {"resolution_m", resolution.ok() ? *resolution : 0.0}}
                  .dump());
  });
  Route("GET", kMapRoute + "/voxels", "voxels", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {"limit"}))) return;
    auto limit = IntParam(req, "limit", 100000, 1, 1000000);
    if (Failed(res, limit.status())) return;
    auto voxels = service_.Voxels(map, static_cast<size_t>(*limit));
    if (Failed(res, voxels.status())) return;
    nlohmann::json items = nlohmann::json::array();
    for (const auto& v : *voxels) items.push_back({v.x(), v.y(), v.z()});
    const auto resolution = service_.Resolution(map);
    WriteJson(res, 200,
              nlohmann::json{{"resolution_m", resolution.ok() ? *resolution : 0.0},
                             {"voxels", items}}
                  .dump());
  });
}

}  // namespace affmap::api
