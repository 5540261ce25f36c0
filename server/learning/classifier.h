// A classifier plugin instance behind a C++ interface: Eigen in, label probabilities out.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/labels.h"
#include "core/status.h"
#include "sdk/affmap_plugin.h"

namespace affmap {

/// One instance of a classifier plugin (created from its descriptor, destroyed with this object).
/// Train or Load before Predict. Not copyable; movable.
class Classifier {
 public:
  /// Checks the descriptor (ABI version, classifier kind, vtable) and creates an instance with
  /// config (the plugin's configuration JSON). Adds "num_labels": 6 to an object config so the
  /// plugin refuses models with another label count.
  static Result<Classifier> Create(const affmap_plugin_descriptor* descriptor,
                                   const nlohmann::json& config = nlohmann::json::object());

  Classifier(Classifier&& other) noexcept;
  Classifier& operator=(Classifier&& other) noexcept;
  Classifier(const Classifier&) = delete;
  Classifier& operator=(const Classifier&) = delete;
  ~Classifier();

  /// Fits on features (one row per segment) and targets (one per row); options is the plugin's
  /// training options JSON. On success parameters() holds the plugin's "parameters" object.
  Status Train(const Eigen::MatrixXf& features, const std::vector<LabelTruth>& targets,
               const nlohmann::json& options = nlohmann::json::object());
  /// Train with features as rows x cols floats, row-major (rows = targets.size()).
  Status Train(const std::vector<float>& features_row_major, size_t cols,
               const std::vector<LabelTruth>& targets,
               const nlohmann::json& options = nlohmann::json::object());
  /// Loads a model: the plugin's "parameters" object, as a model file stores it.
  Status Load(const nlohmann::json& parameters);

  /// Probabilities of the six labels for each row of features.
  Result<std::vector<LabelProbabilities>> Predict(const Eigen::MatrixXf& features) const;
  /// Predict with features as rows x cols floats, row-major.
  Result<std::vector<LabelProbabilities>> Predict(const std::vector<float>& features_row_major,
                                                  size_t rows, size_t cols) const;

  /// True after a successful Train or Load.
  bool has_model() const { return has_model_; }
  /// The plugin's "parameters" object of the current model (null before Train or Load).
  const nlohmann::json& parameters() const { return parameters_; }
  /// The plugin's name, e.g. "classifier_logreg".
  std::string name() const { return descriptor_->name; }
  /// The plugin's own version, e.g. "1.0.0".
  std::string version() const { return descriptor_->version; }

 private:
  Classifier(const affmap_plugin_descriptor* descriptor, void* instance);
  Status TrainRowMajor(const float* features, size_t rows, size_t cols,
                       const std::vector<LabelTruth>& targets, const nlohmann::json& options);
  Result<std::vector<LabelProbabilities>> PredictRowMajor(const float* features, size_t rows,
                                                          size_t cols) const;
  /// A plugin failure as a Status: "<plugin name>: <message>".
  Status PluginError(const std::string& message) const;

  const affmap_plugin_descriptor* descriptor_ = nullptr;
  void* instance_ = nullptr;
  nlohmann::json parameters_;
  bool has_model_ = false;
};

/// The descriptor of the default classifier, classifier_logreg (linked in statically).
const affmap_plugin_descriptor* DefaultClassifierDescriptor();
/// The statically linked classifier plugins, the default first.
std::vector<const affmap_plugin_descriptor*> BuiltinClassifierDescriptors();
/// The built-in classifier of that name (one of BuiltinClassifierDescriptors), else NULL.
const affmap_plugin_descriptor* BuiltinClassifierDescriptor(const std::string& name);
/// The built-in classifiers' names joined by separator ("classifier_logreg|classifier_gbt").
std::string BuiltinClassifierNames(const std::string& separator);

/// Checks that a descriptor is a classifier plugin this host can drive (ABI and vtable).
Status CheckClassifierDescriptor(const affmap_plugin_descriptor* descriptor);

}  // namespace affmap
