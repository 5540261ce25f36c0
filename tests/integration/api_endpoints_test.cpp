// Every endpoint of docs/server-api.md against one open (no tokens) server holding two
// uploads of a generated box scene in map "lab".
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "http_util.h"
#include "suite_server.h"
#include "test_clouds.h"

namespace affmap::itest {
namespace {

const char* kLabels[] = {"pushable_forward", "pushable_backward", "pushable_left",
                         "pushable_right",   "liftable",          "graspable"};

class ApiTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!server_.Start({})) return;
    auto client = server_.get()->Client();
    const BoxScene scene;
    auto a = UploadScan(*client, "lab", BoxScenePcd(scene, PcdEncoding::kBinary),
                        BoxSceneMeta(scene, "view-a"));
    auto b = UploadScan(*client, "lab", BoxScenePcd(scene, PcdEncoding::kAscii),
                        BoxSceneMeta(scene, "view-b"));
    upload_a_ = BodyJson(a);
    upload_b_ = BodyJson(b);
    upload_a_status_ = a ? a->status : 0;
    upload_a_location_ = a ? a->get_header_value("Location") : "";
    upload_error_ = Describe(a) + " / " + Describe(b);
  }
  static void TearDownTestSuite() { server_.Stop(); }

  void SetUp() override {
    AFFMAP_REQUIRE_SERVER(server_);
    client_ = server_.get()->Client();
    if (!upload_a_.contains("id") || !upload_b_.contains("id")) {
      GTEST_FAIL() << "the suite's uploads failed: " << upload_error_;
    }
    scan_a_ = upload_a_["id"].get<int64_t>();
    scan_b_ = upload_b_["id"].get<int64_t>();
  }

  /// GET path, expecting 200 JSON matching schema; the body (null on failure).
  json GetJson(const std::string& path, const std::string& schema,
               const httplib::Headers& headers = {}) {
    auto res = client_->Get(path.c_str(), headers);
    auto ok = IsJson(res, 200, schema);
    EXPECT_TRUE(ok) << "GET " << path;
    return ok ? BodyJson(res) : json();
  }

  /// All segments of map lab (limit 1000).
  json AllSegments() {
    return GetJson("/v1/maps/lab/segments?limit=1000", "segments_list.schema.json");
  }

  static inline SuiteServer server_;
  static inline json upload_a_, upload_b_;
  static inline int upload_a_status_ = 0;
  static inline std::string upload_a_location_, upload_error_;
  std::unique_ptr<httplib::Client> client_;
  int64_t scan_a_ = 0, scan_b_ = 0;
};

TEST(QuaternionTest, OpticalToBaseMapsZForwardToX) {
  const auto q = OpticalToBaseQuaternion();
  const auto z = Rotate(q, {0, 0, 1}), x = Rotate(q, {1, 0, 0}), y = Rotate(q, {0, 1, 0});
  EXPECT_NEAR(z[0], 1, 1e-12);
  EXPECT_NEAR(z[1], 0, 1e-12);
  EXPECT_NEAR(z[2], 0, 1e-12);
  EXPECT_NEAR(x[1], -1, 1e-12);  // optical right is base -y (right)
  EXPECT_NEAR(y[2], -1, 1e-12);  // optical down is base -z
}

TEST_F(ApiTest, UploadAnswers201WithLocation) {
  EXPECT_EQ(upload_a_status_, 201);
  EXPECT_TRUE(MatchesSchema(upload_a_, "scan_created.schema.json"));
  EXPECT_EQ(upload_a_["map"], "lab");
  EXPECT_EQ(upload_a_["num_points"], 160 * 120);
  EXPECT_GT(upload_a_["num_segments"].get<int>(), 0);
  EXPECT_EQ(upload_a_location_, "/v1/maps/lab/scans/" + std::to_string(scan_a_));
  EXPECT_NE(scan_a_, scan_b_);
}

TEST_F(ApiTest, HealthzOk) {
  json health = GetJson("/healthz", "health.schema.json");
  EXPECT_EQ(health["status"], "ok");
  EXPECT_EQ(health["version"], AFFMAP_VERSION);  // the project's version, as affmap --version
  EXPECT_GE(health["maps"].get<int>(), 1);
}

