// Auth roles with three tokens (read, write, admin), and the refusal to listen beyond loopback
// without tokens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include "http_util.h"
#include "suite_server.h"
#include "test_clouds.h"

namespace affmap::itest {
namespace {

const std::string kReader = "reader-token-0123456789";
const std::string kWriter = "writer-token-0123456789";
const std::string kAdmin = "admin-token-0123456789ab";

std::string ThreeTokenConfig() {
  return json{{"tokens",
               {{{"token", kReader}, {"role", "read"}, {"name", "rita-reader"}},
                {{"token", kWriter}, {"role", "write"}, {"name", "walt-writer"}},
                {{"token", kAdmin}, {"role", "admin"}, {"name", "ada-admin"}}}}}
      .dump();
}

json SixLabels(bool value) {
  return {{"pushable_forward", value}, {"pushable_backward", value}, {"pushable_left", value},
          {"pushable_right", value},   {"liftable", value},          {"graspable", value}};
}

class AuthTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ServerOptions options;
    options.config_json = ThreeTokenConfig();
    if (!server_.Start(options)) return;
    auto client = server_.get()->Client();
    const BoxScene scene;
    auto up = UploadScan(*client, "auth", BoxScenePcd(scene, PcdEncoding::kBinary),
                         BoxSceneMeta(scene, "auth-view"), Bearer(kWriter));
    scan_ = BodyJson(up).value("id", int64_t{0});
    setup_error_ = Describe(up);
  }
  static void TearDownTestSuite() { server_.Stop(); }

  void SetUp() override {
    AFFMAP_REQUIRE_SERVER(server_);
    client_ = server_.get()->Client();
    if (scan_ == 0) GTEST_FAIL() << "the writer's upload failed: " << setup_error_;
  }

  /// The id of a segment of the suite's scan.
  int64_t SomeSegment() {
    json list = BodyJson(client_->Get(
        ("/v1/maps/auth/segments?scan=" + std::to_string(scan_)).c_str(), Bearer(kReader)));
    return list.contains("segments") && !list["segments"].empty()
               ? list["segments"][0]["id"].get<int64_t>()
               : 0;
  }

