// Table II of a model on labelled scene folders: what `affmap eval` prints and what the
// accuracy floor tests hold the default model to.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "learning/metrics.h"
#include "learning/model_file.h"
#include "pipeline/scene_prediction.h"
#include "pipeline/segmentation_quality.h"

namespace affmap {

/// A model's scores on labelled scenes.
struct ModelEvaluation {
  Table2 table;
  size_t scenes = 0;  ///< scene folders that gave rows
  SegmentationQuality segmentation;  ///< how closely the segments follow the objects
};

/// Segments every view of the scene folders, computes the built-in features of config,
/// predicts with the classifier model_file names and scores the segments at 0.5. Progress
/// lines go to progress. An error when the model's feature layout differs from config's.
Result<ModelEvaluation> EvaluateModel(const std::vector<std::filesystem::path>& scene_folders,
                                      const ModelFile& model_file, const PipelineConfig& config,
                                      std::ostream& progress);

}  // namespace affmap
