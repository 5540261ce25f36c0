// `affmap demo [--out DIR] [--seed N]`: the main job on the embedded default. Generates an office
// scene, predicts it with the default model, and prints the liftable and pushable-forward
// candidates and how the prediction scores against the scene's own ground truth.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/pipeline_setup.h"
#include "grouping/candidates.h"
#include "learning/metrics.h"
#include "pipeline/scene_prediction.h"
#include "synth/generator.h"

namespace affmap::cli {
namespace {

void PrintCandidates(const ScenePrediction& prediction, int affordance, size_t limit) {
  std::vector<CandidateInput> items;
  for (const MergedObject& object : prediction.objects) {
    items.push_back({object.id, object.probabilities, object.entropy});
  }
  CandidateOptions options;
  options.limit = limit;
  options.min_probability = 0.5f;
  auto ranked = RankCandidates(items, affordance, options);
  if (!ranked.ok()) return;
  std::printf("\n%s candidates (objects merged over %zu views):\n",
              std::string(kLabelNames[affordance]).c_str(), prediction.views.size());
  std::printf("  %-8s %-11s %-8s %-7s %s\n", "object", "probability", "entropy", "score",
              "members");
  for (const Candidate& c : *ranked) {
    size_t members = 0;
    for (const auto& o : prediction.objects) members += o.id == c.id ? o.members.size() : 0;
    std::printf("  %-8lld %-11.3f %-8.3f %-7.3f %zu segments\n", static_cast<long long>(c.id),
                c.probability, c.entropy, c.score, members);
  }
}

}  // namespace

Result<ModelFile> LoadModelOrDefault(const std::optional<std::string>& path);

int RunDemo(const Args& args) {
  const char* usage = "affmap demo [--out DIR] [--seed N] [--model MODEL]";
  auto parsed = ParsedArgs::Parse(args, {"out", "seed", "model"});
  if (!parsed.ok()) return UsageError("demo", parsed.status().message(), usage);
  const std::filesystem::path out = parsed->value("out").value_or("out/demo");
  auto seed = parsed->integer("seed", 9001);
  if (!seed.ok()) return UsageError("demo", seed.status().message(), usage);

  synth::SynthOptions synth_options;
  synth_options.out_dir = out;
  synth_options.first_seed = synth_options.last_seed = static_cast<uint64_t>(*seed);
  if (Status generated = synth::GenerateScenes(synth_options, std::cerr); !generated.ok()) {
    return Failure("demo", generated);
  }
  char name[32];
  std::snprintf(name, sizeof(name), "scene_%04lld", *seed);
  auto scene = LoadScene(out / name);
  if (!scene.ok()) return Failure("demo", scene.status());
  auto model_file = LoadModelOrDefault(parsed->value("model"));
  if (!model_file.ok()) return Failure("demo", model_file.status());
  ScenePredictionOptions options;
  WarnPipelineDifferences("demo", *model_file, options.pipeline);
  auto extractor = BuiltinFeatureExtractor(options.pipeline);
  if (!extractor.ok()) return Failure("demo", extractor.status());
  auto model = AffordanceModel::Create(*model_file, extractor->feature_names());
  if (!model.ok()) return Failure("demo", model.status());
  auto prediction = PredictScene(*scene, *extractor, *model, options);
  if (!prediction.ok()) return Failure("demo", prediction.status());
  const std::filesystem::path json_path = out / "prediction.json";
  std::ofstream(json_path) << ScenePredictionToJson(*prediction).dump() << "\n";

  std::printf("scene %s: %zu views, %zu objects in the map\n", name, prediction->views.size(),
              prediction->objects.size());
  for (const ViewPrediction& view : prediction->views) {
    double total = 0;
    for (const auto& [stage, ms] : view.timings_ms) total += ms;
    std::printf("  %s: %zu segments in %.0f ms\n", view.file.c_str(), view.segments.size(), total);
  }
  PrintCandidates(*prediction, kLiftable, 5);
  PrintCandidates(*prediction, kPushableForward, 5);
  auto rows = LoadLabelledRows({(out / name).string()}, *extractor, options.pipeline);
  if (rows.ok()) {
    auto probabilities = model->Predict(rows->features);
    if (probabilities.ok()) {
      auto table = ComputeTable2(rows->truth, *probabilities);
      if (table.ok()) {
        std::printf("\nagainst the scene's ground truth (%zu segments):\n%s\n", rows->truth.size(),
                    FormatTable2(*table).c_str());
      }
    }
  }
  std::printf("\nfull prediction: %s\n", json_path.string().c_str());
  return 0;
}

}  // namespace affmap::cli
