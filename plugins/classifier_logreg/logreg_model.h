// A trained multi-label model: the standardisation and one logistic regression per label.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "binary_logistic.h"
#include "logreg_options.h"
#include "standardizer.h"

namespace affmap::logreg {

/// One label's fit and its training counts.
struct LabelModel {
  BinaryFit fit;
  size_t positives = 0;  ///< training rows with target 1
};

/// Everything predict needs, plus how it was trained.
struct Model {
  Standardizer standardizer;
  std::vector<LabelModel> labels;
  FitOptions options;
  size_t training_rows = 0;

  size_t num_features() const { return static_cast<size_t>(standardizer.mean.size()); }
};

/// Fits every label on rows x cols features and rows x num_labels 0/1 targets (rows > 0).
Model TrainModel(const Eigen::MatrixXd& features, const Eigen::MatrixXd& targets,
                 const FitOptions& options);
/// rows x num_labels probabilities for rows x num_features() features.
Eigen::MatrixXd PredictProbabilities(const Model& model, const Eigen::MatrixXd& features);

/// The "parameters" object: standardisation means and stds, per label intercept and weights.
nlohmann::json ModelToJson(const Model& model);
/// Reads ModelToJson's output; false with a message naming the offending key.
bool ModelFromJson(const nlohmann::json& parameters, Model* model, std::string* error);

}  // namespace affmap::logreg
