// `affmap eval --scenes DIR... --model MODEL`: Table II of a model on labelled scenes, and how
// closely their segments follow the objects.
#include <cstdio>
#include <iostream>

#include "app/cli/pipeline_setup.h"
#include "pipeline/affordance_model.h"
#include "pipeline/model_evaluation.h"

namespace affmap::cli {

int RunEval(const Args& args) {
  const char* usage = "affmap eval --scenes DIR... [--model MODEL] [--config FILE]";
  auto parsed = ParsedArgs::Parse(args, {"scenes", "model", "config"});
  if (!parsed.ok()) return UsageError("eval", parsed.status().message(), usage);
  const auto scenes = parsed->values("scenes");
  if (scenes.empty()) return UsageError("eval", "--scenes is required", usage);
  auto model_file =
      parsed->value("model") ? LoadModelFile(*parsed->value("model")) : EmbeddedDefaultModel();
  if (!model_file.ok()) return Failure("eval", model_file.status());
  auto config = LoadPipelineConfig(*parsed);
  if (!config.ok()) return Failure("eval", config.status());
  WarnPipelineDifferences("eval", *model_file, *config);
  auto folders = FindSceneFolders(std::vector<std::filesystem::path>(scenes.begin(), scenes.end()));
  if (!folders.ok()) return Failure("eval", folders.status());
  auto evaluation = EvaluateModel(*folders, *model_file, *config, std::cerr);
  if (!evaluation.ok()) return Failure("eval", evaluation.status());
  std::printf("Table II: %zu segments of %zu scenes\n%s\n", evaluation->table.segments,
              evaluation->scenes, FormatTable2(evaluation->table).c_str());
  std::printf("%s\n", FormatSegmentationQuality(evaluation->segmentation).c_str());
  return 0;
}

}  // namespace affmap::cli
