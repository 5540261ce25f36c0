#include "app/cli/pipeline_setup.h"

#include <iostream>

namespace affmap::cli {

Result<FeatureExtractor> MakeDefaultExtractor(const PipelineConfig& config) {
  FeatureExtractor extractor;
  if (Status status = AddBuiltinFeatures(extractor, config); !status.ok()) return status;
  return extractor;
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
