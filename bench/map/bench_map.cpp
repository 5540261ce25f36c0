// bench_map: inserting one 640 x 480 scan into an occupancy map at 0.05 m with a 5 m range:
// OccupancyMap::InsertScan against plain OcTree::insertPointCloud, with discretize off and on.
// Inputs: office1.pcd (skipped when absent) and a synthetic room view (back wall beyond range).
// Cases: "fresh" inserts into an empty map (each iteration starts over, outside the timing);
// "again" inserts the same scan into a map that already holds it (the steady state of a
// sensor that keeps looking at the same room). Each benchmark runs 5 times; compare medians.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cloud_io/cloud_decode.h"
#include "map/occupancy_map.h"

namespace affmap::bench {
namespace {

constexpr double kResolution = 0.05;
constexpr double kRange = 5.0;

/// A 640 x 480 pinhole view (fx = fy = 525) of a room: floor, ceiling, side walls, a back wall
/// at 6 m and a ball; every 37th pixel has no return.
std::vector<Eigen::Vector3f> SyntheticView() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> points;
  points.reserve(640 * 480);
  const Eigen::Vector3f ball(0.3f, 0.4f, 2.5f);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if ((v * 640 + u) % 37 == 0) {
        points.emplace_back(nan, nan, nan);
        continue;
      }
      const Eigen::Vector3f d((u - 319.5f) / 525.f, (v - 239.5f) / 525.f, 1.f);
      float t = 6.0f;
      if (d.y() > 0) t = std::min(t, 1.2f / d.y());
      if (d.y() < 0) t = std::min(t, -1.5f / d.y());
      if (d.x() > 0) t = std::min(t, 2.5f / d.x());
      if (d.x() < 0) t = std::min(t, -2.0f / d.x());
      const float a = d.squaredNorm(), b = -2 * d.dot(ball), c = ball.squaredNorm() - 0.25f;
      const float disc = b * b - 4 * a * c;
      if (disc >= 0) t = std::min(t, (-b - std::sqrt(disc)) / (2 * a));
      points.push_back(d * t);
    }
  }
  return points;
}

/// One scan: its points for affmap and its finite points as an OctoMap cloud.
struct Scan {
  std::vector<Eigen::Vector3f> points;
  octomap::Pointcloud cloud;
  std::string error;  ///< why there is no scan
};

Scan MakeScan(std::vector<Eigen::Vector3f> points) {
  Scan scan;
  scan.points = std::move(points);
  for (const Eigen::Vector3f& p : scan.points) {
    if (IsFinitePoint(p)) scan.cloud.push_back(p.x(), p.y(), p.z());
  }
  return scan;
}

const Scan& Office1() {
  static const Scan scan = [] {
    const std::filesystem::path path =
        std::filesystem::path(AFFMAP_BENCH_DATA_DIR) / "real/office1.pcd";
    auto cloud = ReadCloudFile(path);
    if (!cloud.ok()) {
      Scan missing;
      missing.error = path.string() + ": " + cloud.status().ToString();
      return missing;
    }
    return MakeScan(std::move(cloud->points));
  }();
  return scan;
}

const Scan& Synthetic() {
  static const Scan scan = MakeScan(SyntheticView());
  return scan;
}

OccupancyMapConfig Config() {
  OccupancyMapConfig config;
  config.resolution_m = kResolution;
  config.max_range_m = kRange;
  return config;
}

void Count(benchmark::State& state, const Scan& scan) {
  state.counters["points"] = static_cast<double>(scan.cloud.size());
  state.counters["points_per_s"] = benchmark::Counter(
      static_cast<double>(scan.cloud.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void InsertScanFresh(benchmark::State& state, const Scan& (*input)()) {
  const Scan& scan = input();
  if (!scan.error.empty()) return state.SkipWithError(scan.error.c_str());
  for (auto _ : state) {
    state.PauseTiming();
    std::unique_ptr<OccupancyMap> map = std::move(OccupancyMap::Create(Config())).value();
    state.ResumeTiming();
    auto used = map->InsertScan(scan.points, Eigen::Vector3f::Zero());
    if (!used.ok()) return state.SkipWithError(used.status().ToString().c_str());
    state.PauseTiming();
    map.reset();  // the tree is freed outside the timing
    state.ResumeTiming();
  }
  Count(state, scan);
}

void InsertScanAgain(benchmark::State& state, const Scan& (*input)()) {
  const Scan& scan = input();
  if (!scan.error.empty()) return state.SkipWithError(scan.error.c_str());
  auto map = std::move(OccupancyMap::Create(Config())).value();
  (void)map->InsertScan(scan.points, Eigen::Vector3f::Zero());
  for (auto _ : state) {
    auto used = map->InsertScan(scan.points, Eigen::Vector3f::Zero());
    if (!used.ok()) return state.SkipWithError(used.status().ToString().c_str());
  }
  state.counters["leaves"] = static_cast<double>(map->NumLeaves());
  Count(state, scan);
}

void OctomapFresh(benchmark::State& state, const Scan& (*input)(), bool discretize) {
  const Scan& scan = input();
  if (!scan.error.empty()) return state.SkipWithError(scan.error.c_str());
  for (auto _ : state) {
    state.PauseTiming();
    auto tree = std::make_unique<octomap::OcTree>(kResolution);
    state.ResumeTiming();
    tree->insertPointCloud(scan.cloud, octomap::point3d(0, 0, 0), kRange, false, discretize);
    state.PauseTiming();
    tree.reset();
    state.ResumeTiming();
  }
  Count(state, scan);
}

void OctomapAgain(benchmark::State& state, const Scan& (*input)(), bool discretize) {
  const Scan& scan = input();
  if (!scan.error.empty()) return state.SkipWithError(scan.error.c_str());
  octomap::OcTree tree(kResolution);
  tree.insertPointCloud(scan.cloud, octomap::point3d(0, 0, 0), kRange, false, discretize);
  for (auto _ : state) {
    tree.insertPointCloud(scan.cloud, octomap::point3d(0, 0, 0), kRange, false, discretize);
  }
  state.counters["leaves"] = static_cast<double>(tree.getNumLeafNodes());
  Count(state, scan);
}

void Register() {
  const std::pair<const char*, const Scan& (*)()> inputs[] = {{"office1", &Office1},
                                                              {"synthetic", &Synthetic}};
  for (const auto& [name, input] : inputs) {
    const std::string prefix = std::string(name) + "/";
    auto setup = [](benchmark::internal::Benchmark* b) {
      b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
    };
    setup(benchmark::RegisterBenchmark((prefix + "fresh/InsertScan").c_str(), InsertScanFresh,
                                       input));
    setup(benchmark::RegisterBenchmark((prefix + "fresh/octomap_plain").c_str(), OctomapFresh,
                                       input, false));
    setup(benchmark::RegisterBenchmark((prefix + "fresh/octomap_discretized").c_str(), OctomapFresh,
                                       input, true));
    setup(benchmark::RegisterBenchmark((prefix + "again/InsertScan").c_str(), InsertScanAgain,
                                       input));
    setup(benchmark::RegisterBenchmark((prefix + "again/octomap_plain").c_str(), OctomapAgain,
                                       input, false));
    setup(benchmark::RegisterBenchmark((prefix + "again/octomap_discretized").c_str(), OctomapAgain,
                                       input, true));
  }
}

}  // namespace
}  // namespace affmap::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  affmap::bench::Register();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
