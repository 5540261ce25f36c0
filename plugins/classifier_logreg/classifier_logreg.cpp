// The C ABI of the logistic regression classifier: the shared classifier ABI over this
// plugin's options, training, prediction and model JSON.
#include "classifier_logreg.h"

#include "classifier_abi.h"
#include "logreg_model.h"
#include "logreg_options.h"

namespace {

/// What classifier::ClassifierAbi needs of the logistic regression.
struct LogregBackend {
  static constexpr const char* kName = "classifier_logreg";
  static constexpr const char* kVersion = "1.0.0";
  using Options = affmap::logreg::FitOptions;
  using Model = affmap::logreg::Model;

  static bool ParseOptions(const nlohmann::json& object, const Options& base, Options* out,
                           std::string* error) {
    return affmap::logreg::ParseFitOptions(object, base, out, error);
  }
  static Model Train(const affmap::classifier::RowMajorFloats& features,
                     const affmap::classifier::RowMajorTargets& targets, const Options& options) {
    return affmap::logreg::TrainModel(features.cast<double>(), targets.cast<double>(), options);
  }
  static Eigen::MatrixXf Predict(const Model& model,
                                 const affmap::classifier::RowMajorFloats& features) {
    return affmap::logreg::PredictProbabilities(model, features.cast<double>()).cast<float>();
  }
  static nlohmann::json ToJson(const Model& model) { return affmap::logreg::ModelToJson(model); }
  static bool FromJson(const nlohmann::json& parameters, Model* model, std::string* error) {
    return affmap::logreg::ModelFromJson(parameters, model, error);
  }
  static bool CheckShape(const Options&, size_t, size_t, std::string*) { return true; }
  static size_t NumFeatures(const Model& model) { return model.num_features(); }
  static size_t NumLabels(const Model& model) { return model.labels.size(); }
};

}  // namespace

extern "C" const affmap_plugin_descriptor* classifier_logreg_descriptor(void) {
  return affmap::classifier::ClassifierAbi<LogregBackend>::Descriptor();
}
