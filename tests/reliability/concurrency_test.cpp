// Concurrency: 8 uploaders (back to back, two maps) and 16 query clients (every read endpoint,
// ids drawn from the scans answered so far) at once for AFFMAP_CONCURRENCY_SECONDS (30). No
// request may get a 5xx or go unanswered, every query answers 200, and afterwards every stored
// scan's segments are consistent with its segmentation.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "http_util.h"
#include "reliability_util.h"
#include "server_process.h"
#include "suite_server.h"

namespace affmap::rtest {
namespace {

constexpr int kUploaders = 8;
constexpr int kQueryClients = 16;
constexpr int kSceneVariants = 15;
constexpr char kConfig[] = R"({"limits": {"upload_workers": 2, "upload_queue": 64}})";
const char* const kMaps[] = {"conc-a", "conc-b"};

double LoadSeconds() {
  const char* value = std::getenv("AFFMAP_CONCURRENCY_SECONDS");
  return value != nullptr && *value != '\0' ? std::atof(value) : 30.0;
}

/// What all clients saw, by request kind and status.
class Tally {
 public:
  /// Records one request; a problem (5xx, no answer, unexpected status) keeps its description.
  void Add(const std::string& kind, const httplib::Result& res, int expected) {
    std::lock_guard lock(mutex_);
    const int status = res ? res->status : 0;
    ++counts_[kind][status];
    if (status != expected && problems_.size() < 20) {
      problems_.push_back(kind + ": " + itest::Describe(res));
    }
  }
  /// Requests by kind and status, for the log.
  std::string Summary() const {
    std::lock_guard lock(mutex_);
    std::ostringstream out;
    for (const auto& [kind, by_status] : counts_) {
      out << "  " << kind << ":";
      for (const auto& [status, n] : by_status) out << " " << status << "x" << n;
      out << "\n";
    }
    return out.str();
  }
  std::vector<std::string> Problems() const {
    std::lock_guard lock(mutex_);
    return problems_;
  }
  int64_t Count(int status) const {
    std::lock_guard lock(mutex_);
    int64_t n = 0;
    for (const auto& [kind, by_status] : counts_) {
      auto it = by_status.find(status);
      if (it != by_status.end()) n += it->second;
    }
    return n;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::map<int, int64_t>> counts_;
  std::vector<std::string> problems_;
};

/// The scans answered 201 so far, shared by uploaders (writers) and query clients (readers).
class AckedScans {
 public:
  void Add(const AckedScan& scan) {
    std::lock_guard lock(mutex_);
    scans_.push_back(scan);
  }
  /// A random one, or false when there is none yet.
  bool Pick(std::mt19937& rng, AckedScan* scan) const {
    std::lock_guard lock(mutex_);
    if (scans_.empty()) return false;
    *scan = scans_[std::uniform_int_distribution<size_t>(0, scans_.size() - 1)(rng)];
    return true;
  }
  std::vector<AckedScan> All() const {
    std::lock_guard lock(mutex_);
    return scans_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<AckedScan> scans_;
};

/// One query: its kind (for the tally) and path.
struct Query {
  std::string kind;
  std::string path;
};

Query RandomQuery(std::mt19937& rng, const AckedScan& scan) {
  const std::string map = "/v1/maps/" + scan.map;
  const std::string id = std::to_string(scan.id);
  const std::vector<Query> all = {
      {"maps", "/v1/maps"},
      {"map", map},
      {"scans", map + "/scans?limit=20&offset=" + std::to_string(rng() % 50)},
      {"scan", map + "/scans/" + id},
      {"segmentation", map + "/scans/" + id + "/segmentation"},
      {"cloud", map + "/scans/" + id + "/cloud?max_points=500"},
      {"segments_of_scan", map + "/segments?scan=" + id},
      {"segments_filtered", map + "/segments?affordance=liftable&min_p=0.3&limit=50"},
      {"segments_bbox", map + "/segments?bbox=0,-2,-1,4,2,2&limit=50"},
      {"candidates", map + "/candidates?affordance=pushable_forward&limit=10"},
      {"candidates_objects",
       map + "/candidates?affordance=liftable&level=object&robot_pose=0,0,0.5"},
      {"objects", map + "/objects?limit=50"},
      {"tree", map + "/tree"},
      {"occupancy", map + "/occupancy?x=1.225&y=0.025&z=0.275"},
      {"voxels", map + "/voxels?limit=500"},
      {"octomap", map + "/octomap"},
      {"healthz", "/healthz"},
      {"metrics", "/metrics"},
  };
  return all[std::uniform_int_distribution<size_t>(0, all.size() - 1)(rng)];
}

TEST(ConcurrencyTest, UploadersAndQueriesAtOnceGiveNo5xxAndConsistentScans) {
  if (auto missing = itest::MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  const uint32_t seed = SeedFromEnv("AFFMAP_CONCURRENCY_SEED");
  itest::ServerProcess process;
  itest::ServerOptions options;
  options.config_json = kConfig;
  const auto started = process.Start(options);
  ASSERT_TRUE(started.serving) << started.message;

  std::vector<itest::BoxScene> scenes;
  std::vector<std::string> clouds;
  for (int i = 0; i < kSceneVariants; ++i) {
    scenes.push_back(VariedScene(i));
    clouds.push_back(itest::BoxScenePcd(scenes.back(), itest::PcdEncoding::kBinary));
  }
  Tally tally;
  AckedScans acked;
  std::atomic<bool> stop{false};
  std::atomic<int> upload_index{0};
  std::vector<std::thread> threads;
  for (int u = 0; u < kUploaders; ++u) {
    threads.emplace_back([&] {
      auto client = process.Client();
      while (!stop) {
        const int i = upload_index++;
        const int variant = i % kSceneVariants;
        const std::string map = kMaps[i % 2];
        auto res = itest::UploadScan(*client, map, clouds[variant],
                                     itest::BoxSceneMeta(scenes[variant], std::to_string(i)));
        tally.Add("upload", res, 201);
        if (res && res->status == 201)
          acked.Add(AckFromBody(itest::BodyJson(res), map, scenes[variant]));
      }
    });
  }
  for (int q = 0; q < kQueryClients; ++q) {
    threads.emplace_back([&, q] {
      std::mt19937 rng(seed + q);
      auto client = process.Client();
      while (!stop) {
        AckedScan scan;
        if (!acked.Pick(rng, &scan)) {
          tally.Add("healthz", client->Get("/healthz"), 200);
          continue;
        }
        const Query query = RandomQuery(rng, scan);
        tally.Add(query.kind, client->Get(query.path.c_str()), 200);
      }
    });
  }
  const double seconds = LoadSeconds();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  stop = true;
  for (auto& t : threads) t.join();
  ASSERT_TRUE(process.Alive()) << "affmapd died under load:\n" << process.StderrText();

  std::cout << "[ load     ] " << kUploaders << " uploaders + " << kQueryClients
            << " query clients for " << seconds << " s:\n"
            << tally.Summary();
  EXPECT_EQ(tally.Count(500) + tally.Count(503) + tally.Count(0), 0) << "5xx or no answer";
  for (const std::string& problem : tally.Problems()) ADD_FAILURE() << problem;

  auto client = process.Client();
  client->set_keep_alive(true);
  const std::vector<AckedScan> all = acked.All();
  ASSERT_FALSE(all.empty()) << "no upload succeeded";
  for (const AckedScan& scan : all) EXPECT_TRUE(ScanIsWhole(*client, scan));
  size_t listed = 0;
  EXPECT_TRUE(AllMapsConsistent(*client, &listed));
  EXPECT_EQ(listed, all.size()) << "stored scans other than those answered 201";
  std::cout << "[ checked  ] " << all.size() << " scans answered 201, " << listed
            << " stored scans consistent with their segmentation\n";
  RecordProperty("scans", static_cast<int>(all.size()));
  EXPECT_EQ(process.Stop(), 0) << process.StderrText();
  EXPECT_EQ(IntegrityCheck(process.data_dir() + "/affmap.db"), "ok");
}

}  // namespace
}  // namespace affmap::rtest
