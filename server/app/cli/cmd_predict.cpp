// `affmap predict --scene DIR [--model MODEL] --out FILE`: segments, probabilities, entropy,
// objects merged across views and the Algorithm 1 tree of an (unlabelled) scene folder.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/cli/pipeline_setup.h"
#include "pipeline/scene_prediction.h"

namespace affmap::cli {

/// Loads --model, or the embedded default model when absent.
Result<ModelFile> LoadModelOrDefault(const std::optional<std::string>& path) {
  return path ? LoadModelFile(*path) : EmbeddedDefaultModel();
}

int RunPredict(const Args& args) {
  const char* usage =
      "affmap predict --scene DIR [--model MODEL] --out FILE [--entropy paper|bernoulli] "
      "[--config FILE]";
  auto parsed = ParsedArgs::Parse(args, {"scene", "model", "out", "entropy", "config"});
  if (!parsed.ok()) return UsageError("predict", parsed.status().message(), usage);
  const auto scene_dir = parsed->value("scene");
  const auto out = parsed->value("out");
  if (!scene_dir || !out) return UsageError("predict", "--scene and --out are required", usage);
  ScenePredictionOptions options;
  if (auto form = parsed->value("entropy")) {
    auto parsed_form = ParseEntropyForm(*form);
    if (!parsed_form.ok()) return UsageError("predict", parsed_form.status().message(), usage);
    options.entropy_form = options.merge.entropy_form = options.tree.entropy_form = *parsed_form;
  }
  auto scene = LoadScene(*scene_dir);
  if (!scene.ok()) return Failure("predict", scene.status());
  auto model_file = LoadModelOrDefault(parsed->value("model"));
  if (!model_file.ok()) return Failure("predict", model_file.status());
  auto config = LoadPipelineConfig(*parsed);
  if (!config.ok()) return Failure("predict", config.status());
  options.pipeline = *config;
  WarnPipelineDifferences("predict", *model_file, options.pipeline);
  auto extractor = BuiltinFeatureExtractor(options.pipeline);
  if (!extractor.ok()) return Failure("predict", extractor.status());
  auto model = AffordanceModel::Create(*model_file, extractor->feature_names());
  if (!model.ok()) return Failure("predict", model.status());
  auto prediction = PredictScene(*scene, *extractor, *model, options);
  if (!prediction.ok()) return Failure("predict", prediction.status());
  std::ofstream file(*out);
  file << ScenePredictionToJson(*prediction).dump() << "\n";
  if (!file) return Failure("predict", Status(ErrorCode::kIo, "cannot write " + *out));
  for (const ViewPrediction& view : prediction->views) {
    std::fprintf(stderr, "%s: %zu segments\n", view.file.c_str(), view.segments.size());
  }
  std::fprintf(stderr, "%zu objects; written to %s\n", prediction->objects.size(), out->c_str());
  return 0;
}

}  // namespace affmap::cli
