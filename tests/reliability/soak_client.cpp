// affmap_soak: starts a fresh affmapd (tests/integration ServerProcess) and drives it with mixed
// load at a bounded rate: uploads (the oldest scans deleted beyond --keep-scans, so the map's
// size levels off), queries over every read endpoint and label edits. It samples the server's
// VmRSS every --sample-seconds and passes when no request got a 5xx or went unanswered, the
// server stayed up, every stored scan is consistent at the end, and RSS grew by less than
// --max-growth-percent between the end of the warm-up and the end. deploy/run-soak.sh runs it.
//
// Usage: affmap_soak [--seconds 600] [--warmup-seconds 120] [--sample-seconds 10]
//   [--upload-rate 2] [--query-rate 40] [--label-rate 2] [--keep-scans 40]
//   [--max-growth-percent 10] [--report FILE.json]
// The server is $AFFMAPD_BIN, else the build's affmapd.
#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "http_util.h"
#include "reliability_util.h"
#include "server_process.h"
#include "suite_server.h"

namespace affmap::rtest {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kQueryThreads = 4;
constexpr int kSceneVariants = 15;
constexpr char kMap[] = "soak";

/// Command-line settings.
struct SoakOptions {
  double seconds = 600;
  double warmup_seconds = 120;
  double sample_seconds = 10;
  double upload_rate = 2;  ///< per second
  double query_rate = 40;
  double label_rate = 2;
  int keep_scans = 40;
  double max_growth_percent = 10;
  std::string report_path;
};

bool ParseOptions(int argc, char** argv, SoakOptions* options) {
  std::map<std::string, double*> numbers = {{"--seconds", &options->seconds},
                                            {"--warmup-seconds", &options->warmup_seconds},
                                            {"--sample-seconds", &options->sample_seconds},
                                            {"--upload-rate", &options->upload_rate},
                                            {"--query-rate", &options->query_rate},
                                            {"--label-rate", &options->label_rate},
                                            {"--max-growth-percent", &options->max_growth_percent}};
  for (int i = 1; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "affmap_soak: " << flag << " needs a value\n";
      return false;
    }
    const std::string value = argv[i + 1];
    if (flag == "--report") {
      options->report_path = value;
    } else if (flag == "--keep-scans") {
      options->keep_scans = std::atoi(value.c_str());
    } else if (numbers.count(flag)) {
      *numbers[flag] = std::atof(value.c_str());
    } else {
      std::cerr << "affmap_soak: unknown flag " << flag << "\n";
      return false;
    }
  }
  return options->seconds > 0 && options->warmup_seconds < options->seconds &&
         options->sample_seconds > 0 && options->keep_scans > 0;
}

/// The pid of our child process named affmapd (the server ServerProcess started), or -1.
pid_t ServerPid() {
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return -1;
  pid_t found = -1;
  while (dirent* entry = readdir(proc)) {
    const pid_t pid = std::atoi(entry->d_name);
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(stat, line);
    const size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    const std::string comm = line.substr(line.find('(') + 1, close - line.find('(') - 1);
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == getpid() && comm == "affmapd") found = pid;
  }
  closedir(proc);
  return found;
}

/// VmRSS of a process in KiB (-1 when it cannot be read).
long RssKib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

/// Requests by kind and status, with latencies, shared by all load threads.
class Stats {
 public:
  void Add(const std::string& kind, const httplib::Result& res, double ms) {
    std::lock_guard lock(mutex_);
    const int status = res ? res->status : 0;
    ++by_kind_[kind][status];
    latencies_ms_[kind].push_back(ms);
    if ((status >= 500 || status == 0) && failures_.size() < 20) {
      failures_.push_back(kind + ": " + itest::Describe(res));
    } else if (status >= 400 && notes_.size() < 20) {
      notes_.push_back(kind + ": " + itest::Describe(res));
    }
  }
  /// Requests that got a 5xx or no answer.
  int64_t Bad() const {
    std::lock_guard lock(mutex_);
    int64_t n = 0;
    for (const auto& [kind, statuses] : by_kind_) {
      for (const auto& [status, count] : statuses) n += status >= 500 || status == 0 ? count : 0;
    }
    return n;
  }
  int64_t Total() const {
    std::lock_guard lock(mutex_);
    int64_t n = 0;
    for (const auto& [kind, statuses] : by_kind_) {
      for (const auto& [status, count] : statuses) n += count;
    }
    return n;
  }
  /// {"kind": {"statuses": {"200": n}, "p50_ms", "p99_ms"}}.
  json ToJson() const {
    std::lock_guard lock(mutex_);
    json out = json::object();
    for (const auto& [kind, statuses] : by_kind_) {
      json entry;
      for (const auto& [status, count] : statuses)
        entry["statuses"][std::to_string(status)] = count;
      std::vector<double> ms = latencies_ms_.at(kind);
      std::sort(ms.begin(), ms.end());
      entry["p50_ms"] = ms[ms.size() / 2];
      entry["p99_ms"] = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
      out[kind] = entry;
    }
    return out;
  }
  std::vector<std::string> Failures() const {
    std::lock_guard lock(mutex_);
    return failures_;
  }
  /// The first 4xx answers (not failures: e.g. a label edit racing a delete).
  std::vector<std::string> Notes() const {
    std::lock_guard lock(mutex_);
    return notes_;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::map<int, int64_t>> by_kind_;
  std::map<std::string, std::vector<double>> latencies_ms_;
  std::vector<std::string> failures_;
  std::vector<std::string> notes_;
};

/// Calls work at a fixed rate until stop; a late call moves the schedule on, never bursts.
template <typename Work>
void Paced(double rate_per_s, const std::atomic<bool>& stop, Work work) {
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_per_s));
  auto next = Clock::now();
  while (!stop) {
    work();
    next += period;
    const auto now = Clock::now();
    if (next < now) next = now;
    while (!stop && Clock::now() < next) {
      std::this_thread::sleep_for(
          std::min<Clock::duration>(next - Clock::now(), std::chrono::milliseconds(200)));
    }
  }
}

