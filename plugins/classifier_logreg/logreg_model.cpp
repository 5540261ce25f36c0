#include "logreg_model.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace affmap::logreg {
namespace {

using nlohmann::json;

constexpr const char* kModelKind = "logistic_regression";
constexpr int kParametersVersion = 1;

json VectorToJson(const Eigen::VectorXd& vector) {
  return json(std::vector<double>(vector.data(), vector.data() + vector.size()));
}

/// Reads an array of expected_size finite numbers.
bool VectorFromJson(const json& value, size_t expected_size, const std::string& key,
                    Eigen::VectorXd* out, std::string* error) {
  if (!value.is_array() || value.size() != expected_size) {
    *error = key + " must be an array of " + std::to_string(expected_size) + " numbers";
    return false;
  }
  out->resize(static_cast<Eigen::Index>(expected_size));
  for (size_t i = 0; i < expected_size; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
      *error = key + "[" + std::to_string(i) + "] must be a finite number";
      return false;
    }
    (*out)(static_cast<Eigen::Index>(i)) = value[i].get<double>();
  }
  return true;
}

json LabelToJson(const LabelModel& label) {
  return {{"intercept", label.fit.intercept},
          {"weights", VectorToJson(label.fit.weights)},
          {"iterations", label.fit.iterations},
          {"converged", label.fit.converged},
          {"positives", label.positives}};
}

bool LabelFromJson(const json& value, size_t cols, const std::string& key, LabelModel* label,
                   std::string* error) {
  if (!value.is_object() || !value.contains("intercept") || !value["intercept"].is_number() ||
      !std::isfinite(value["intercept"].get<double>())) {
    *error = key + ".intercept must be a finite number";
    return false;
  }
  label->fit.intercept = value["intercept"].get<double>();
  label->fit.iterations = value.value("iterations", 0);
  label->fit.converged = value.value("converged", true);
  label->positives = value.value("positives", size_t{0});
  return VectorFromJson(value.value("weights", json()), cols, key + ".weights", &label->fit.weights,
                        error);
}

bool StandardizerFromJson(const json& value, Standardizer* standardizer, std::string* error) {
  if (!value.is_object() || !value.contains("mean") || !value["mean"].is_array()) {
    *error = "standardization.mean must be an array";
    return false;
  }
  const size_t cols = value["mean"].size();
  if (!VectorFromJson(value["mean"], cols, "standardization.mean", &standardizer->mean, error) ||
      !VectorFromJson(value.value("std", json()), cols, "standardization.std", &standardizer->std,
                      error)) {
    return false;
  }
  if ((standardizer->std.array() <= 0).any()) {
    *error = "standardization.std must be positive";
    return false;
  }
  return true;
}

}  // namespace

Model TrainModel(const Eigen::MatrixXd& features, const Eigen::MatrixXd& targets,
                 const FitOptions& options) {
  Model model;
  model.options = options;
  model.training_rows = static_cast<size_t>(features.rows());
  model.standardizer = Standardizer::Fit(features);
  const Eigen::MatrixXd standardized = model.standardizer.Apply(features);
  for (Eigen::Index label = 0; label < targets.cols(); ++label) {
    LabelModel label_model;
    label_model.fit = FitBinaryLogistic(standardized, targets.col(label), options);
    label_model.positives = static_cast<size_t>(targets.col(label).sum());
    model.labels.push_back(label_model);
  }
  return model;
}

Eigen::MatrixXd PredictProbabilities(const Model& model, const Eigen::MatrixXd& features) {
  const Eigen::MatrixXd standardized = model.standardizer.Apply(features);
  Eigen::MatrixXd probabilities(features.rows(), static_cast<Eigen::Index>(model.labels.size()));
  for (size_t label = 0; label < model.labels.size(); ++label) {
    const BinaryFit& fit = model.labels[label].fit;
    const Eigen::VectorXd eta = (standardized * fit.weights).array() + fit.intercept;
    probabilities.col(static_cast<Eigen::Index>(label)) =
        eta.unaryExpr([](double value) { return Sigmoid(value); });
  }
  return probabilities;
}

nlohmann::json ModelToJson(const Model& model) {
  json labels = json::array();
  for (const auto& label : model.labels) labels.push_back(LabelToJson(label));
  return {{"model", kModelKind},
          {"parameters_version", kParametersVersion},
          {"num_features", model.num_features()},
          {"training_rows", model.training_rows},
          {"options", FitOptionsToJson(model.options)},
          {"standardization",
           {{"mean", VectorToJson(model.standardizer.mean)},
            {"std", VectorToJson(model.standardizer.std)}}},
          {"labels", labels}};
}

bool ModelFromJson(const nlohmann::json& parameters, Model* model, std::string* error) {
  if (!parameters.is_object() || parameters.value("model", std::string()) != kModelKind) {
    *error = std::string("parameters.model must be \"") + kModelKind + "\"";
    return false;
  }
  if (parameters.value("parameters_version", 0) != kParametersVersion) {
    *error = "parameters.parameters_version must be " + std::to_string(kParametersVersion);
    return false;
  }
  Model loaded;
  if (!StandardizerFromJson(parameters.value("standardization", nlohmann::json()),
                            &loaded.standardizer, error)) {
    return false;
  }
  const nlohmann::json labels = parameters.value("labels", nlohmann::json());
  if (!labels.is_array() || labels.empty()) {
    *error = "parameters.labels must be a non-empty array";
    return false;
  }
  for (size_t i = 0; i < labels.size(); ++i) {
    LabelModel label;
    const std::string key = "labels[" + std::to_string(i) + "]";
    if (!LabelFromJson(labels[i], loaded.num_features(), key, &label, error)) return false;
    loaded.labels.push_back(label);
  }
  loaded.training_rows = parameters.value("training_rows", size_t{0});
  if (parameters.contains("options")) {
    if (!ParseFitOptions(parameters["options"], FitOptions{}, &loaded.options, error)) return false;
  }
  *model = std::move(loaded);
  return true;
}

}  // namespace affmap::logreg
