// Crash consistency: ten rounds of 100 concurrent uploads from 12 client threads, the server
// killed with SIGKILL at a random moment (after a seeded random number of 201 answers plus a
// random delay), then restarted on the same data dir. After each restart every scan answered
// 201 in any round so far is present and whole, no listed scan is half-written, and the
// database passes PRAGMA integrity_check (checked right after the kill and after the last stop).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "http_util.h"
#include "reliability_util.h"
#include "server_process.h"
#include "suite_server.h"

namespace affmap::rtest {
namespace {

using itest::ServerProcess;

constexpr int kRounds = 10;
constexpr int kUploadsPerRound = 100;
constexpr int kClientThreads = 12;
constexpr int kSceneVariants = 15;
constexpr char kConfig[] = R"({"limits": {"upload_workers": 2, "upload_queue": 128}})";

/// The clouds and metas the uploads cycle through.
struct UploadSet {
  std::vector<itest::BoxScene> scenes;
  std::vector<std::string> clouds;
  std::vector<json> metas;
};

UploadSet MakeUploadSet() {
  UploadSet set;
  for (int i = 0; i < kSceneVariants; ++i) {
    set.scenes.push_back(VariedScene(i));
    set.clouds.push_back(itest::BoxScenePcd(set.scenes.back(), itest::PcdEncoding::kBinary));
    set.metas.push_back(itest::BoxSceneMeta(set.scenes.back(), "crash-" + std::to_string(i)));
  }
  return set;
}

/// What one round's clients saw.
struct RoundOutcome {
  std::vector<AckedScan> acked;
  int unanswered = 0;              ///< no response: in flight (or not sent) at the kill
  std::vector<std::string> wrong;  ///< any answer but 201, or no answer before the kill
};

/// Shared state of one round's client threads and the killer.
class Round {
 public:
  Round(ServerProcess& process, const UploadSet& uploads, int round)
      : process_(process), uploads_(uploads), round_(round) {}

