#include "app/cli/pipeline_setup.h"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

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

Result<LabelledRows> LoadLabelledRows(const std::vector<std::string>& roots,
                                      const FeatureExtractor& extractor,
                                      const PipelineConfig& config) {
  std::vector<std::filesystem::path> paths(roots.begin(), roots.end());
  auto folders = FindSceneFolders(paths);
  if (!folders.ok()) return folders.status();
  return BuildLabelledRows(*folders, extractor, config, std::cerr);
}

}  // namespace affmap::cli