  static inline SuiteServer server_;
  static inline int64_t scan_ = 0;
  static inline std::string setup_error_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(AuthTest, NoOrBadTokenIs401) {
  EXPECT_TRUE(IsError(client_->Get("/v1/maps"), 401, "unauthorized"));
  EXPECT_TRUE(
      IsError(client_->Get("/v1/maps", Bearer("not-a-known-token-at-all")), 401, "unauthorized"));
  EXPECT_TRUE(IsError(client_->Get("/v1/maps", {{"Authorization", "Basic " + kAdmin}}), 401,
                      "unauthorized"));
  EXPECT_TRUE(
      IsError(client_->Get("/v1/maps", {{"Authorization", "Bearer"}}), 401, "unauthorized"));
  EXPECT_TRUE(IsError(client_->Get("/v1/maps/nomap/scans"), 401, "unauthorized"))
      << "401 must come before 404";
  EXPECT_TRUE(IsError(client_->Get("/v1/openapi.json"), 401, "unauthorized"));
  const BoxScene scene;
  EXPECT_TRUE(IsError(UploadScan(*client_, "auth", BoxScenePcd(scene, PcdEncoding::kBinary),
                                 BoxSceneMeta(scene, "anon")),
                      401, "unauthorized"));
}

TEST_F(AuthTest, OpenEndpointsNeedNoToken) {
  auto health = client_->Get("/healthz");
  EXPECT_TRUE(IsJson(health, 200, "health.schema.json"));
  auto metrics = client_->Get("/metrics");
  ASSERT_TRUE(metrics && metrics->status == 200) << Describe(metrics);
}

TEST_F(AuthTest, ReaderMayOnlyRead) {
  const auto h = Bearer(kReader);
  EXPECT_TRUE(IsJson(client_->Get("/v1/maps", h), 200, "maps_list.schema.json"));
  EXPECT_TRUE(IsJson(client_->Get("/v1/maps/auth/scans", h), 200, "scans_list.schema.json"));
  EXPECT_TRUE(IsJson(client_->Get("/v1/models", h), 200, "models_list.schema.json"));
  EXPECT_TRUE(IsJson(client_->Get("/v1/maps/auth/candidates?affordance=liftable", h), 200,
                     "candidates.schema.json"));
  const BoxScene scene;
  EXPECT_TRUE(IsError(UploadScan(*client_, "auth", BoxScenePcd(scene, PcdEncoding::kBinary),
                                 BoxSceneMeta(scene, "r"), h),
                      403, "forbidden"));
  EXPECT_TRUE(
      IsError(client_->Put("/v1/maps/reader-map", h, "{}", "application/json"), 403, "forbidden"));
  const std::string labels = json{{"labels", SixLabels(true)}}.dump();
  EXPECT_TRUE(IsError(
      client_->Put(("/v1/maps/auth/segments/" + std::to_string(SomeSegment()) + "/labels").c_str(),
                   h, labels, "application/json"),
      403, "forbidden"));
  EXPECT_TRUE(IsError(client_->Delete(("/v1/maps/auth/scans/" + std::to_string(scan_)).c_str(), h),
                      403, "forbidden"));
  EXPECT_TRUE(
      IsError(client_->Post("/v1/models", h, R"({"synthetic_seeds": "1"})", "application/json"),
              403, "forbidden"));
  EXPECT_TRUE(IsError(client_->Get("/v1/plugins", h), 403, "forbidden"));
  EXPECT_TRUE(IsError(client_->Get("/v1/jobs/1", h), 403, "forbidden"));
}

TEST_F(AuthTest, WriterUploadsAndLabelsButIsNoAdmin) {
  const auto h = Bearer(kWriter);
  auto put = client_->Put("/v1/maps/writer-map", h, "{}", "application/json");
  EXPECT_TRUE(IsJson(put, 201, "common.schema.json#/$defs/Map"));
  EXPECT_TRUE(IsError(client_->Delete(("/v1/maps/auth/scans/" + std::to_string(scan_)).c_str(), h),
                      403, "forbidden"));
  EXPECT_TRUE(
      IsError(client_->Post("/v1/models", h, R"({"synthetic_seeds": "1"})", "application/json"),
              403, "forbidden"));
  EXPECT_TRUE(IsError(client_->Get("/v1/plugins", h), 403, "forbidden"));
  EXPECT_TRUE(
      IsError(client_->Post("/v1/models/1/activate", h, "", "application/json"), 403, "forbidden"));
  EXPECT_TRUE(IsJson(client_->Get("/v1/maps", h), 200, "maps_list.schema.json"));
}

TEST_F(AuthTest, LabelsCarryTheTokenName) {
  const int64_t segment = SomeSegment();
  ASSERT_GT(segment, 0);
  const std::string path = "/v1/maps/auth/segments/" + std::to_string(segment);
  json body = {{"labels", SixLabels(false)}};
  body["labels"]["liftable"] = true;
  auto put =
      client_->Put((path + "/labels").c_str(), Bearer(kWriter), body.dump(), "application/json");
  ASSERT_TRUE(IsJson(put, 200, "labels_updated.schema.json"));
  EXPECT_EQ(BodyJson(put)["labels"]["by"], "walt-writer");
  json seen = BodyJson(client_->Get(path.c_str(), Bearer(kReader)));
  ASSERT_TRUE(seen["labels"].is_object()) << seen.dump().substr(0, 400);
  EXPECT_EQ(seen["labels"]["by"], "walt-writer");
  EXPECT_EQ(seen["labels"]["liftable"], true);
  EXPECT_EQ(seen["labels"]["graspable"], false);
  // The admin overrides the labels of the whole object.
  json object_body = {{"labels", SixLabels(true)}, {"apply_to", "object"}};
  auto by_admin = client_->Put((path + "/labels").c_str(), Bearer(kAdmin), object_body.dump(),
                               "application/json");
  ASSERT_TRUE(IsJson(by_admin, 200, "labels_updated.schema.json"));
  json updated = BodyJson(by_admin);
  EXPECT_EQ(updated["labels"]["by"], "ada-admin");
  if (seen["object"].is_number_integer()) {
    json object = BodyJson(
        client_->Get(("/v1/maps/auth/objects/" + seen["object"].dump()).c_str(), Bearer(kReader)));
    auto members = object["members"].get<std::vector<int64_t>>();
    auto changed = updated["updated"].get<std::vector<int64_t>>();
    std::sort(members.begin(), members.end());
    std::sort(changed.begin(), changed.end());
    EXPECT_EQ(changed, members);
  }
}

TEST_F(AuthTest, AdminDoesEverything) {
  const auto h = Bearer(kAdmin);
  EXPECT_TRUE(IsJson(client_->Get("/v1/plugins", h), 200, "plugins_list.schema.json"));
  EXPECT_TRUE(IsError(client_->Get("/v1/jobs/99999999", h), 404, "not_found"));
  const BoxScene scene;
  auto up = UploadScan(*client_, "auth-admin", BoxScenePcd(scene, PcdEncoding::kBinary),
                       BoxSceneMeta(scene, "a"), h);
  ASSERT_TRUE(IsJson(up, 201, "scan_created.schema.json"));
  auto del = client_->Delete(("/v1/maps/auth-admin/scans/" + BodyJson(up)["id"].dump()).c_str(), h);
  EXPECT_TRUE(IsJson(del, 200, "deleted.schema.json"));
}

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

TEST(StartupTest, RefusesAllInterfacesWithoutTokens) {
  if (auto missing = MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  ServerProcess process;
  ServerOptions options;
  options.listen = "0.0.0.0:0";
  const StartResult started = process.Start(options);
  EXPECT_FALSE(started.serving) << "affmapd serves 0.0.0.0 with no tokens";
  if (started.serving) return;
  EXPECT_NE(process.last_exit_code(), 0);
  EXPECT_NE(process.last_exit_code(), -1) << "still running";
  const std::string text = Lower(process.StderrText());
  EXPECT_TRUE(text.find("token") != std::string::npos || text.find("loopback") != std::string::npos)
      << "no reason given: " << process.StderrText();
}

TEST(StartupTest, AllInterfacesWithTokensServes) {
  if (auto missing = MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  ServerProcess process;
  ServerOptions options;
  options.listen = "0.0.0.0:0";
  options.config_json = ThreeTokenConfig();
  const StartResult started = process.Start(options);
  ASSERT_TRUE(started.serving) << started.message;
  auto client = process.Client();
  EXPECT_TRUE(IsJson(client->Get("/v1/maps", Bearer(kReader)), 200, "maps_list.schema.json"));
  EXPECT_EQ(process.Stop(), 0) << process.StderrText();
}

TEST(StartupTest, RejectsInvalidConfig) {
  if (auto missing = MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  for (const char* config : {R"({"limits": {"upload_wrokers": 2}})",
                             R"({"tokens": [{"token": "short", "role": "read"}]})", "{not json"}) {
    ServerProcess process;
    ServerOptions options;
    options.config_json = config;
    const StartResult started = process.Start(options);
    EXPECT_FALSE(started.serving) << "served with config " << config;
    if (started.serving) continue;
    EXPECT_NE(process.last_exit_code(), 0);
    EXPECT_FALSE(process.StderrText().empty());
  }
}

}  // namespace
}  // namespace affmap::itest
