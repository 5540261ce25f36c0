#include "pipeline/model_evaluation.h"

#include "pipeline/affordance_model.h"
#include "pipeline/labelled_rows.h"

namespace affmap {

Result<ModelEvaluation> EvaluateModel(const std::vector<std::filesystem::path>& scene_folders,
                                      const ModelFile& model_file, const PipelineConfig& config,
                                      std::ostream& progress) {
  auto extractor = BuiltinFeatureExtractor(config);
  if (!extractor.ok()) return extractor.status();
  auto model = AffordanceModel::Create(model_file, extractor->feature_names());
  if (!model.ok()) return model.status();
  auto rows = BuildLabelledRows(scene_folders, *extractor, config, progress);
  if (!rows.ok()) return rows.status();
  auto probabilities = model->Predict(rows->features);
  if (!probabilities.ok()) return probabilities.status();
  auto table = ComputeTable2(rows->truth, *probabilities);
  if (!table.ok()) return table.status();
  return ModelEvaluation{*table, rows->scene_names.size(), rows->segmentation};
}

}  // namespace affmap