TEST_F(ApiTest, MetricsCountRequests) {
  client_->Get("/v1/maps");
  auto res = client_->Get("/metrics");
  ASSERT_TRUE(res && res->status == 200) << Describe(res);
  EXPECT_EQ(res->get_header_value("Content-Type").rfind("text/plain", 0), 0u);
  EXPECT_NE(res->body.find("affmap_http_requests_total"), std::string::npos) << res->body;
}

TEST_F(ApiTest, OpenApiIs31) {
  json doc = GetJson("/v1/openapi.json", "");
  EXPECT_EQ(doc["openapi"], "3.1.0");
  EXPECT_TRUE(doc["paths"].contains("/v1/maps/{map}/scans"));
  EXPECT_TRUE(doc["paths"].contains("/v1/maps/{map}/candidates"));
}

TEST_F(ApiTest, MapsListAndGet) {
  json maps = GetJson("/v1/maps", "maps_list.schema.json");
  bool found = false;
  for (const auto& map : maps["maps"]) {
    if (map["name"] != "lab") continue;
    found = true;
    EXPECT_GE(map["num_scans"].get<int>(), 2);
    EXPECT_GT(map["num_segments"].get<int>(), 0);
  }
  EXPECT_TRUE(found) << maps.dump();
  json lab = GetJson("/v1/maps/lab", "common.schema.json#/$defs/Map");
  EXPECT_EQ(lab["name"], "lab");
  EXPECT_NEAR(lab["resolution_m"].get<double>(), 0.05, 1e-9);
}

TEST_F(ApiTest, MapPutCreatesThenConflicts) {
  const httplib::Headers none;
  auto created = client_->Put("/v1/maps/put-map", R"({"resolution_m": 0.1, "max_range_m": 6})",
                              "application/json");
  EXPECT_TRUE(IsJson(created, 201, "common.schema.json#/$defs/Map"));
  EXPECT_NEAR(BodyJson(created)["resolution_m"].get<double>(), 0.1, 1e-9);
  auto same = client_->Put("/v1/maps/put-map", R"({"resolution_m": 0.1, "max_range_m": 6})",
                           "application/json");
  EXPECT_TRUE(IsJson(same, 200, "common.schema.json#/$defs/Map"));
  auto other = client_->Put("/v1/maps/put-map", R"({"resolution_m": 0.2})", "application/json");
  EXPECT_TRUE(IsError(other, 409, "conflict"));
  auto unknown = client_->Put("/v1/maps/put-map2", R"({"resolution": 0.2})", "application/json");
  EXPECT_TRUE(IsError(unknown, 400, "bad_request"));
  auto bad_json = client_->Put("/v1/maps/put-map2", R"({"resolution_m": )", "application/json");
  EXPECT_TRUE(IsError(bad_json, 400, "bad_request"));
  auto out_of_range =
      client_->Put("/v1/maps/put-map2", R"({"resolution_m": 5})", "application/json");
  EXPECT_TRUE(IsErrorAmong(out_of_range, {400, 422}));  // out of the schema's range
  EXPECT_TRUE(IsError(client_->Get("/v1/maps/put-map2"), 404, "not_found"));
}

