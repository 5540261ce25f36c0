// A trained model ready to predict: the model file, its classifier plugin instances (one per
// member), and the
// check that the pipeline's features are the ones it was trained on.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/labels.h"
#include "learning/classifier.h"
#include "learning/model_file.h"

namespace affmap {

/// A loaded model; predicts label probabilities for feature rows of its layout.
class AffordanceModel {
 public:
  /// Loads a model against the feature layout a pipeline produces; an error when they differ
  /// or when its classifier is not one this build has.
  /// The classifier is the given plugin, or the built-in one the model names when null.
  static Result<AffordanceModel> Create(ModelFile model, const std::vector<std::string>& feature_names,
                                        const affmap_plugin_descriptor* classifier = nullptr);
  /// Probabilities of the six labels per row: the classifier's (the mean log-odds of the
  /// members, when the file has them), shifted by the model file's log_odds_offsets.
  Result<std::vector<LabelProbabilities>> Predict(const Eigen::MatrixXf& features) const;
  const ModelFile& file() const { return file_; }

 private:
  AffordanceModel(ModelFile file, std::vector<Classifier> classifiers)
      : file_(std::move(file)), classifiers_(std::move(classifiers)) {}
  ModelFile file_;
  std::vector<Classifier> classifiers_;  ///< one, or one per member
};

/// The model compiled into this build (models/default-model.json at build time).
Result<ModelFile> EmbeddedDefaultModel();

}  // namespace affmap
