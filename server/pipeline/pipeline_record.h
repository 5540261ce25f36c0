// The record of the pipeline a model was trained under, kept in its model file, so that a model
// used under another configuration (the rules' grouping instead of the learned one, another
// segmentation) says so instead of predicting from features whose meaning has moved.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "learning/model_file.h"
#include "pipeline/view_pipeline.h"

namespace affmap {

/// What decides the feature values: every segmentation setting, whether colour features are on,
/// whether the context plugin sees a scene's views together, and each feature plugin's config as
/// given ({} for its defaults; the colour plugin's only when it runs). A plugin's top-level
/// "threads" is left out: thread counts do not change a result. A plugin key given with its default
/// value still differs from the key left out: only the plugin knows its defaults.
nlohmann::json PipelineRecord(const PipelineConfig& config);

/// One line per setting that differs between a model's record and the running pipeline's,
/// e.g. `features_context.grouping: trained with "rules", this run uses its default`; empty
/// when they agree or when the model file predates the record. A record without
/// context_across_views (older files) counts as trained with false.
std::vector<std::string> PipelineDifferences(const ModelFile& model, const PipelineConfig& running);

/// The same against a running pipeline's record (PipelineRecord), computed once by a caller
/// that compares many models.
std::vector<std::string> PipelineDifferences(const ModelFile& model,
                                             const nlohmann::json& running_record);

}  // namespace affmap