  /// Runs the clients, kills the server after kill_after_acks answers 201 and delay_ms more
  /// (or when all uploads are done), joins the clients.
  RoundOutcome Run(int kill_after_acks, int delay_ms) {
    std::vector<std::thread> clients;
    for (int t = 0; t < kClientThreads; ++t) clients.emplace_back([this] { Client(); });
    {
      std::unique_lock lock(mutex_);
      changed_.wait_for(lock, std::chrono::seconds(180), [&] {
        return static_cast<int>(outcome_.acked.size()) >= kill_after_acks ||
               finished_ == kClientThreads;
      });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    killed_ = true;
    process_.Kill();
    for (auto& t : clients) t.join();
    return outcome_;
  }

 private:
  std::string MapFor(int i) const {
    // Most uploads go to two maps new in this round (created while uploads race), one in ten
    // to a map every round adds to; maps stay small so that rounds take the same time.
    if (i % 10 == 3) return "crash-shared";
    return "round-" + std::to_string(round_) + (i % 2 == 0 ? "-a" : "-b");
  }

  void Client() {
    auto client = process_.Client();
    for (int i; (i = next_++) < kUploadsPerRound;) {
      const int variant = (round_ * kUploadsPerRound + i) % kSceneVariants;
      const std::string map = MapFor(i);
      auto res = itest::UploadScan(*client, map, uploads_.clouds[variant], uploads_.metas[variant]);
      std::lock_guard lock(mutex_);
      if (res && res->status == 201) {
        outcome_.acked.push_back(AckFromBody(itest::BodyJson(res), map, uploads_.scenes[variant]));
      } else if (!res && killed_) {
        ++outcome_.unanswered;
      } else {
        outcome_.wrong.push_back("upload " + std::to_string(i) + ": " + itest::Describe(res));
      }
      changed_.notify_all();
      if (!res) break;  // the server is gone
    }
    std::lock_guard lock(mutex_);
    ++finished_;
    changed_.notify_all();
  }

  ServerProcess& process_;
  const UploadSet& uploads_;
  const int round_;
  std::atomic<int> next_{0};
  std::atomic<bool> killed_{false};
  std::mutex mutex_;
  std::condition_variable changed_;
  int finished_ = 0;
  RoundOutcome outcome_;
};

long long Ms(std::chrono::steady_clock::duration d) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(d).count();
}

/// Checks every acknowledged scan and every listed scan; the count checked in *listed.
void ExpectNothingLost(ServerProcess& process, const std::vector<AckedScan>& acked, int round,
                       size_t* listed) {
  auto client = process.Client();
  client->set_keep_alive(true);
  for (const AckedScan& scan : acked) {
    EXPECT_TRUE(ScanIsWhole(*client, scan)) << "after the restart of round " << round;
  }
  EXPECT_TRUE(AllMapsConsistent(*client, listed)) << "after the restart of round " << round;
}

TEST(CrashConsistencyTest, KillNineDuringConcurrentUploadsLosesNothingAcknowledged) {
  if (auto missing = itest::MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  std::mt19937 rng(SeedFromEnv("AFFMAP_CRASH_SEED"));
  const UploadSet uploads = MakeUploadSet();
  ServerProcess process;
  itest::ServerOptions options;
  options.config_json = kConfig;
  std::vector<AckedScan> acked_so_far;
  int unanswered_total = 0;
  const auto started = process.Start(options);
  ASSERT_TRUE(started.serving) << started.message;
  for (int round = 0; round < kRounds; ++round) {
    const int kill_after = std::uniform_int_distribution<int>(0, 90)(rng);
    const int delay_ms = std::uniform_int_distribution<int>(0, 25)(rng);
    const auto t0 = std::chrono::steady_clock::now();
    Round runner(process, uploads, round);
    const RoundOutcome outcome = runner.Run(kill_after, delay_ms);
    for (const std::string& problem : outcome.wrong)
      ADD_FAILURE() << "round " << round << ": " << problem;
    acked_so_far.insert(acked_so_far.end(), outcome.acked.begin(), outcome.acked.end());
    unanswered_total += outcome.unanswered;
    EXPECT_EQ(IntegrityCheck(process.data_dir() + "/affmap.db"), "ok")
        << "right after the kill of round " << round;

    const auto t1 = std::chrono::steady_clock::now();
    ASSERT_TRUE(process.Restart().serving) << "round " << round << ": " << process.StderrText();
    const auto t2 = std::chrono::steady_clock::now();
    size_t listed = 0;
    ExpectNothingLost(process, acked_so_far, round, &listed);
    const auto t3 = std::chrono::steady_clock::now();
    std::cout << "[ round " << round << "  ] kill -9 after " << kill_after << " acks + " << delay_ms
              << " ms: " << outcome.acked.size() << " answered 201, " << outcome.unanswered
              << " unanswered; after restart " << acked_so_far.size()
              << " acknowledged scans whole, " << listed << " listed scans consistent (uploads "
              << Ms(t1 - t0) << " ms, restart " << Ms(t2 - t1) << " ms, checks " << Ms(t3 - t2)
              << " ms)\n";
    if (HasFailure()) break;  // the next rounds would repeat the same failures
  }
  ASSERT_EQ(process.Stop(), 0) << process.StderrText();
  EXPECT_EQ(IntegrityCheck(process.data_dir() + "/affmap.db"), "ok") << "after the last stop";
  RecordProperty("acknowledged_scans", static_cast<int>(acked_so_far.size()));
  RecordProperty("unanswered_uploads", unanswered_total);
  std::cout << "[ total    ] " << kRounds << " kills survived, " << acked_so_far.size()
            << " acknowledged scans all whole, " << unanswered_total << " uploads cut off\n";
}

}  // namespace
}  // namespace affmap::rtest
