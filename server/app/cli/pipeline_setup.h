// What several commands share: the pipeline's configuration and labelled rows of scenes.
#pragma once

#include <filesystem>
#include <vector>

#include "app/cli/arg_parser.h"
#include "learning/model_file.h"
#include "pipeline/labelled_rows.h"

namespace affmap::cli {

/// The pipeline configuration of --config FILE (JSON), or the defaults when absent.
Result<PipelineConfig> LoadPipelineConfig(const ParsedArgs& args);

/// Warns on stderr, one line per setting, when the model was trained under another pipeline
/// configuration than config (its features then mean something else).
void WarnPipelineDifferences(const char* command, const ModelFile& model,
                             const PipelineConfig& config);

/// Labelled rows of every scene under the given roots (scene folders or folders of them).
Result<LabelledRows> LoadLabelledRows(const std::vector<std::string>& roots,
                                      const FeatureExtractor& extractor,
                                      const PipelineConfig& config);

}  // namespace affmap::cli
