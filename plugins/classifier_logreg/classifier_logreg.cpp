// The C ABI of the logistic regression classifier: argument checks, JSON text in and out, and
// a wall that keeps every C++ exception on this side.
#include "classifier_logreg.h"

#include <cstdlib>
#include <cstring>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "logreg_model.h"
#include "logreg_options.h"
#include "matrix_checks.h"
#include "sdk/plugin_util.h"

namespace {

using affmap::logreg::Model;
using affmap::sdk::Fail;
using RowMajorFloats = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorUint8 = Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr const char* kPluginName = "classifier_logreg";
constexpr const char* kPluginVersion = "1.0.0";

/// One classifier: its configuration and, once trained or loaded, its model.
struct Instance {
  affmap::logreg::PluginConfig config;
  std::optional<Model> model;
};

/// Runs body, turning any exception into the ABI's failure value and a message.
template <typename Body>
int Guarded(affmap_error* err, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return Fail(err, "out of memory");
  } catch (const std::exception& error) {
    return Fail(err, std::string("internal error: ") + error.what());
  } catch (...) {
    return Fail(err, "internal error");
  }
}

bool CheckLabelCount(const Instance& instance, size_t num_labels, std::string* error) {
  if (num_labels == 0) {
    *error = "num_labels must be positive";
    return false;
  }
  if (!instance.config.num_labels || *instance.config.num_labels == num_labels) return true;
  *error = "the model has " + std::to_string(num_labels) + " labels, the host expects " +
           std::to_string(*instance.config.num_labels);
  return false;
}

/// The first problem with train's sizes and pointers, or NULL when there is none.
const char* TrainArgumentProblem(const float* features, const uint8_t* targets, size_t rows,
                                 size_t cols, char** model_json_out) {
  if (rows == 0) return "no training rows";
  if (features == nullptr && cols > 0) return "features is NULL";
  if (targets == nullptr) return "targets is NULL";
  if (model_json_out == nullptr) return "model_json_out is NULL";
  return nullptr;
}

/// Checks train's arguments and values; false with a message for the first problem.
bool CheckTrainArguments(const Instance& instance, const float* features, const uint8_t* targets,
                         size_t rows, size_t cols, size_t num_labels, char** model_json_out,
                         std::string* error) {
  if (const char* problem = TrainArgumentProblem(features, targets, rows, cols, model_json_out)) {
    *error = problem;
    return false;
  }
  return CheckLabelCount(instance, num_labels, error) &&
         affmap::logreg::CheckFiniteFeatures(features, rows, cols, error) &&
         affmap::logreg::CheckBinaryTargets(targets, rows, num_labels, error);
}

/// A malloc'ed copy of text (free_string releases it), or NULL when out of memory.
char* CopyToMalloc(const std::string& text) {
  char* copy = static_cast<char*>(std::malloc(text.size() + 1));
  if (copy != nullptr) std::memcpy(copy, text.c_str(), text.size() + 1);
  return copy;
}

void* Create(const char* config_json, affmap_error* err) {
  void* instance = nullptr;
  Guarded(err, [&] {
    affmap::logreg::PluginConfig config;
    std::string error;
    if (!affmap::logreg::ParsePluginConfig(config_json, &config, &error)) return Fail(err, error);
    instance = new Instance{config, std::nullopt};
    return 0;
  });
  return instance;
}

void Destroy(void* self) { delete static_cast<Instance*>(self); }

int Load(void* self, const char* model_json, affmap_error* err) {
  return Guarded(err, [&] {
    if (self == nullptr || model_json == nullptr) return Fail(err, "NULL instance or model");
    auto* instance = static_cast<Instance*>(self);
    const nlohmann::json parameters = nlohmann::json::parse(model_json, nullptr, false);
    if (parameters.is_discarded()) return Fail(err, "model is not valid JSON");
    Model model;
    std::string error;
    if (!affmap::logreg::ModelFromJson(parameters, &model, &error) ||
        !CheckLabelCount(*instance, model.labels.size(), &error)) {
      return Fail(err, error);
    }
    instance->model = std::move(model);
    return 0;
  });
}

int Train(void* self, const float* features, const uint8_t* targets, size_t rows, size_t cols,
          size_t num_labels, const char* options_json, char** model_json_out, affmap_error* err) {
  return Guarded(err, [&] {
    if (self == nullptr) return Fail(err, "NULL instance");
    auto* instance = static_cast<Instance*>(self);
    std::string error;
    affmap::logreg::FitOptions options;
    if (!CheckTrainArguments(*instance, features, targets, rows, cols, num_labels, model_json_out,
                             &error) ||
        !affmap::logreg::ParseFitOptions(options_json, instance->config.defaults, &options,
                                         &error)) {
      return Fail(err, error);
    }
    const auto rows_index = static_cast<Eigen::Index>(rows);
    const Eigen::MatrixXd x =
        Eigen::Map<const RowMajorFloats>(features, rows_index, static_cast<Eigen::Index>(cols))
            .cast<double>();
    const Eigen::MatrixXd y =
        Eigen::Map<const RowMajorUint8>(targets, rows_index, static_cast<Eigen::Index>(num_labels))
            .cast<double>();
    Model model = affmap::logreg::TrainModel(x, y, options);
    char* text = CopyToMalloc(affmap::logreg::ModelToJson(model).dump());
    if (text == nullptr) return Fail(err, "out of memory");
    instance->model = std::move(model);
    *model_json_out = text;
    return 0;
  });
}

int Predict(void* self, const float* features, size_t rows, size_t cols, float* out,
            affmap_error* err) {
  return Guarded(err, [&] {
    if (self == nullptr) return Fail(err, "NULL instance");
    const auto* instance = static_cast<const Instance*>(self);
    if (!instance->model) return Fail(err, "no model: train or load one first");
    const Model& model = *instance->model;
    if (cols != model.num_features()) {
      return Fail(err, "the model takes " + std::to_string(model.num_features()) +
                           " features per row, got " + std::to_string(cols));
    }
    if (rows == 0) return 0;
    if (out == nullptr || (features == nullptr && cols > 0)) return Fail(err, "NULL buffer");
    std::string error;
    if (!affmap::logreg::CheckFiniteFeatures(features, rows, cols, &error)) return Fail(err, error);
    const Eigen::MatrixXd x =
        Eigen::Map<const RowMajorFloats>(features, static_cast<Eigen::Index>(rows),
                                         static_cast<Eigen::Index>(cols))
            .cast<double>();
    const Eigen::MatrixXd probabilities = affmap::logreg::PredictProbabilities(model, x);
    Eigen::Map<RowMajorFloats>(out, probabilities.rows(), probabilities.cols()) =
        probabilities.cast<float>();
    return 0;
  });
}

void FreeString(void* self, char* text) { std::free(text); }

const affmap_classifier_vtable kClassifierVtable = {&Load, &Train, &Predict, &FreeString};

const affmap_plugin_descriptor kDescriptor = {
    AFFMAP_ABI_MAJOR, AFFMAP_ABI_MINOR, AFFMAP_PLUGIN_CLASSIFIER,
    kPluginName,      kPluginVersion,   &Create,
    &Destroy,         nullptr,          &kClassifierVtable};

}  // namespace

extern "C" const affmap_plugin_descriptor* classifier_logreg_descriptor(void) {
  return &kDescriptor;
}
