#include "app/cli/pipeline_setup.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pipeline/pipeline_record.h"

namespace affmap::cli {

Result<PipelineConfig> LoadPipelineConfig(const ParsedArgs& args) {
  auto path = args.value("config");
  if (!path) return PipelineConfig{};
  std::ifstream in(*path);
  if (!in) return Status(ErrorCode::kNotFound, "cannot open " + *path);
  try {
    return PipelineConfigFromJson(nlohmann::json::parse(in));
  } catch (const std::exception& error) {
    return Status(ErrorCode::kInvalidArgument, *path + ": " + error.what());
  }
}

void WarnPipelineDifferences(const char* command, const ModelFile& model,
                             const PipelineConfig& config) {
  const std::vector<std::string> differences = PipelineDifferences(model, config);
  if (differences.empty()) return;
  std::fprintf(stderr,
               "affmap %s: warning: the model was trained under another pipeline configuration, "
               "so its features mean something else here:\n",
               command);
  for (const std::string& line : differences) std::fprintf(stderr, "  %s\n", line.c_str());
}

Result<LabelledRows> LoadLabelledRows(const std::vector<std::string>& roots,
                                      const FeatureExtractor& extractor,
                                      const PipelineConfig& config) {
  std::vector<std::filesystem::path> paths(roots.begin(), roots.end());
  auto folders = FindSceneFolders(paths);
  if (!folders.ok()) return folders.status();
  return BuildLabelledRows(*folders, extractor, config, std::cerr);
}

}  // namespace affmap::cli
