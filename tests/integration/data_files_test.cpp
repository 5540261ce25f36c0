// Real and odd files from ../shared/data: every edge case gives 201 or a 4xx with the error
// body and the server stays up; real 640x480 scans; a synthetic office scene's two views with
// the poses of its scene.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "http_util.h"
#include "suite_server.h"

namespace affmap::itest {
namespace {

namespace fs = std::filesystem;

const std::string kData = AFFMAP_SHARED_DATA_DIR;

class DataFilesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_.Start({}); }
  static void TearDownTestSuite() { server_.Stop(); }
  void SetUp() override {
    if (!fs::is_directory(kData)) GTEST_SKIP() << "shared data not found at " << kData;
    AFFMAP_REQUIRE_SERVER(server_);
    client_ = server_.get()->Client();
  }
  void ExpectHealthy(const std::string& after) {
    auto health = client_->Get("/healthz");
    ASSERT_TRUE(health && health->status == 200)
        << "server down after " << after << ": " << Describe(health) << "\nstderr:\n"
        << server_.get()->StderrText();
  }
  /// Checks a stored scan: GET works and the segmentation has width * height entries.
  void ExpectStoredScan(const std::string& map, const json& created, const std::string& what) {
    const std::string path = "/v1/maps/" + map + "/scans/" + created["id"].dump();
    auto scan = client_->Get(path.c_str());
    ASSERT_TRUE(IsJson(scan, 200, "common.schema.json#/$defs/Scan")) << what;
    json s = BodyJson(scan);
    auto seg =
        client_->Get((path + "/segmentation").c_str(), {{"Accept", "application/octet-stream"}});
    ASSERT_TRUE(seg && seg->status == 200) << what << ": " << Describe(seg);
    EXPECT_EQ(seg->body.size(), 4 * s["width"].get<size_t>() * s["height"].get<size_t>()) << what;
  }

