// Configured limits: body, points per scan and header size give 413; a full upload queue gives
// 503 with Retry-After.
#include <gtest/gtest.h>

#include <optional>
#include <thread>
#include <vector>

#include "http_util.h"
#include "suite_server.h"
#include "test_clouds.h"

namespace affmap::itest {
namespace {

BoxScene SceneOfSize(int width, int height) {
  BoxScene scene;
  scene.width_px = width;
  scene.height_px = height;
  scene.focal_px = 130.0 * width / 160;
  return scene;
}

class SizeLimitTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ServerOptions options;
    options.config_json = R"({"limits": {"max_body_bytes": 200000, "max_points_per_scan": 5000,
                                         "max_header_bytes": 4096}})";
    server_.Start(options);
  }
  static void TearDownTestSuite() { server_.Stop(); }
  void SetUp() override {
    AFFMAP_REQUIRE_SERVER(server_);
    client_ = server_.get()->Client();
  }
  httplib::Result Upload(const BoxScene& scene) {
    return UploadScan(*client_, "limits", BoxScenePcd(scene, PcdEncoding::kBinary),
                      BoxSceneMeta(scene, "limits"));
  }

  static inline SuiteServer server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(SizeLimitTest, SmallScanFits) {
  EXPECT_TRUE(
      IsJson(Upload(SceneOfSize(80, 60)), 201, "scan_created.schema.json"));  // 77 KB, 4800 points
}

TEST_F(SizeLimitTest, BodyOverLimitIs413) {
  EXPECT_TRUE(IsError(Upload(SceneOfSize(160, 120)), 413, "payload_too_large"));  // 307 KB
  auto put = client_->Put("/v1/maps/big-body", std::string(300000, ' ') + "{}", "application/json");
  EXPECT_TRUE(IsError(put, 413, "payload_too_large"));
}

TEST_F(SizeLimitTest, PointsOverLimitIs413) {
  EXPECT_TRUE(
      IsError(Upload(SceneOfSize(100, 60)), 413, "payload_too_large"));  // 6000 points, 96 KB
}

TEST_F(SizeLimitTest, HeaderOverLimitIs413) {
  httplib::Headers headers;
  for (int i = 0; i < 10; ++i) headers.emplace("X-Pad-" + std::to_string(i), std::string(500, 'p'));
  EXPECT_TRUE(IsError(client_->Get("/v1/maps", headers), 413, "payload_too_large"));
  auto health = client_->Get("/healthz");
  EXPECT_TRUE(health && health->status == 200) << Describe(health);
}

TEST(QueueLimitTest, FullQueueAnswers503WithRetryAfter) {
  if (auto missing = MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  ServerProcess process;
  ServerOptions options;
  options.config_json = R"({"limits": {"upload_workers": 1, "upload_queue": 1}})";
  const StartResult started = process.Start(options);
  ASSERT_TRUE(started.serving) << started.message;

  BoxScene scene;
  scene.width_px = 640;
  scene.height_px = 480;
  scene.focal_px = 525;
  const std::string cloud = BoxScenePcd(scene, PcdEncoding::kBinary);
  const json meta = BoxSceneMeta(scene, "queue");
  constexpr int kUploads = 6;
  std::vector<std::optional<httplib::Result>> results(kUploads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kUploads; ++i) {
    threads.emplace_back([&, i] {
      auto client = process.Client();
      results[i].emplace(UploadScan(*client, "queue", cloud, meta));
    });
  }
  for (auto& t : threads) t.join();
  int created = 0, busy = 0;
  for (const auto& slot : results) {
    ASSERT_TRUE(slot.has_value());
    const httplib::Result& res = *slot;
    ASSERT_TRUE(res) << Describe(res);
    if (res->status == 201) {
      ++created;
      continue;
    }
    ASSERT_TRUE(IsError(res, 503, "busy"));
    ++busy;
    const std::string retry = res->get_header_value("Retry-After");
    EXPECT_FALSE(retry.empty()) << "503 without Retry-After";
    EXPECT_GT(std::atoi(retry.c_str()), 0) << retry;
  }
  EXPECT_GE(created, 1);
  EXPECT_GE(busy, 1) << "six parallel uploads never filled a queue of one";
  json list = BodyJson(process.Client()->Get("/v1/maps/queue/scans"));
  EXPECT_EQ(list["total"], created) << "a refused upload was stored";
  EXPECT_EQ(process.Stop(), 0) << process.StderrText();
}

}  // namespace
}  // namespace affmap::itest
