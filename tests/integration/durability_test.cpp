// Restarts on the same data dir: after SIGTERM everything is served as before; after kill -9
// during uploads every scan answered 201 is there, and the database passes integrity_check.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "http_util.h"
#include "suite_server.h"
#include "test_clouds.h"

namespace affmap::itest {
namespace {

/// PRAGMA integrity_check of the database, opened read-only: "ok" or the problems.
std::string IntegrityCheck(const std::string& db_path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string error = db ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close(db);
    return "open failed: " + error;
  }
  std::string result;
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &statement, nullptr) == SQLITE_OK) {
    while (sqlite3_step(statement) == SQLITE_ROW) {
      if (!result.empty()) result += "; ";
      result += reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
    }
  } else {
    result = std::string("prepare failed: ") + sqlite3_errmsg(db);
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return result;
}

std::string UploadCloud() {
  BoxScene scene;
  scene.width_px = 80;
  scene.height_px = 60;
  scene.focal_px = 65;
  return BoxScenePcd(scene, PcdEncoding::kBinary);
}

TEST(DurabilityTest, RestartAfterSigtermServesTheSameScans) {
  if (auto missing = MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  ServerProcess process;
  ASSERT_TRUE(process.Start({}).serving) << process.StderrText();
  auto client = process.Client();
  const BoxScene scene;
  for (const char* name : {"first", "second"}) {
    ASSERT_TRUE(IsJson(UploadScan(*client, "persist", BoxScenePcd(scene, PcdEncoding::kBinary),
                                  BoxSceneMeta(scene, name)),
                       201, "scan_created.schema.json"));
  }
  auto label_target =
      BodyJson(client->Get("/v1/maps/persist/segments?limit=1"))["segments"][0]["id"];
  json labels = {{"labels",
                  {{"pushable_forward", true},
                   {"pushable_backward", true},
                   {"pushable_left", false},
                   {"pushable_right", false},
                   {"liftable", false},
                   {"graspable", false}}}};
  ASSERT_TRUE(
      IsJson(client->Put(("/v1/maps/persist/segments/" + label_target.dump() + "/labels").c_str(),
                         labels.dump(), "application/json"),
             200, "labels_updated.schema.json"));
  const char* paths[] = {"/v1/maps/persist",
                         "/v1/maps/persist/scans",
                         "/v1/maps/persist/segments?limit=1000",
                         "/v1/maps/persist/objects?limit=1000",
                         "/v1/maps/persist/occupancy?x=1.225&y=0.025&z=0.275",
                         "/v1/models"};
  ASSERT_TRUE(WaitForOctree(*client, "persist"));
  std::vector<json> before;
  for (const char* path : paths) before.push_back(BodyJson(client->Get(path)));
  ASSERT_EQ(before[4]["state"], "occupied");

  ASSERT_EQ(process.Stop(), 0) << process.StderrText();
  ASSERT_TRUE(process.Restart().serving) << process.StderrText();
  client = process.Client();
  for (size_t i = 0; i < std::size(paths); ++i) {
    EXPECT_EQ(BodyJson(client->Get(paths[i])), before[i]) << paths[i];
  }
  auto octomap = client->Get("/v1/maps/persist/octomap");
  ASSERT_TRUE(octomap && octomap->status == 200) << Describe(octomap);
  EXPECT_EQ(octomap->body.rfind("# Octomap OcTree binary file", 0), 0u);
  EXPECT_EQ(process.Stop(), 0) << process.StderrText();
  EXPECT_EQ(IntegrityCheck(process.data_dir() + "/affmap.db"), "ok");
}

TEST(DurabilityTest, KillDuringUploadsLosesNothingAcknowledged) {
  if (auto missing = MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  ServerProcess process;
  ASSERT_TRUE(process.Start({}).serving) << process.StderrText();
  const std::string cloud = UploadCloud();
  const json meta = BoxSceneMeta(BoxScene{}, "crash");

  std::mutex mutex;
  std::condition_variable acked_cv;
  std::vector<int64_t> acked;
  std::atomic<bool> stop{false};
  std::vector<std::thread> uploaders;
  for (int t = 0; t < 3; ++t) {
    uploaders.emplace_back([&] {
      auto client = process.Client();
      while (!stop) {
        auto res = UploadScan(*client, "crash", cloud, meta);
        if (!res) break;  // the server is gone
        if (res->status == 201) {
          std::lock_guard lock(mutex);
          acked.push_back(BodyJson(res)["id"]);
          acked_cv.notify_all();
        }
      }
    });
  }
  {
    std::unique_lock lock(mutex);
    acked_cv.wait_for(lock, std::chrono::seconds(120), [&] { return acked.size() >= 8; });
  }
  process.Kill();  // uploads are in flight: three clients upload back to back
  stop = true;
  for (auto& t : uploaders) t.join();
  std::vector<int64_t> acknowledged;
  {
    std::lock_guard lock(mutex);
    acknowledged = acked;
  }
  ASSERT_GE(acknowledged.size(), 8u) << process.StderrText();

  ASSERT_TRUE(process.Restart().serving) << process.StderrText();
  auto client = process.Client();
  for (int64_t id : acknowledged) {
    const std::string path = "/v1/maps/crash/scans/" + std::to_string(id);
    auto scan = client->Get(path.c_str());
    EXPECT_TRUE(IsJson(scan, 200, "common.schema.json#/$defs/Scan")) << "acknowledged scan " << id;
    auto seg =
        client->Get((path + "/segmentation").c_str(), {{"Accept", "application/octet-stream"}});
    EXPECT_TRUE(seg && seg->status == 200 && seg->body.size() == 4u * 80u * 60u)
        << "scan " << id << ": " << Describe(seg);
  }
  json list = BodyJson(client->Get("/v1/maps/crash/scans?limit=1000"));
  EXPECT_GE(list["total"].get<size_t>(), acknowledged.size());
  // The map is consistent: every listed scan has its segments.
  json segments = BodyJson(client->Get("/v1/maps/crash/segments?limit=1"));
  EXPECT_GT(segments["total"].get<int>(), 0);
  // New uploads still work after the crash.
  EXPECT_TRUE(IsJson(UploadScan(*client, "crash", cloud, meta), 201, "scan_created.schema.json"));
  ASSERT_EQ(process.Stop(), 0) << process.StderrText();
  EXPECT_EQ(IntegrityCheck(process.data_dir() + "/affmap.db"), "ok");
}

}  // namespace
}  // namespace affmap::itest