TEST_F(ApiTest, ScansListAndGet) {
  json list = GetJson("/v1/maps/lab/scans", "scans_list.schema.json");
  EXPECT_GE(list["total"].get<int>(), 2);
  EXPECT_EQ(list["limit"], 100);
  EXPECT_EQ(list["offset"], 0);
  json scan =
      GetJson("/v1/maps/lab/scans/" + std::to_string(scan_a_), "common.schema.json#/$defs/Scan");
  EXPECT_EQ(scan["id"], scan_a_);
  EXPECT_EQ(scan["map"], "lab");
  EXPECT_EQ(scan["name"], "view-a");
  EXPECT_EQ(scan["format"], "pcd");
  EXPECT_EQ(scan["width"], 160);
  EXPECT_EQ(scan["height"], 120);
  EXPECT_EQ(scan["num_points"], 160 * 120);
  EXPECT_NEAR(scan["sensor_pose"]["t"][2].get<double>(), 0.775, 1e-9);
  EXPECT_NEAR(scan["sensor_pose"]["q"][0].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(scan["sensor_pose"]["q"][3].get<double>(), -0.5, 1e-9);
  EXPECT_NEAR(scan["base_pose"]["q"][0].get<double>(), 1.0, 1e-9);
}

TEST_F(ApiTest, ScansPaginate) {
  json page = GetJson("/v1/maps/lab/scans?limit=1&offset=1", "scans_list.schema.json");
  EXPECT_EQ(page["scans"].size(), 1u);
  EXPECT_EQ(page["limit"], 1);
  EXPECT_EQ(page["offset"], 1);
  json past = GetJson("/v1/maps/lab/scans?offset=1000", "scans_list.schema.json");
  EXPECT_TRUE(past["scans"].empty());
  for (const char* query : {"limit=0", "limit=1001", "offset=-1", "limit=abc", "limit=1.5"}) {
    EXPECT_TRUE(IsError(client_->Get((std::string("/v1/maps/lab/scans?") + query).c_str()), 400,
                        "bad_request"))
        << query;
  }
}

TEST_F(ApiTest, SegmentationCoversEveryPoint) {
  const std::string path = "/v1/maps/lab/scans/" + std::to_string(scan_a_) + "/segmentation";
  json seg = GetJson(path, "segmentation.schema.json");
  ASSERT_TRUE(seg.is_object());
  EXPECT_EQ(seg["scan"], scan_a_);
  EXPECT_EQ(seg["width"], 160);
  EXPECT_EQ(seg["height"], 120);
  const auto& ids = seg["point_segment"];
  ASSERT_EQ(ids.size(), 160u * 120u);
  json segments = GetJson("/v1/maps/lab/segments?limit=1000&scan=" + std::to_string(scan_a_),
                          "segments_list.schema.json");
  std::set<int64_t> own;
  for (const auto& s : segments["segments"]) own.insert(s["id"].get<int64_t>());
  std::set<int64_t> used;
  for (const auto& id : ids) {
    if (id.get<int64_t>() != -1) used.insert(id.get<int64_t>());
  }
  EXPECT_FALSE(used.empty());
  for (int64_t id : used) EXPECT_TRUE(own.count(id)) << "segment " << id << " not of this scan";

  auto binary = client_->Get(path.c_str(), {{"Accept", "application/octet-stream"}});
  ASSERT_TRUE(binary && binary->status == 200) << Describe(binary);
  EXPECT_EQ(binary->get_header_value("Content-Type"), "application/octet-stream");
  ASSERT_EQ(binary->body.size(), 4u * 160u * 120u);
  for (size_t i = 0; i < ids.size(); ++i) {
    int32_t value;
    std::memcpy(&value, binary->body.data() + 4 * i, 4);  // little-endian host
    ASSERT_EQ(value, ids[i].get<int32_t>()) << "point " << i;
  }
}

TEST_F(ApiTest, CloudIsAfmcInMapFrame) {
  const std::string path = "/v1/maps/lab/scans/" + std::to_string(scan_a_) + "/cloud";
  auto res = client_->Get(path.c_str());
  ASSERT_TRUE(res && res->status == 200) << Describe(res);
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/octet-stream");
  const std::string& body = res->body;
  ASSERT_GE(body.size(), 12u);
  EXPECT_EQ(body.substr(0, 4), "AFMC");
  uint32_t version, count;
  std::memcpy(&version, body.data() + 4, 4);
  std::memcpy(&count, body.data() + 8, 4);
  EXPECT_EQ(version, 1u);
  ASSERT_EQ(body.size(), 12u + 20u * count);
  EXPECT_EQ(count, 160u * 120u);  // every pixel sees a surface
  size_t box_points = 0, with_segment = 0;
  for (uint32_t i = 0; i < count; ++i) {
    float xyz[3];
    int32_t segment;
    uint32_t rgb;
    std::memcpy(xyz, body.data() + 12 + 20 * i, 12);
    std::memcpy(&segment, body.data() + 24 + 20 * i, 4);
    std::memcpy(&rgb, body.data() + 28 + 20 * i, 4);
    // Map frame: x forward from the box front (1.225) to the wall (3.025), z up from the floor.
    ASSERT_GT(xyz[0], 1.2f) << "point " << i;
    ASSERT_LT(xyz[0], 3.05f) << "point " << i;
    ASSERT_GT(xyz[2], -0.01f) << "point " << i;
    ASSERT_LT(xyz[2], 2.3f) << "point " << i;
    if ((rgb & 0xFFFFFF) == kBoxRgb) {
      ++box_points;
      EXPECT_LT(xyz[2], 0.51f);
      EXPECT_LT(std::abs(xyz[1]), 0.31f);
    }
    if (segment >= 0) ++with_segment;
  }
  EXPECT_GT(box_points, 1000u);
  EXPECT_GT(with_segment, 0u);

  auto small = client_->Get((path + "?max_points=100").c_str());
  ASSERT_TRUE(small && small->status == 200) << Describe(small);
  ASSERT_GE(small->body.size(), 12u);
  std::memcpy(&count, small->body.data() + 8, 4);
  EXPECT_LE(count, 100u);
  EXPECT_GT(count, 0u);
  EXPECT_EQ(small->body.size(), 12u + 20u * count);
  EXPECT_TRUE(IsError(client_->Get((path + "?max_points=abc").c_str()), 400, "bad_request"));
}

TEST_F(ApiTest, SegmentsFindFloorAndBoxInMapFrame) {
  json all = AllSegments();
  bool floor = false, box_front = false;
  for (const auto& s : all["segments"]) {
    if (s["scan"] != scan_a_) continue;
    const auto& lo = s["bbox"]["min"];
    const auto& hi = s["bbox"]["max"];
    const auto& c = s["centroid"];
    // The segmenter may cut the floor, seen at a grazing angle, into strips.
    if (hi[2].get<double>() < 0.03 && lo[2].get<double>() > -0.03 && s["num_points"] >= 40) {
      floor = true;
    }
    if (std::abs(c[0].get<double>() - 1.225) < 0.03 && std::abs(c[1].get<double>()) < 0.3 &&
        c[2] > 0.0 && c[2] < 0.5 && s["num_points"] > 200) {
      box_front = true;
    }
  }
  EXPECT_TRUE(floor) << "no horizontal segment at z = 0: " << all.dump().substr(0, 2000);
  EXPECT_TRUE(box_front) << "no segment on the box front at x = 1.225";
}

TEST_F(ApiTest, SegmentDetailHasFeatures) {
  json all = AllSegments();
  ASSERT_FALSE(all["segments"].empty());
  const int64_t id = all["segments"][0]["id"];
  json detail =
      GetJson("/v1/maps/lab/segments/" + std::to_string(id), "segment_detail.schema.json");
  EXPECT_EQ(detail["id"], id);
  ASSERT_TRUE(detail["features"].is_object());
  EXPECT_FALSE(detail["features"].empty());
  for (const char* label : kLabels) EXPECT_TRUE(detail["probabilities"].contains(label)) << label;
}

TEST_F(ApiTest, LabelsRoundTripAsAnonymous) {
  json all = AllSegments();
  ASSERT_FALSE(all["segments"].empty());
  const int64_t id = all["segments"].back()["id"];
  const std::string path = "/v1/maps/lab/segments/" + std::to_string(id) + "/labels";
  json body = {{"labels",
                {{"pushable_forward", true},
                 {"pushable_backward", false},
                 {"pushable_left", true},
                 {"pushable_right", false},
                 {"liftable", true},
                 {"graspable", false}}},
               {"apply_to", "segment"}};
  auto put = client_->Put(path.c_str(), body.dump(), "application/json");
  ASSERT_TRUE(IsJson(put, 200, "labels_updated.schema.json"));
  json updated = BodyJson(put);
  EXPECT_EQ(updated["updated"], json::array({id}));
  EXPECT_EQ(updated["labels"]["by"], "anonymous");
  json segment =
      GetJson("/v1/maps/lab/segments/" + std::to_string(id), "segment_detail.schema.json");
  ASSERT_TRUE(segment["labels"].is_object()) << segment.dump();
  for (const char* label : kLabels) {
    EXPECT_EQ(segment["labels"][label], body["labels"][label]) << label;
  }
  EXPECT_EQ(segment["labels"]["by"], "anonymous");
  EXPECT_TRUE(segment["labels"]["at"].is_string());

  json unknown = body;
  unknown["labels"]["flyable"] = true;
  EXPECT_TRUE(
      IsError(client_->Put(path.c_str(), unknown.dump(), "application/json"), 400, "bad_request"));
  EXPECT_TRUE(
      IsError(client_->Put(path.c_str(), "{\"labels\": ", "application/json"), 400, "bad_request"));
  EXPECT_TRUE(IsError(client_->Put(path.c_str(), body.dump(), "text/plain"), 415,
                      "unsupported_media_type"));
  EXPECT_TRUE(IsError(
      client_->Put("/v1/maps/lab/segments/99999999/labels", body.dump(), "application/json"), 404,
      "not_found"));
}

TEST_F(ApiTest, ObjectsAndTree) {
  json objects = GetJson("/v1/maps/lab/objects?limit=1000", "objects_list.schema.json");
  ASSERT_FALSE(objects["objects"].empty());
  json all = AllSegments();
  std::set<int64_t> segment_ids;
  for (const auto& s : all["segments"]) segment_ids.insert(s["id"].get<int64_t>());
  bool spans_both = false;
  for (const auto& object : objects["objects"]) {
    EXPECT_FALSE(object["members"].empty());
    for (const auto& member : object["members"]) EXPECT_TRUE(segment_ids.count(member));
    spans_both = spans_both || object["scans"].size() >= 2;
  }
  EXPECT_TRUE(spans_both) << "two identical views should merge into objects seen in both";
  const int64_t id = objects["objects"][0]["id"];
  json one =
      GetJson("/v1/maps/lab/objects/" + std::to_string(id), "common.schema.json#/$defs/Object");
  EXPECT_EQ(one, objects["objects"][0]);

  json tree = GetJson("/v1/maps/lab/tree", "tree.schema.json");
  EXPECT_EQ(tree["map"], "lab");
  ASSERT_FALSE(tree["nodes"].empty());
  const auto& nodes = tree["nodes"];
  EXPECT_EQ(nodes[0]["id"], 0);
  EXPECT_EQ(nodes[0]["parent"], -1);
  EXPECT_EQ(nodes[0]["members"].size(), segment_ids.size());
  for (const auto& node : nodes) {
    for (const auto& child : node["children"]) {
      ASSERT_LT(child.get<size_t>(), nodes.size());
      EXPECT_EQ(nodes[child.get<size_t>()]["parent"], node["id"]);
    }
    EXPECT_EQ(node["leaf"].get<bool>(), node["children"].empty());
  }
  EXPECT_EQ(tree["mean_entropy_per_depth"].size(), tree["depth"].get<size_t>() + 1);
}

TEST_F(ApiTest, OccupancyOnBoxAndBeforeIt) {
  ASSERT_TRUE(WaitForOctree(*client_, "lab"));
  json on_box = GetJson("/v1/maps/lab/occupancy?x=1.225&y=0.025&z=0.275", "occupancy.schema.json");
  EXPECT_EQ(on_box["state"], "occupied") << on_box.dump();
  json before = GetJson("/v1/maps/lab/occupancy?x=0.625&y=0.025&z=0.525", "occupancy.schema.json");
  EXPECT_EQ(before["state"], "free") << before.dump();
  json behind_wall = GetJson("/v1/maps/lab/occupancy?x=4.5&y=0&z=0.5", "occupancy.schema.json");
  EXPECT_EQ(behind_wall["state"], "unknown") << behind_wall.dump();
  EXPECT_TRUE(behind_wall["probability"].is_null());
  EXPECT_NEAR(on_box["resolution_m"].get<double>(), 0.05, 1e-9);
  for (const char* query : {"x=1&y=2", "x=a&y=0&z=0", ""}) {
    EXPECT_TRUE(IsError(client_->Get((std::string("/v1/maps/lab/occupancy?") + query).c_str()), 400,
                        "bad_request"))
        << query;
  }
  EXPECT_TRUE(IsErrorAmong(client_->Get("/v1/maps/lab/occupancy?x=nan&y=0&z=0"), {400, 422}));
  EXPECT_TRUE(IsErrorAmong(client_->Get("/v1/maps/lab/occupancy?x=1e999&y=0&z=0"), {400, 422}));
}

TEST_F(ApiTest, OctomapIsBt) {
  auto res = client_->Get("/v1/maps/lab/octomap");
  ASSERT_TRUE(res && res->status == 200) << Describe(res);
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/octet-stream");
  EXPECT_EQ(res->body.rfind("# Octomap OcTree binary file", 0), 0u) << res->body.substr(0, 80);
  EXPECT_NE(res->body.find("res 0.05"), std::string::npos);
}

TEST_F(ApiTest, VoxelsListOccupiedCentres) {
  json voxels = GetJson("/v1/maps/lab/voxels?limit=50", "voxels.schema.json");
  ASSERT_FALSE(voxels["voxels"].empty());
  EXPECT_LE(voxels["voxels"].size(), 50u);
  for (const auto& v : voxels["voxels"]) EXPECT_GT(v[0].get<double>(), 1.0);
}

TEST_F(ApiTest, PluginsBuiltInLoaded) {
  json plugins = GetJson("/v1/plugins", "plugins_list.schema.json");
  bool features = false, classifier = false;
  for (const auto& p : plugins["plugins"]) {
    EXPECT_EQ(p["status"], "loaded") << p.dump();
    features = features || p["kind"] == "features";
    classifier = classifier || p["kind"] == "classifier";
  }
  EXPECT_TRUE(features && classifier) << plugins.dump();
}

TEST_F(ApiTest, ModelsListAndDetail) {
  json models = GetJson("/v1/models", "models_list.schema.json");
  ASSERT_FALSE(models["models"].empty());
  bool active_found = false;
  for (const auto& m : models["models"]) {
    if (m["id"] == models["active"]) {
      active_found = true;
      EXPECT_TRUE(m["active"].get<bool>());
    }
  }
  EXPECT_TRUE(active_found);
  json detail = GetJson("/v1/models/" + models["active"].dump(), "model_detail.schema.json");
  EXPECT_EQ(detail["feature_names"].size(), detail["num_features"].get<size_t>());
  EXPECT_EQ(detail["num_members"], 1);  // the embedded model is one classifier
  EXPECT_TRUE(IsError(client_->Get("/v1/models/99999999"), 404, "not_found"));
  json scan =
      GetJson("/v1/maps/lab/scans/" + std::to_string(scan_a_), "common.schema.json#/$defs/Scan");
  EXPECT_EQ(scan["model_id"], models["active"]);
}

TEST_F(ApiTest, NotFoundEverywhere) {
  for (const char* path :
       {"/v1/maps/nomap", "/v1/maps/nomap/scans", "/v1/maps/nomap/segments",
        "/v1/maps/nomap/candidates?affordance=liftable", "/v1/maps/nomap/objects",
        "/v1/maps/nomap/tree", "/v1/maps/nomap/octomap", "/v1/maps/nomap/occupancy?x=0&y=0&z=0",
        "/v1/maps/nomap/voxels", "/v1/maps/lab/scans/99999999",
        "/v1/maps/lab/scans/99999999/segmentation", "/v1/maps/lab/scans/99999999/cloud",
        "/v1/maps/lab/segments/99999999", "/v1/maps/lab/objects/99999999", "/v1/jobs/99999999",
        "/v1/models/99999999", "/v1/nothing", "/v1/maps/lab/nothing"}) {
    EXPECT_TRUE(IsError(client_->Get(path), 404, "not_found")) << path;
  }
  // A scan of another map is not found in this one.
  EXPECT_TRUE(IsError(client_->Get(("/v1/maps/put-map/scans/" + std::to_string(scan_a_)).c_str()),
                      404, "not_found"));
  EXPECT_TRUE(IsError(client_->Delete("/v1/maps/lab/scans/99999999"), 404, "not_found"));
  EXPECT_TRUE(IsError(client_->Post("/v1/models/99999999/activate", "", "application/json"), 404,
                      "not_found"));
}

TEST_F(ApiTest, MethodNotAllowed) {
  EXPECT_TRUE(IsError(client_->Delete("/v1/maps"), 405, "method_not_allowed"));
  EXPECT_TRUE(IsError(client_->Post("/v1/maps/lab/segments", "{}", "application/json"), 405,
                      "method_not_allowed"));
  EXPECT_TRUE(IsError(client_->Put("/v1/maps/lab/scans", "{}", "application/json"), 405,
                      "method_not_allowed"));
  EXPECT_TRUE(
      IsError(client_->Post("/v1/plugins", "{}", "application/json"), 405, "method_not_allowed"));
  EXPECT_TRUE(IsError(client_->Delete("/v1/openapi.json"), 405, "method_not_allowed"));
}

TEST_F(ApiTest, DashboardServedAtRoot) {
  if (!FileExists(std::string(AFFMAP_SOURCE_DIR) + "/web/index.html")) {
    GTEST_SKIP() << "web/index.html does not exist yet";
  }
  auto res = client_->Get("/");
  ASSERT_TRUE(res && res->status == 200) << Describe(res);
  EXPECT_EQ(res->get_header_value("Content-Type").rfind("text/html", 0), 0u);
}

TEST_F(ApiTest, DeleteScanRemovesItsSegments) {
  const BoxScene scene;
  auto up = UploadScan(*client_, "deleting", BoxScenePcd(scene, PcdEncoding::kBinary),
                       BoxSceneMeta(scene, "to-delete"));
  ASSERT_TRUE(IsJson(up, 201, "scan_created.schema.json"));
  const int64_t id = BodyJson(up)["id"];
  const std::string segments_path =
      "/v1/maps/deleting/segments?limit=1000&scan=" + std::to_string(id);
  json before = GetJson(segments_path, "segments_list.schema.json");
  ASSERT_FALSE(before["segments"].empty());
  const int64_t a_segment = before["segments"][0]["id"];
  json objects_before = GetJson("/v1/maps/deleting/objects", "objects_list.schema.json");
  EXPECT_FALSE(objects_before["objects"].empty());

  auto del = client_->Delete(("/v1/maps/deleting/scans/" + std::to_string(id)).c_str());
  ASSERT_TRUE(IsJson(del, 200, "deleted.schema.json"));
  EXPECT_EQ(BodyJson(del)["deleted"], id);
  EXPECT_TRUE(IsError(client_->Get(("/v1/maps/deleting/scans/" + std::to_string(id)).c_str()), 404,
                      "not_found"));
  json after = GetJson(segments_path, "segments_list.schema.json");
  EXPECT_TRUE(after["segments"].empty());
  EXPECT_EQ(after["total"], 0);
  EXPECT_TRUE(
      IsError(client_->Get(("/v1/maps/deleting/segments/" + std::to_string(a_segment)).c_str()),
              404, "not_found"));
  json objects_after = GetJson("/v1/maps/deleting/objects", "objects_list.schema.json");
  EXPECT_TRUE(objects_after["objects"].empty()) << objects_after.dump().substr(0, 300);
  json occupancy =
      GetJson("/v1/maps/deleting/occupancy?x=1.225&y=0.025&z=0.275", "occupancy.schema.json");
  EXPECT_EQ(occupancy["state"], "unknown") << "occupancy not rebuilt without the scan";
  EXPECT_TRUE(IsError(client_->Delete(("/v1/maps/deleting/scans/" + std::to_string(id)).c_str()),
                      404, "not_found"));
}

// Last, so that a crash on list-valued query parameters (bbox, robot_pose) hides no other result.
TEST_F(ApiTest, SegmentsListFilters) {
  json all = AllSegments();
  ASSERT_FALSE(all["segments"].empty());
  int64_t previous = 0;
  for (const auto& s : all["segments"]) {
    EXPECT_GT(s["id"].get<int64_t>(), previous) << "not ordered by id";
    previous = s["id"].get<int64_t>();
  }
  json one =
      GetJson("/v1/maps/lab/segments?scan=" + std::to_string(scan_b_), "segments_list.schema.json");
  for (const auto& s : one["segments"]) EXPECT_EQ(s["scan"], scan_b_);
  json likely = GetJson("/v1/maps/lab/segments?affordance=liftable&min_p=0.5&limit=1000",
                        "segments_list.schema.json");
  for (const auto& s : likely["segments"]) {
    EXPECT_GE(s["probabilities"]["liftable"].get<double>(), 0.5);
  }
  json boxed = GetJson("/v1/maps/lab/segments?bbox=1.0,-0.5,-0.1,1.7,0.5,0.6&limit=1000",
                       "segments_list.schema.json");
  EXPECT_FALSE(boxed["segments"].empty()) << "no segment on the box";
  for (const auto& s : boxed["segments"]) {
    const auto& c = s["centroid"];
    EXPECT_TRUE(c[0] >= 1.0 && c[0] <= 1.7 && c[1] >= -0.5 && c[1] <= 0.5 && c[2] >= -0.1 &&
                c[2] <= 0.6)
        << c.dump();
  }
  json page = GetJson("/v1/maps/lab/segments?limit=1&offset=1", "segments_list.schema.json");
  EXPECT_EQ(page["segments"].size(), 1u);
  EXPECT_EQ(page["total"], all["total"]);
  for (const char* query : {"bbox=1,2,3", "bbox=a,b,c,d,e,f", "min_p=abc", "affordance=flyable",
                            "scan=abc", "limit=5000"}) {
    EXPECT_TRUE(IsError(client_->Get((std::string("/v1/maps/lab/segments?") + query).c_str()), 400,
                        "bad_request"))
        << query;
  }
}

TEST_F(ApiTest, CandidatesRankedByScore) {
  for (const char* level : {"segment", "object"}) {
    json answer =
        GetJson(std::string("/v1/maps/lab/candidates?affordance=liftable&limit=50&level=") + level,
                "candidates.schema.json");
    EXPECT_EQ(answer["affordance"], "liftable");
    EXPECT_EQ(answer["level"], level);
    EXPECT_TRUE(answer["robot_pose"].is_null());
    const auto& list = answer["candidates"];
    EXPECT_FALSE(list.empty()) << level;
    double previous = 2;
    int rank = 1;
    for (const auto& c : list) {
      EXPECT_EQ(c["rank"], rank++);
      EXPECT_EQ(c["kind"], level);
      EXPECT_LE(c["score"].get<double>(), previous + 1e-12) << "not sorted by score";
      EXPECT_LE(c["score"].get<double>(), c["probability"].get<double>() + 1e-9);
      EXPECT_GE(c["score"].get<double>(), 0.0);
      previous = c["score"];
    }
  }
  json two =
      GetJson("/v1/maps/lab/candidates?affordance=graspable&limit=2", "candidates.schema.json");
  EXPECT_LE(two["candidates"].size(), 2u);
  for (const char* query : {"affordance=flyable", "affordance=liftable&level=scene",
                            "affordance=liftable&robot_pose=1,2", "affordance=liftable&limit=0",
                            "affordance=liftable&robot_pose=a,b,c"}) {
    EXPECT_TRUE(IsError(client_->Get((std::string("/v1/maps/lab/candidates?") + query).c_str()),
                        400, "bad_request"))
        << query;
  }
}

/// For a robot facing yaw, pushing "forward" is pushing along yaw; the scanning base faced +x.
TEST_F(ApiTest, CandidatesFollowRobotYaw) {
  json all = AllSegments();
  std::map<int64_t, json> by_id;
  for (const auto& s : all["segments"]) by_id[s["id"].get<int64_t>()] = s["probabilities"];
  const std::pair<const char*, const char*> cases[] = {
      {"0", "pushable_forward"},
      {"3.14159265358979", "pushable_backward"},
      {"1.5707963267949", "pushable_left"},
      {"-1.5707963267949", "pushable_right"},
  };
  for (const auto& [yaw, expected] : cases) {
    json answer = GetJson(std::string("/v1/maps/lab/candidates?affordance=pushable_forward"
                                      "&level=segment&limit=1000&robot_pose=0,0,") +
                              yaw,
                          "candidates.schema.json");
    ASSERT_TRUE(answer["robot_pose"].is_object()) << answer.dump().substr(0, 300);
    EXPECT_NEAR(answer["robot_pose"]["yaw"].get<double>(), std::stod(yaw), 1e-9);
    ASSERT_FALSE(answer["candidates"].empty()) << yaw;
    for (const auto& c : answer["candidates"]) {
      ASSERT_TRUE(by_id.count(c["id"])) << c.dump();
      EXPECT_NEAR(c["probability"].get<double>(), by_id[c["id"]][expected].get<double>(), 1e-6)
          << "yaw " << yaw << " segment " << c["id"] << " should answer " << expected;
    }
  }
}

}  // namespace
}  // namespace affmap::itest
