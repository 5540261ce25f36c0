// bench_frame: one 640 x 480 frame end to end, in one run, for affmap (decode, segment + to base
// frame, features, classify, whole frame) and for the PCL region-growing tutorial pipeline (NaN
// removal, normals, region growing, whole frame), on office1.pcd and a synthetic view.
// Each benchmark is repeated 5 times and reports its mean, median, stddev and cv, in ms of wall
// time. bench/frame/report.sh turns the medians into a table.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "cloud_io/cloud_decode.h"
#include "core/allocator_tuning.h"
#include "frame_inputs.h"
#include "pcl_baseline.h"
#include "pipeline/affordance_model.h"
#include "pipeline/view_pipeline.h"

namespace affmap::bench {
namespace {

/// One frame carried through every affmap stage once, so that each stage can be measured alone.
struct Prepared {
  const FrameInput* input = nullptr;
  Cloud cloud;
  PipelineConfig config;
  FeatureExtractor extractor;
  SegmentedView view;
  Eigen::MatrixXf features;
  std::optional<AffordanceModel> model;
  std::string pipeline_error;  ///< why segment or features failed; view and features unset
  std::string no_model;        ///< why classify is not measured; empty when model is set
};

/// Prepared, or the reason there is none.
struct PreparedOrError {
  std::unique_ptr<Prepared> prepared;
  std::string error;
};

PreparedOrError Prepare(InputId id) {
  const Result<FrameInput>& input = GetInput(id);
  if (!input.ok()) return {nullptr, input.status().ToString()};
  auto p = std::make_unique<Prepared>();
  p->input = &input.value();
  auto cloud = DecodeCloud(p->input->bytes);
  if (!cloud.ok()) return {nullptr, "decode: " + cloud.status().ToString()};
  p->cloud = std::move(cloud).value();
  auto extractor = BuiltinFeatureExtractor(p->config);
  if (!extractor.ok()) {
    p->pipeline_error = "features: " + extractor.status().ToString();
    return {std::move(p), ""};
  }
  p->extractor = std::move(extractor).value();
  auto view = SegmentView(p->cloud, p->input->T_base_sensor, p->input->profile, p->config);
  if (!view.ok()) {
    p->pipeline_error = "segment: " + view.status().ToString();
    return {std::move(p), ""};
  }
  p->view = std::move(view).value();
  auto features = ComputeFeatures(p->view, p->cloud, p->extractor);
  if (!features.ok()) {
    p->pipeline_error = "features: " + features.status().ToString();
    return {std::move(p), ""};
  }
  p->features = std::move(features).value();
  auto file = EmbeddedDefaultModel();
  if (!file.ok()) {
    p->no_model = "classify skipped: " + file.status().ToString();
    if (file.status().code() == ErrorCode::kNotFound) {
      p->no_model +=
          " (models/default-model.json was absent at build time; nothing is trained here)";
    }
    return {std::move(p), ""};
  }
  auto model = AffordanceModel::Create(std::move(file).value(), p->extractor.feature_names());
  if (!model.ok()) {
    p->no_model = "classify skipped: embedded model refused: " + model.status().ToString();
    return {std::move(p), ""};
  }
  p->model.emplace(std::move(model).value());
  return {std::move(p), ""};
}

/// The prepared frame, built on first use (outside any timed loop); nullptr after SkipWithError.
/// With need_pipeline, also fails when the affmap stages could not be prepared.
const Prepared* GetPrepared(benchmark::State& state, InputId id, bool need_pipeline = false) {
  static std::map<InputId, PreparedOrError> cache;
  auto it = cache.find(id);
  if (it == cache.end()) it = cache.emplace(id, Prepare(id)).first;
  const Prepared* p = it->second.prepared.get();
  const std::string& error =
      p == nullptr ? it->second.error : (need_pipeline ? p->pipeline_error : std::string());
  if (!error.empty()) {
    state.SkipWithError((std::string(InputName(id)) + ": " + error).c_str());
    return nullptr;
  }
  return p;
}

void Fail(benchmark::State& state, const char* stage, const Status& status) {
  state.SkipWithError((std::string(stage) + ": " + status.ToString()).c_str());
}

void AffmapDecode(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id);
  if (p == nullptr) return;
  for (auto _ : state) {
    auto cloud = DecodeCloud(p->input->bytes);
    if (!cloud.ok()) return Fail(state, "decode", cloud.status());
    benchmark::DoNotOptimize(cloud->points.data());
  }
}

void AffmapSegment(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id);
  if (p == nullptr) return;
  int segments = 0;
  for (auto _ : state) {
    auto view = SegmentView(p->cloud, p->input->T_base_sensor, p->input->profile, p->config);
    if (!view.ok()) return Fail(state, "segment", view.status());
    segments = view->segmentation.num_segments();
    benchmark::DoNotOptimize(view->points_base.data());
  }
  state.counters["segments"] = segments;
}

