// bench_merge: merging n segments into objects, the incremental way (MultiViewMerger::AddView
// of every view, then Objects()) against the all-pairs way (MergeAllPairs), for n = 100, 1,000,
// 10,000 and 100,000 synthetic segments (merge_inputs.h). Times are wall time in ms.
//
//   bench_merge [--repetitions=R] [--max_all_pairs=N] [Google Benchmark flags]
//
// R (default 5) repetitions of each benchmark below 10,000 segments; larger ones run
// min(R, 3) times for the incremental merge and once for all pairs. All pairs is measured only
// up to N (default 10,000) segments: it is quadratic (about 5e9 pairs at 100,000), so the
// report extrapolates the larger sizes from the measured ones.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "grouping/multiview_merge.h"
#include "merge_inputs.h"

namespace affmap::bench {
namespace {

constexpr int kSizes[] = {100, 1000, 10000, 100000};

/// The layout of n segments, built once (outside any timing).
const MergeScene& SceneOf(int num_segments) {
  static std::map<int, std::unique_ptr<MergeScene>> cache;
  auto& slot = cache[num_segments];
  if (!slot) slot = std::make_unique<MergeScene>(MakeMergeScene(num_segments));
  return *slot;
}

void Describe(benchmark::State& state, const MergeScene& scene, size_t objects) {
  state.counters["segments"] = scene.num_segments;
  state.counters["views"] = static_cast<double>(scene.views.size());
  state.counters["objects"] = static_cast<double>(objects);
  state.counters["boxes"] = scene.num_objects;
  state.counters["floor_side_m"] = scene.floor_side_m;
}

void Incremental(benchmark::State& state) {
  const MergeScene& scene = SceneOf(static_cast<int>(state.range(0)));
  size_t objects = 0;
  int64_t checks = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto views = std::make_unique<std::vector<MergeView>>(scene.views);  // AddView moves them
    auto merger = std::make_unique<MultiViewMerger>();
    state.ResumeTiming();
    for (MergeView& view : *views) {
      if (Status s = merger->AddView(view.view_index, std::move(view.segments)); !s.ok()) {
        return state.SkipWithError(("AddView: " + s.ToString()).c_str());
      }
    }
    const std::vector<MergedObject> merged = merger->Objects();
    benchmark::DoNotOptimize(merged.data());
    objects = merged.size();
    checks = merger->PointPairChecks();
    state.PauseTiming();
    merger.reset();  // freed outside the timing
    views.reset();
    state.ResumeTiming();
  }
  Describe(state, scene, objects);
  state.counters["point_pair_checks"] = static_cast<double>(checks);
}

void AllPairs(benchmark::State& state) {
  const MergeScene& scene = SceneOf(static_cast<int>(state.range(0)));
  size_t objects = 0;
  for (auto _ : state) {
    auto merged = MergeAllPairs(scene.views);
    if (!merged.ok())
      return state.SkipWithError(("MergeAllPairs: " + merged.status().ToString()).c_str());
    benchmark::DoNotOptimize(merged->data());
    objects = merged->size();
  }
  Describe(state, scene, objects);
  const double n = scene.num_segments;
  state.counters["segment_pairs"] = n * (n - 1) / 2;
}

/// The value of --name=value in argv, removed from argv; fallback when absent.
int TakeIntFlag(int* argc, char** argv, std::string_view name, int fallback) {
  const std::string prefix = "--" + std::string(name) + "=";
  int value = fallback;
  int kept = 1;
  for (int i = 1; i < *argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.substr(0, prefix.size()) == prefix) {
      value = std::atoi(argv[i] + prefix.size());
    } else {
      argv[kept++] = argv[i];
    }
  }
  *argc = kept;
  return value;
}

void Register(int repetitions, int max_all_pairs) {
  for (int n : kSizes) {
    const bool large = n >= 10000;
    benchmark::RegisterBenchmark("merge/incremental", Incremental)
        ->Arg(n)
        ->Repetitions(large ? std::min(repetitions, 3) : repetitions)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    if (n > max_all_pairs) continue;
    benchmark::RegisterBenchmark("merge/all_pairs", AllPairs)
        ->Arg(n)
        ->Repetitions(large ? 1 : repetitions)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

}  // namespace
}  // namespace affmap::bench

int main(int argc, char** argv) {
  const int repetitions = std::max(1, affmap::bench::TakeIntFlag(&argc, argv, "repetitions", 5));
  const int max_all_pairs = affmap::bench::TakeIntFlag(&argc, argv, "max_all_pairs", 10000);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  affmap::bench::Register(repetitions, max_all_pairs);
  benchmark::AddCustomContext("max_all_pairs", std::to_string(max_all_pairs));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