  static inline SuiteServer server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(DataFilesTest, EveryEdgeCaseIsReadOrRefused) {
  const std::string dir = kData + "/edge-cases";
  if (!fs::is_directory(dir)) GTEST_SKIP() << dir << " not found";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  int read = 0;
  for (const auto& file : files) {
    const std::string name = file.filename().string();
    auto res = UploadScan(*client_, "edge", ReadFile(file.string()), json{{"name", name}});
    ASSERT_TRUE(res) << name << ": " << Describe(res);
    if (res->status == 201) {
      ++read;
      EXPECT_TRUE(IsJson(res, 201, "scan_created.schema.json")) << name;
      ExpectStoredScan("edge", BodyJson(res), name);
    } else {
      EXPECT_TRUE(IsErrorAmong(res, {400, 413, 415, 422})) << name;
    }
    std::printf("  %-32s -> %d %s\n", name.c_str(), res->status,
                res->status == 201 ? "" : BodyJson(res)["error"].value("message", "").c_str());
    ExpectHealthy(name);
  }
  EXPECT_GT(read, 0);
}

TEST_F(DataFilesTest, StereoLeftWithoutXyzIsRefused) {
  const std::string file = kData + "/edge-cases/stereo_left.pcd";
  if (!FileExists(file)) GTEST_SKIP() << file << " not found";
  EXPECT_TRUE(
      IsErrorAmong(UploadScan(*client_, "edge2", ReadFile(file), json::object()), {400, 415, 422}));
}

TEST_F(DataFilesTest, RealScans) {
  const char* files[] = {"office1.pcd", "table_scene_mug_stereo_textured.pcd",
                         "static-sequence/frame_20121214T142255.814212.pcd"};
  int done = 0;
  for (const char* name : files) {
    const std::string path = kData + "/real/" + name;
    if (!FileExists(path)) continue;
    auto res = UploadScan(*client_, "real", ReadFile(path), json{{"name", name}});
    ASSERT_TRUE(IsJson(res, 201, "scan_created.schema.json")) << name;
    json created = BodyJson(res);
    EXPECT_EQ(created["num_points"], 640 * 480) << name;
    EXPECT_GT(created["num_segments"].get<int>(), 5) << name;
    ExpectStoredScan("real", created, name);
    json scan = BodyJson(client_->Get(("/v1/maps/real/scans/" + created["id"].dump()).c_str()));
    EXPECT_EQ(scan["width"], 640);
    EXPECT_EQ(scan["height"], 480);
    ++done;
  }
  if (done == 0) GTEST_SKIP() << "no real scans found";
  json candidates = BodyJson(client_->Get("/v1/maps/real/candidates?affordance=graspable&limit=5"));
  EXPECT_FALSE(candidates["candidates"].empty());
}

TEST_F(DataFilesTest, SyntheticOfficeViewsWithPoses) {
  const std::string dir = kData + "/synthetic-office/scene_0001";
  if (!FileExists(dir + "/scene.json")) GTEST_SKIP() << dir << " not found";
  const json scene = json::parse(ReadFile(dir + "/scene.json"));
  std::vector<int64_t> scans;
  for (const auto& view : scene["views"]) {
    const json meta = {{"sensor_pose", view["sensor_pose"]},
                       {"base_pose", scene["robot_base_pose"]},
                       {"name", view["file"]}};
    auto res =
        UploadScan(*client_, "office", ReadFile(dir + "/" + view["file"].get<std::string>()), meta);
    ASSERT_TRUE(IsJson(res, 201, "scan_created.schema.json")) << view["file"];
    scans.push_back(BodyJson(res)["id"]);
  }
  json segments = BodyJson(client_->Get("/v1/maps/office/segments?limit=1000"));
  ASSERT_TRUE(MatchesSchema(segments, "segments_list.schema.json"));
  bool floor = false;
  for (const auto& s : segments["segments"]) {
    const auto& lo = s["bbox"]["min"];
    const auto& hi = s["bbox"]["max"];
    // Base frame: the floor is z = 0 and everything lies in front of the robot.
    if (s["num_points"] > 5000 && hi[2].get<double>() - lo[2].get<double>() < 0.1 &&
        std::abs(s["centroid"][2].get<double>()) < 0.05) {
      floor = true;
    }
    EXPECT_GT(s["centroid"][0].get<double>(), -0.5) << s.dump();
    EXPECT_GT(s["centroid"][2].get<double>(), -0.2) << s.dump();
    EXPECT_LT(s["centroid"][2].get<double>(), 2.6) << s.dump();
  }
  EXPECT_TRUE(floor) << "no floor segment at z = 0 in the map frame";
  json objects = BodyJson(client_->Get("/v1/maps/office/objects?limit=1000"));
  ASSERT_TRUE(MatchesSchema(objects, "objects_list.schema.json"));
  ASSERT_FALSE(objects["objects"].empty());
  bool merged = false;
  for (const auto& object : objects["objects"]) merged = merged || object["scans"].size() == 2;
  EXPECT_TRUE(merged) << "no object merged across the two overlapping views";
  json tree = BodyJson(client_->Get("/v1/maps/office/tree"));
  ASSERT_TRUE(MatchesSchema(tree, "tree.schema.json"));
  ASSERT_FALSE(tree["nodes"].empty());
  EXPECT_EQ(tree["nodes"][0]["members"].size(), segments["total"].get<size_t>());
  json liftable = BodyJson(
      client_->Get("/v1/maps/office/candidates?affordance=liftable&limit=10&level=object"));
  ASSERT_TRUE(MatchesSchema(liftable, "candidates.schema.json"));
  EXPECT_FALSE(liftable["candidates"].empty());
  // A table top is seen: its upper surface is occupied in the map.
  ASSERT_TRUE(WaitForOctree(*client_, "office"));
  int occupied_tops = 0, tables = 0;
  for (const auto& object : scene["objects"]) {
    if (object["class"] != "table") continue;
    ++tables;
    const auto& top = object["parts"][0];
    if (top["type"] != "box" || top["size"][2].get<double>() > 0.1) continue;
    const double x = top["centre"][0], y = top["centre"][1];
    const double z = top["centre"][2].get<double>() + top["size"][2].get<double>() / 2;
    json occ = BodyJson(client_->Get(("/v1/maps/office/occupancy?x=" + std::to_string(x) +
                                      "&y=" + std::to_string(y) + "&z=" + std::to_string(z))
                                         .c_str()));
    occupied_tops += occ["state"] == "occupied";
  }
  if (tables > 0) {
    EXPECT_GT(occupied_tops, 0) << "no table top centre is occupied";
  }
}

}  // namespace
}  // namespace affmap::itest