void AffmapFeatures(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id, true);
  if (p == nullptr) return;
  for (auto _ : state) {
    auto features = ComputeFeatures(p->view, p->cloud, p->extractor);
    if (!features.ok()) return Fail(state, "features", features.status());
    benchmark::DoNotOptimize(features->data());
  }
}

void AffmapClassify(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id, true);
  if (p == nullptr) return;
  if (!p->model) return state.SkipWithError(p->no_model.c_str());
  for (auto _ : state) {
    auto probabilities = p->model->Predict(p->features);
    if (!probabilities.ok()) return Fail(state, "classify", probabilities.status());
    benchmark::DoNotOptimize(probabilities->data());
  }
}

/// Bytes in memory to features, and to probabilities when the build has a model.
void AffmapFrame(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id);
  if (p == nullptr) return;
  if (!p->model) state.SetLabel("without classify: no embedded model");
  for (auto _ : state) {
    auto cloud = DecodeCloud(p->input->bytes);
    if (!cloud.ok()) return Fail(state, "decode", cloud.status());
    auto view = SegmentView(*cloud, p->input->T_base_sensor, p->input->profile, p->config);
    if (!view.ok()) return Fail(state, "segment", view.status());
    auto features = ComputeFeatures(*view, *cloud, p->extractor);
    if (!features.ok()) return Fail(state, "features", features.status());
    if (p->model) {
      auto probabilities = p->model->Predict(*features);
      if (!probabilities.ok()) return Fail(state, "classify", probabilities.status());
      benchmark::DoNotOptimize(probabilities->data());
    }
    benchmark::DoNotOptimize(features->data());
  }
}

void BaselineNanRemoval(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id);
  if (p == nullptr) return;
  PclBaseline baseline(p->cloud);
  size_t finite = 0;
  for (auto _ : state) finite = baseline.RemoveNaN();
  state.counters["finite_points"] = static_cast<double>(finite);
}

void BaselineNormals(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id);
  if (p == nullptr) return;
  PclBaseline baseline(p->cloud);
  baseline.RemoveNaN();
  for (auto _ : state) baseline.EstimateNormals();
}

void BaselineRegionGrowing(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id);
  if (p == nullptr) return;
  PclBaseline baseline(p->cloud);
  baseline.RemoveNaN();
  baseline.EstimateNormals();
  size_t segments = 0;
  for (auto _ : state) segments = baseline.GrowRegions();
  state.counters["segments"] = static_cast<double>(segments);
}

/// The decoded cloud (as pcl::io::loadPCDFile would give it) to clusters.
void BaselineFrame(benchmark::State& state, InputId id) {
  const Prepared* p = GetPrepared(state, id);
  if (p == nullptr) return;
  PclBaseline baseline(p->cloud);
  size_t segments = 0;
  for (auto _ : state) segments = baseline.RunFrame();
  state.counters["segments"] = static_cast<double>(segments);
}

using BenchFn = void (*)(benchmark::State&, InputId);

/// Benchmark names below "<input>/"; report.sh reads them.
constexpr std::pair<const char*, BenchFn> kBenchmarks[] = {
    {"affmap/decode", AffmapDecode},       {"affmap/segment", AffmapSegment},
    {"affmap/features", AffmapFeatures},   {"affmap/classify", AffmapClassify},
    {"affmap/frame", AffmapFrame},         {"baseline/nan_removal", BaselineNanRemoval},
    {"baseline/normals", BaselineNormals}, {"baseline/region_growing", BaselineRegionGrowing},
    {"baseline/frame", BaselineFrame},
};

void RegisterAll() {
  for (InputId id : {InputId::kOffice1, InputId::kSynthetic}) {
    for (const auto& [name, fn] : kBenchmarks) {
      const std::string full = std::string(InputName(id)) + "/" + name;
      benchmark::RegisterBenchmark(full.c_str(), fn, id)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true)
          ->Unit(benchmark::kMillisecond)
          ->MeasureProcessCPUTime()
          ->UseRealTime();
    }
  }
}

}  // namespace
}  // namespace affmap::bench

int main(int argc, char** argv) {
  affmap::TuneAllocatorForFrames();  // as affmap and affmapd do; the baseline runs with it too
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  affmap::bench::RegisterAll();
  benchmark::AddCustomContext(
      "baseline_threads",
      std::to_string(affmap::bench::kNormalThreads) +
          " OpenMP threads in NormalEstimationOMP; affmap: 2 threads in normals, "
          "pixel assignment, base transform, feature plugins and object evidence");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
