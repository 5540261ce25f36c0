// bench_scale: the cost of one frame against the points in it. One synthetic office view is
// rendered at 320 x 240, 640 x 480, 1280 x 480 and 1280 x 960 (scale_inputs.h); for each,
// affmap's whole frame (decode, segment + to base frame, features, classify: bench_frame's
// "affmap/frame") and the PCL tutorial pipeline (bench_frame's "baseline/frame") are timed.
//
//   bench_scale [--repetitions=R] [--max_baseline_width=W] [Google Benchmark flags]
//
// R (default 5) repetitions, at most 3 for the baseline above VGA; the baseline is measured
// only for widths <= W (default 1280). Wall time in ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "cloud_io/cloud_decode.h"
#include "pcl_baseline.h"
#include "pipeline/affordance_model.h"
#include "pipeline/view_pipeline.h"
#include "scale_inputs.h"

namespace affmap::bench {
namespace {

/// The affmap pipeline as the server sets it up: built-in features and the embedded model.
struct Pipeline {
  PipelineConfig config;
  FeatureExtractor extractor;
  std::optional<AffordanceModel> model;
  std::string error;  ///< why there is no pipeline
};

const Pipeline& GetPipeline() {
  static const std::unique_ptr<Pipeline> pipeline = [] {
    auto p = std::make_unique<Pipeline>();
    auto extractor = BuiltinFeatureExtractor(p->config);
    if (!extractor.ok()) {
      p->error = "features: " + extractor.status().ToString();
      return p;
    }
    p->extractor = std::move(extractor).value();
    auto file = EmbeddedDefaultModel();
    if (!file.ok()) {
      p->error = "no embedded model: " + file.status().ToString();
      return p;
    }
    auto model = AffordanceModel::Create(std::move(file).value(), p->extractor.feature_names());
    if (!model.ok()) {
      p->error = "embedded model refused: " + model.status().ToString();
      return p;
    }
    p->model.emplace(std::move(model).value());
    return p;
  }();
  return *pipeline;
}

/// The frame of this size, or nullptr after SkipWithError.
const ScaleFrame* FrameOrSkip(benchmark::State& state, const FrameSize& size) {
  const Result<ScaleFrame>& frame = GetScaleFrame(size);
  if (!frame.ok()) {
    state.SkipWithError((std::string(size.name) + ": " + frame.status().ToString()).c_str());
    return nullptr;
  }
  return &frame.value();
}

void Count(benchmark::State& state, const ScaleFrame& frame, double segments) {
  state.counters["width"] = frame.width;
  state.counters["height"] = frame.height;
  state.counters["points"] = static_cast<double>(frame.width) * frame.height;
  state.counters["finite_points"] = static_cast<double>(frame.finite_points);
  state.counters["segments"] = segments;
}

void AffmapFrame(benchmark::State& state, const FrameSize* size) {
  const ScaleFrame* frame = FrameOrSkip(state, *size);
  if (frame == nullptr) return;
  const Pipeline& p = GetPipeline();
  if (!p.error.empty()) return state.SkipWithError(p.error.c_str());
  int segments = 0;
  for (auto _ : state) {
    auto cloud = DecodeCloud(frame->bytes);
    if (!cloud.ok()) return state.SkipWithError(("decode: " + cloud.status().ToString()).c_str());
    auto view = SegmentView(*cloud, frame->T_base_sensor, frame->profile, p.config);
    if (!view.ok()) return state.SkipWithError(("segment: " + view.status().ToString()).c_str());
    auto features = ComputeFeatures(*view, *cloud, p.extractor);
    if (!features.ok()) {
      return state.SkipWithError(("features: " + features.status().ToString()).c_str());
    }
    auto probabilities = p.model->Predict(*features);
    if (!probabilities.ok()) {
      return state.SkipWithError(("classify: " + probabilities.status().ToString()).c_str());
    }
    benchmark::DoNotOptimize(probabilities->data());
    segments = view->segmentation.num_segments();
  }
  Count(state, *frame, segments);
}

void BaselineFrame(benchmark::State& state, const FrameSize* size) {
  const ScaleFrame* frame = FrameOrSkip(state, *size);
  if (frame == nullptr) return;
  auto cloud = DecodeCloud(frame->bytes);
  if (!cloud.ok()) return state.SkipWithError(("decode: " + cloud.status().ToString()).c_str());
  PclBaseline baseline(*cloud);
  size_t segments = 0;
  for (auto _ : state) segments = baseline.RunFrame();
  Count(state, *frame, static_cast<double>(segments));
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

void Register(int repetitions, int max_baseline_width) {
  for (const FrameSize& size : kFrameSizes) {
    const std::string prefix = std::string(size.name) + "/";
    benchmark::RegisterBenchmark((prefix + "affmap/frame").c_str(), AffmapFrame, &size)
        ->Repetitions(repetitions)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    if (size.width > max_baseline_width) continue;
    benchmark::RegisterBenchmark((prefix + "baseline/frame").c_str(), BaselineFrame, &size)
        ->Repetitions(size.width > 640 ? std::min(repetitions, 3) : repetitions)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

}  // namespace
}  // namespace affmap::bench

int main(int argc, char** argv) {
  const int repetitions = std::max(1, affmap::bench::TakeIntFlag(&argc, argv, "repetitions", 5));
  const int max_width = affmap::bench::TakeIntFlag(&argc, argv, "max_baseline_width", 1280);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  affmap::bench::Register(repetitions, max_width);
  benchmark::AddCustomContext("baseline_threads",
                              std::to_string(affmap::bench::kNormalThreads) +
                                  " OpenMP threads in NormalEstimationOMP; affmap: 1 thread");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