/// The soak run: load threads, the scans kept, the RSS samples.
class Soak {
 public:
  Soak(const SoakOptions& options, itest::ServerProcess& process, uint32_t seed)
      : options_(options), process_(process), seed_(seed) {
    for (int i = 0; i < kSceneVariants; ++i) {
      scenes_.push_back(VariedScene(i));
      clouds_.push_back(itest::BoxScenePcd(scenes_.back(), itest::PcdEncoding::kBinary));
    }
  }

  /// Runs the load for options.seconds, sampling RSS of pid; false when the server died.
  bool Run(pid_t pid) {
    std::vector<std::thread> threads(2 + kQueryThreads);
    threads[0] = std::thread([this] {
      auto client = process_.Client();
      Paced(options_.upload_rate, stop_, [&] { UploadOne(*client); });
    });
    threads[1] = std::thread([this] {
      std::mt19937 rng(seed_ + 7);
      auto client = process_.Client();
      Paced(options_.label_rate, stop_, [&] { LabelOne(*client, rng); });
    });
    for (int q = 0; q < kQueryThreads; ++q) {
      threads[2 + q] = std::thread([this, q] {
        std::mt19937 rng(seed_ + 100 + q);
        auto client = process_.Client();
        Paced(options_.query_rate / kQueryThreads, stop_, [&] { QueryOne(*client, rng); });
      });
    }
    const auto start = Clock::now();
    bool alive = true;
    for (int k = 0; alive; ++k) {
      const auto at = start + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(k * options_.sample_seconds));
      std::this_thread::sleep_until(at);
      const double t = std::chrono::duration<double>(Clock::now() - start).count();
      alive = process_.Alive();
      Sample(t, alive ? RssKib(pid) : -1);
      if (t + 1e-6 >= options_.seconds) break;
    }
    stop_ = true;
    for (auto& thread : threads) thread.join();
    return alive && process_.Alive();
  }

  const Stats& stats() const { return stats_; }
  const json& samples() const { return samples_; }
  int64_t uploads_total() const { return uploads_total_; }

 private:
  template <typename Call>
  httplib::Result Timed(const std::string& kind, Call call) {
    const auto t0 = Clock::now();
    httplib::Result res = call();
    stats_.Add(kind, res, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    return res;
  }

  void UploadOne(httplib::Client& client) {
    const int i = static_cast<int>(uploads_total_++);
    const int variant = i % kSceneVariants;
    auto res = Timed("upload", [&] {
      return itest::UploadScan(client, kMap, clouds_[variant],
                               itest::BoxSceneMeta(scenes_[variant], std::to_string(i)));
    });
    if (!res || res->status != 201) return;
    const int64_t id = itest::BodyJson(res)["id"];
    int64_t oldest = 0;
    {
      std::lock_guard lock(mutex_);
      kept_.push_back(id);
      if (static_cast<int>(kept_.size()) <= options_.keep_scans) return;
      oldest = kept_.front();
      kept_.pop_front();
    }
    const std::string path = std::string("/v1/maps/") + kMap + "/scans/" + std::to_string(oldest);
    Timed("delete_scan", [&] { return client.Delete(path.c_str()); });
  }

  bool PickScan(std::mt19937& rng, int64_t* id) {
    std::lock_guard lock(mutex_);
    if (kept_.empty()) return false;
    // The newest half: the oldest may be deleted while a query runs (a 404, not a failure).
    const size_t from = kept_.size() / 2;
    *id = kept_[std::uniform_int_distribution<size_t>(from, kept_.size() - 1)(rng)];
    return true;
  }

  void LabelOne(httplib::Client& client, std::mt19937& rng) {
    int64_t scan = 0;
    if (!PickScan(rng, &scan)) return;
    const std::string map = std::string("/v1/maps/") + kMap;
    auto segments = Timed("segments_of_scan", [&] {
      return client.Get((map + "/segments?scan=" + std::to_string(scan)).c_str());
    });
    const json list = itest::BodyJson(segments);
    if (!list.contains("segments") || list["segments"].empty()) return;
    const json& segment = list["segments"][std::uniform_int_distribution<size_t>(
        0, list["segments"].size() - 1)(rng)];
    json labels;
    for (const char* key : {"pushable_forward", "pushable_backward", "pushable_left",
                            "pushable_right", "liftable", "graspable"}) {
      labels[key] = rng() % 2 == 0;
    }
    const json body = {{"labels", labels}, {"apply_to", rng() % 2 == 0 ? "segment" : "object"}};
    const std::string path = map + "/segments/" + segment["id"].dump() + "/labels";
    Timed("label_edit", [&] { return client.Put(path.c_str(), body.dump(), "application/json"); });
  }

  void QueryOne(httplib::Client& client, std::mt19937& rng) {
    int64_t scan = 0;
    if (!PickScan(rng, &scan)) {
      Timed("healthz", [&] { return client.Get("/healthz"); });
      return;
    }
    const std::string map = std::string("/v1/maps/") + kMap;
    const std::string id = std::to_string(scan);
    static const char* const kKinds[] = {
        "scan", "segmentation", "segments", "candidates", "candidates_robot", "objects",
        "tree", "occupancy",    "voxels",   "scans",      "healthz",          "metrics"};
    const std::string kind = kKinds[rng() % std::size(kKinds)];
    std::string path;
    if (kind == "scan") path = map + "/scans/" + id;
    if (kind == "segmentation") path = map + "/scans/" + id + "/segmentation";
    if (kind == "segments") path = map + "/segments?affordance=liftable&min_p=0.2&limit=100";
    if (kind == "candidates") path = map + "/candidates?affordance=pushable_forward&limit=10";
    if (kind == "candidates_robot")
      path = map + "/candidates?affordance=liftable&level=object&robot_pose=0,0,0.3";
    if (kind == "objects") path = map + "/objects?limit=100";
    if (kind == "tree") path = map + "/tree";
    if (kind == "occupancy") path = map + "/occupancy?x=1.225&y=0.025&z=0.275";
    if (kind == "voxels") path = map + "/voxels?limit=1000";
    if (kind == "scans") path = map + "/scans?limit=50";
    if (kind == "healthz") path = "/healthz";
    if (kind == "metrics") path = "/metrics";
    Timed(kind, [&] { return client.Get(path.c_str()); });
  }

  void Sample(double t, long rss_kib) {
    size_t kept = 0;
    {
      std::lock_guard lock(mutex_);
      kept = kept_.size();
    }
    samples_.push_back(
        {{"t_s", t}, {"rss_kib", rss_kib}, {"scans_kept", kept}, {"requests", stats_.Total()}});
    std::printf("t=%6.1fs rss=%7.1f MiB scans=%3zu requests=%lld bad=%lld\n", t, rss_kib / 1024.0,
                kept, static_cast<long long>(stats_.Total()), static_cast<long long>(stats_.Bad()));
    std::fflush(stdout);
  }

  const SoakOptions options_;
  itest::ServerProcess& process_;
  const uint32_t seed_;
  std::vector<itest::BoxScene> scenes_;
  std::vector<std::string> clouds_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> uploads_total_{0};
  std::mutex mutex_;
  std::deque<int64_t> kept_;
  Stats stats_;
  json samples_ = json::array();
};

