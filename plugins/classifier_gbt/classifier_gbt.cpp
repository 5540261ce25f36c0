// The C ABI of the gradient-boosted trees classifier: the shared classifier ABI over this
// plugin's options, training, prediction and model JSON.
#include "classifier_gbt.h"

#include "boosted_model.h"
#include "classifier_abi.h"
#include "gbt_model_json.h"
#include "gbt_options.h"

namespace {

/// What classifier::ClassifierAbi needs of the boosted trees.
struct GbtBackend {
  static constexpr const char* kName = "classifier_gbt";
  static constexpr const char* kVersion = "1.0.0";
  using Options = affmap::gbt::BoostOptions;
  using Model = affmap::gbt::Model;

  static bool ParseOptions(const nlohmann::json& object, const Options& base, Options* out,
                           std::string* error) {
    return affmap::gbt::ParseBoostOptions(object, base, out, error);
  }
  static Model Train(const affmap::classifier::RowMajorFloats& features,
                     const affmap::classifier::RowMajorTargets& targets, const Options& options) {
    return affmap::gbt::TrainModel(features, targets, options);
  }
  static Eigen::MatrixXf Predict(const Model& model,
                                 const affmap::classifier::RowMajorFloats& features) {
    return affmap::gbt::PredictProbabilities(model, features);
  }
  static nlohmann::json ToJson(const Model& model) { return affmap::gbt::ModelToJson(model); }
  static bool FromJson(const nlohmann::json& parameters, Model* model, std::string* error) {
    return affmap::gbt::ModelFromJson(parameters, model, error);
  }
  static bool CheckShape(const Options& options, size_t cols, size_t num_labels,
                         std::string* error) {
    return affmap::gbt::CheckMonotoneShape(options, cols, num_labels, error);
  }
  static size_t NumFeatures(const Model& model) { return model.num_features; }
  static size_t NumLabels(const Model& model) { return model.labels.size(); }
};

}  // namespace

extern "C" const affmap_plugin_descriptor* classifier_gbt_descriptor(void) {
  return affmap::classifier::ClassifierAbi<GbtBackend>::Descriptor();
}
