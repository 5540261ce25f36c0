// `affmap eval --scenes DIR... --model MODEL`: Table II of a model on labelled scenes.
#include <cstdio>

#include "app/cli/pipeline_setup.h"
#include "learning/metrics.h"
#include "pipeline/affordance_model.h"

namespace affmap::cli {

int RunEval(const Args& args) {
  const char* usage = "affmap eval --scenes DIR... [--model MODEL]";
  auto parsed = ParsedArgs::Parse(args, {"scenes", "model", "config"});
  if (!parsed.ok()) return UsageError("eval", parsed.status().message(), usage);
  const auto scenes = parsed->values("scenes");
  if (scenes.empty()) return UsageError("eval", "--scenes is required", usage);
  auto model_file = parsed->value("model") ? LoadModelFile(*parsed->value("model"))
                                           : EmbeddedDefaultModel();
  if (!model_file.ok()) return Failure("eval", model_file.status());

  auto loaded_config = LoadPipelineConfig(*parsed);
  if (!loaded_config.ok()) return Failure("eval", loaded_config.status());
  const PipelineConfig config = *loaded_config;
  auto extractor = MakeDefaultExtractor(config);
  if (!extractor.ok()) return Failure("eval", extractor.status());
  auto model = AffordanceModel::Create(*model_file, extractor->feature_names());
  if (!model.ok()) return Failure("eval", model.status());
  auto rows = LoadLabelledRows(scenes, *extractor, config);
  if (!rows.ok()) return Failure("eval", rows.status());
  auto probabilities = model->Predict(rows->features);
  if (!probabilities.ok()) return Failure("eval", probabilities.status());
  auto table = ComputeTable2(rows->truth, *probabilities);
  if (!table.ok()) return Failure("eval", table.status());
  std::printf("Table II: %zu segments of %zu scenes\n%s\n", rows->truth.size(),
              rows->scene_names.size(), FormatTable2(*table).c_str());
  return 0;
}

}  // namespace affmap::cli