/// The RSS sample at or just after the warm-up, and the last one.
bool WarmAndEnd(const json& samples, double warmup_s, long* warm_kib, long* end_kib,
                long* max_after_kib) {
  *warm_kib = *end_kib = *max_after_kib = -1;
  for (const json& s : samples) {
    const long rss = s["rss_kib"];
    if (s["t_s"].get<double>() + 1e-6 < warmup_s) continue;
    if (*warm_kib < 0) *warm_kib = rss;
    *max_after_kib = std::max(*max_after_kib, rss);
    *end_kib = rss;
  }
  return *warm_kib > 0 && *end_kib > 0;
}

int RunSoak(const SoakOptions& options) {
  if (auto missing = itest::MissingBinaryMessage(); !missing.empty()) {
    std::cerr << "affmap_soak: " << missing << "\n";
    return 2;
  }
  const uint32_t seed = std::random_device{}();
  itest::ServerProcess process;
  const auto started = process.Start({});
  if (!started.serving) {
    std::cerr << "affmap_soak: " << started.message << "\n";
    return 2;
  }
  const pid_t pid = ServerPid();
  std::printf(
      "affmap_soak: affmapd pid %d on port %d, %.0f s (warm-up %.0f s), rates/s: "
      "upload %.1f, query %.1f, label %.1f; keeping %d scans\n",
      pid, process.port(), options.seconds, options.warmup_seconds, options.upload_rate,
      options.query_rate, options.label_rate, options.keep_scans);
  Soak soak(options, process, seed);
  const bool alive = soak.Run(pid);

  std::vector<std::string> problems;
  for (const std::string& failure : soak.stats().Failures()) problems.push_back(failure);
  if (!alive) problems.push_back("affmapd died:\n" + process.StderrText());
  size_t consistent = 0;
  if (alive) {
    auto client = process.Client();
    client->set_keep_alive(true);
    auto check = MapHasNoHalfWrittenScan(*client, kMap, &consistent);
    if (!check) problems.push_back(std::string("consistency: ") + check.message());
    const int code = process.Stop();
    if (code != 0) problems.push_back("affmapd exited " + std::to_string(code) + " on SIGTERM");
  }
  long warm = -1, end = -1, max_after = -1;
  double growth = 0;
  if (!WarmAndEnd(soak.samples(), options.warmup_seconds, &warm, &end, &max_after)) {
    problems.push_back("no RSS sample after the warm-up");
  } else {
    growth = 100.0 * (end - warm) / warm;
    if (growth >= options.max_growth_percent) {
      problems.push_back("RSS grew " + std::to_string(growth) + " % after the warm-up");
    }
  }
  const int64_t bad = soak.stats().Bad();
  const int64_t total = soak.stats().Total();
  json report = {{"seconds", options.seconds},
                 {"warmup_seconds", options.warmup_seconds},
                 {"rates_per_s",
                  {{"upload", options.upload_rate},
                   {"query", options.query_rate},
                   {"label", options.label_rate}}},
                 {"held_requests_per_s", total / options.seconds},
                 {"requests_total", total},
                 {"requests_5xx_or_unanswered", bad},
                 {"uploads_total", soak.uploads_total()},
                 {"scans_kept", options.keep_scans},
                 {"scans_consistent_at_end", consistent},
                 {"rss_kib_at_warmup", warm},
                 {"rss_kib_at_end", end},
                 {"rss_kib_max_after_warmup", max_after},
                 {"rss_growth_percent", growth},
                 {"requests", soak.stats().ToJson()},
                 {"samples", soak.samples()},
                 {"problems", problems},
                 {"first_4xx", soak.stats().Notes()},
                 {"passed", problems.empty()}};
  if (!options.report_path.empty()) std::ofstream(options.report_path) << report.dump(2) << "\n";
  std::printf(
      "affmap_soak: %lld requests (%.1f/s), %lld 5xx or unanswered; RSS %.1f MiB at "
      "warm-up, %.1f MiB at end (max %.1f), growth %.2f %%; %zu scans consistent\n",
      static_cast<long long>(total), total / options.seconds, static_cast<long long>(bad),
      warm / 1024.0, end / 1024.0, max_after / 1024.0, growth, consistent);
  for (const auto& [kind, entry] : report["requests"].items()) {
    std::printf("  %-18s %s p50 %.2f ms p99 %.2f ms\n", kind.c_str(),
                entry["statuses"].dump().c_str(), entry["p50_ms"].get<double>(),
                entry["p99_ms"].get<double>());
  }
  for (const std::string& note : soak.stats().Notes()) std::printf("4xx: %s\n", note.c_str());
  for (const std::string& problem : problems) std::printf("FAIL: %s\n", problem.c_str());
  std::printf("%s\n", problems.empty() ? "affmap_soak: PASS" : "affmap_soak: FAIL");
  return problems.empty() ? 0 : 1;
}

}  // namespace
}  // namespace affmap::rtest

int main(int argc, char** argv) {
  affmap::rtest::SoakOptions options;
  if (!affmap::rtest::ParseOptions(argc, argv, &options)) {
    std::cerr << "usage: affmap_soak [--seconds S] [--warmup-seconds S] [--sample-seconds S] "
                 "[--upload-rate R] [--query-rate R] [--label-rate R] [--keep-scans N] "
                 "[--max-growth-percent P] [--report FILE]\n";
    return 2;
  }
  return affmap::rtest::RunSoak(options);
}
