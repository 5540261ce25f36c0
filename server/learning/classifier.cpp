#include "learning/classifier.h"

#include <utility>

#include "classifier_gbt/classifier_gbt.h"
#include "classifier_logreg/classifier_logreg.h"

namespace affmap {
namespace {

using RowMajorFloats = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr size_t kErrorCapacity = 1024;

/// A caller-owned error buffer for one plugin call.
struct ErrorBuffer {
  char text[kErrorCapacity] = {};
  affmap_error view{text, kErrorCapacity};

  std::string message() const { return text[0] != '\0' ? text : "failed without a message"; }
};

std::vector<uint8_t> TargetsRowMajor(const std::vector<LabelTruth>& targets) {
  std::vector<uint8_t> bytes;
  bytes.reserve(targets.size() * kNumLabels);
  for (const auto& row : targets) {
    for (bool value : row) bytes.push_back(value ? 1 : 0);
  }
  return bytes;
}

std::vector<LabelProbabilities> RowsOfProbabilities(const std::vector<float>& values) {
  std::vector<LabelProbabilities> rows(values.size() / kNumLabels);
  for (size_t row = 0; row < rows.size(); ++row) {
    for (int label = 0; label < kNumLabels; ++label) {
      rows[row][label] = values[row * kNumLabels + label];
    }
  }
  return rows;
}

nlohmann::json ConfigWithLabelCount(const nlohmann::json& config) {
  if (!config.is_object() || config.contains("num_labels")) return config;
  nlohmann::json with_count = config;
  with_count["num_labels"] = kNumLabels;
  return with_count;
}

}  // namespace

Status CheckClassifierDescriptor(const affmap_plugin_descriptor* descriptor) {
  if (descriptor == nullptr) return Status(ErrorCode::kInvalidArgument, "no plugin descriptor");
  const std::string name = descriptor->name != nullptr ? descriptor->name : "(unnamed)";
  if (descriptor->abi_major != AFFMAP_ABI_MAJOR || descriptor->abi_minor > AFFMAP_ABI_MINOR) {
    return Status(ErrorCode::kUnsupported,
                  name + ": plugin ABI " + std::to_string(descriptor->abi_major) + "." +
                      std::to_string(descriptor->abi_minor) + " is not supported");
  }
  const affmap_classifier_vtable* vtable = descriptor->classifier;
  if (descriptor->kind != AFFMAP_PLUGIN_CLASSIFIER || vtable == nullptr) {
    return Status(ErrorCode::kInvalidArgument, name + " is not a classifier plugin");
  }
  const bool complete = descriptor->name != nullptr && descriptor->version != nullptr &&
                        descriptor->create != nullptr && descriptor->destroy != nullptr &&
                        vtable->load != nullptr && vtable->train != nullptr &&
                        vtable->predict != nullptr && vtable->free_string != nullptr;
  if (!complete) return Status(ErrorCode::kInvalidArgument, name + ": incomplete descriptor");
  return Status::Ok();
}

Result<Classifier> Classifier::Create(const affmap_plugin_descriptor* descriptor,
                                      const nlohmann::json& config) {
  if (Status status = CheckClassifierDescriptor(descriptor); !status.ok()) return status;
  ErrorBuffer error;
  const std::string config_text = ConfigWithLabelCount(config).dump();
  void* instance = descriptor->create(config_text.c_str(), &error.view);
  if (instance == nullptr) {
    return Status(ErrorCode::kInvalidValue, std::string(descriptor->name) + ": " + error.message());
  }
  return Classifier(descriptor, instance);
}

Classifier::Classifier(const affmap_plugin_descriptor* descriptor, void* instance)
    : descriptor_(descriptor), instance_(instance) {}

Classifier::Classifier(Classifier&& other) noexcept
    : descriptor_(other.descriptor_),
      instance_(std::exchange(other.instance_, nullptr)),
      parameters_(std::move(other.parameters_)),
      has_model_(std::exchange(other.has_model_, false)) {}

Classifier& Classifier::operator=(Classifier&& other) noexcept {
  if (this == &other) return *this;
  if (instance_ != nullptr) descriptor_->destroy(instance_);
  descriptor_ = other.descriptor_;
  instance_ = std::exchange(other.instance_, nullptr);
  parameters_ = std::move(other.parameters_);
  has_model_ = std::exchange(other.has_model_, false);
  return *this;
}

Classifier::~Classifier() {
  if (instance_ != nullptr) descriptor_->destroy(instance_);
}

Status Classifier::PluginError(const std::string& message) const {
  return Status(ErrorCode::kInvalidValue, std::string(descriptor_->name) + ": " + message);
}

Status Classifier::Train(const Eigen::MatrixXf& features, const std::vector<LabelTruth>& targets,
                         const nlohmann::json& options) {
  const RowMajorFloats row_major = features;
  return TrainRowMajor(row_major.data(), static_cast<size_t>(features.rows()),
                       static_cast<size_t>(features.cols()), targets, options);
}

Status Classifier::Train(const std::vector<float>& features_row_major, size_t cols,
                         const std::vector<LabelTruth>& targets, const nlohmann::json& options) {
  if (features_row_major.size() != targets.size() * cols) {
    return Status(ErrorCode::kInvalidArgument,
                  std::to_string(features_row_major.size()) + " feature values are not " +
                      std::to_string(targets.size()) + " rows x " + std::to_string(cols));
  }
  return TrainRowMajor(features_row_major.data(), targets.size(), cols, targets, options);
}

Status Classifier::TrainRowMajor(const float* features, size_t rows, size_t cols,
                                 const std::vector<LabelTruth>& targets,
                                 const nlohmann::json& options) {
  if (targets.size() != rows) {
    return Status(ErrorCode::kInvalidArgument, std::to_string(rows) + " feature rows but " +
                                                   std::to_string(targets.size()) + " targets");
  }
  if (instance_ == nullptr) return Status(ErrorCode::kConflict, name() + ": moved-from classifier");
  const std::vector<uint8_t> target_bytes = TargetsRowMajor(targets);
  const std::string options_text = options.dump();
  char* model_text = nullptr;
  ErrorBuffer error;
  has_model_ = false;
  parameters_ = nullptr;
  if (descriptor_->classifier->train(instance_, features, target_bytes.data(), rows, cols,
                                     kNumLabels, options_text.c_str(), &model_text,
                                     &error.view) != 0) {
    return PluginError(error.message());
  }
  parameters_ = nlohmann::json::parse(model_text != nullptr ? model_text : "", nullptr, false);
  descriptor_->classifier->free_string(instance_, model_text);
  if (parameters_.is_discarded()) {
    parameters_ = nullptr;
    return Status(ErrorCode::kInternal, name() + ": train returned a model that is not JSON");
  }
  has_model_ = true;
  return Status::Ok();
}

Status Classifier::Load(const nlohmann::json& parameters) {
  if (instance_ == nullptr) return Status(ErrorCode::kConflict, name() + ": moved-from classifier");
  const std::string text = parameters.dump();
  ErrorBuffer error;
  has_model_ = false;
  parameters_ = nullptr;
  if (descriptor_->classifier->load(instance_, text.c_str(), &error.view) != 0) {
    return PluginError(error.message());
  }
  parameters_ = parameters;
  has_model_ = true;
  return Status::Ok();
}

Result<std::vector<LabelProbabilities>> Classifier::Predict(const Eigen::MatrixXf& features) const {
  const RowMajorFloats row_major = features;
  return PredictRowMajor(row_major.data(), static_cast<size_t>(features.rows()),
                         static_cast<size_t>(features.cols()));
}

Result<std::vector<LabelProbabilities>> Classifier::Predict(
    const std::vector<float>& features_row_major, size_t rows, size_t cols) const {
  if (features_row_major.size() != rows * cols) {
    return Status(ErrorCode::kInvalidArgument,
                  std::to_string(features_row_major.size()) + " feature values are not " +
                      std::to_string(rows) + " rows x " + std::to_string(cols));
  }
  return PredictRowMajor(features_row_major.data(), rows, cols);
}

Result<std::vector<LabelProbabilities>> Classifier::PredictRowMajor(const float* features,
                                                                    size_t rows,
                                                                    size_t cols) const {
  if (!has_model_) return Status(ErrorCode::kConflict, name() + ": no model; train or load one");
  std::vector<float> probabilities(rows * kNumLabels, 0.0f);
  ErrorBuffer error;
  if (descriptor_->classifier->predict(instance_, features, rows, cols, probabilities.data(),
                                       &error.view) != 0) {
    return PluginError(error.message());
  }
  return RowsOfProbabilities(probabilities);
}

const affmap_plugin_descriptor* DefaultClassifierDescriptor() {
  return classifier_logreg_descriptor();
}

std::vector<const affmap_plugin_descriptor*> BuiltinClassifierDescriptors() {
  return {classifier_logreg_descriptor(), classifier_gbt_descriptor()};
}

const affmap_plugin_descriptor* BuiltinClassifierDescriptor(const std::string& name) {
  for (const affmap_plugin_descriptor* builtin : BuiltinClassifierDescriptors()) {
    if (name == builtin->name) return builtin;
  }
  return nullptr;
}

std::string BuiltinClassifierNames(const std::string& separator) {
  std::string names;
  for (const affmap_plugin_descriptor* builtin : BuiltinClassifierDescriptors()) {
    names += (names.empty() ? "" : separator) + builtin->name;
  }
  return names;
}

}  // namespace affmap
