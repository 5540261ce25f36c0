// The C ABI of a classifier plugin, written once: argument checks, JSON text in and out, and a
// wall that keeps every C++ exception on the plugin's side. A plugin supplies a Backend:
//
//   struct Backend {
//     static constexpr const char* kName, *kVersion;
//     using Options = ...; using Model = ...;
//     static bool ParseOptions(const nlohmann::json& object, const Options& base, Options* out,
//                              std::string* error);            // unknown keys are errors
//     static bool CheckShape(const Options& o, size_t cols, size_t num_labels,
//                            std::string* error);  // options sized by the features or labels
//     static Model Train(const RowMajorFloats& x, const RowMajorTargets& y, const Options& o);
//     static Eigen::MatrixXf Predict(const Model& m, const RowMajorFloats& x);  // rows x labels
//     static nlohmann::json ToJson(const Model& m);
//     static bool FromJson(const nlohmann::json& parameters, Model* m, std::string* error);
//     static size_t NumFeatures(const Model& m), NumLabels(const Model& m);
//   };
#pragma once

#include <Eigen/Core>
#include <cstdlib>
#include <cstring>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "classifier_checks.h"
#include "sdk/affmap_plugin.h"
#include "sdk/plugin_util.h"

namespace affmap::classifier {

/// Rows x cols features as the ABI passes them (row-major floats).
using RowMajorFloats =
    Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
/// Rows x labels 0/1 targets as the ABI passes them (row-major bytes).
using RowMajorTargets =
    Eigen::Map<const Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

/// Runs body, turning any exception into the ABI's failure value and a message.
template <typename Body>
int Guarded(affmap_error* err, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return sdk::Fail(err, "out of memory");
  } catch (const std::exception& error) {
    return sdk::Fail(err, std::string("internal error: ") + error.what());
  } catch (...) {
    return sdk::Fail(err, "internal error");
  }
}

/// A malloc'ed copy of text (free_string releases it), or NULL when out of memory.
inline char* CopyToMalloc(const std::string& text) {
  char* copy = static_cast<char*>(std::malloc(text.size() + 1));
  if (copy != nullptr) std::memcpy(copy, text.c_str(), text.size() + 1);
  return copy;
}

/// The first problem with train's sizes and pointers, or NULL when there is none.
inline const char* TrainArgumentProblem(const float* features, const uint8_t* targets, size_t rows,
                                        size_t cols, char** model_json_out) {
  if (rows == 0) return "no training rows";
  if (features == nullptr && cols > 0) return "features is NULL";
  if (targets == nullptr) return "targets is NULL";
  if (model_json_out == nullptr) return "model_json_out is NULL";
  return nullptr;
}

/// The descriptor and C entry points of the classifier plugin Backend describes.
template <typename Backend>
class ClassifierAbi {
 public:
  /// Static storage, never NULL.
  static const affmap_plugin_descriptor* Descriptor() {
    static const affmap_classifier_vtable vtable = {&Load, &Train, &Predict, &FreeString};
    static const affmap_plugin_descriptor descriptor = {
        AFFMAP_ABI_MAJOR, AFFMAP_ABI_MINOR,  AFFMAP_PLUGIN_CLASSIFIER,
        Backend::kName,   Backend::kVersion, &Create,
        &Destroy,         nullptr,           &vtable};
    return &descriptor;
  }

 private:
  using Options = typename Backend::Options;
  using Model = typename Backend::Model;

  /// One classifier: default options, an optional label count check and, once trained or
  /// loaded, its model.
  struct Instance {
    Options defaults;
    std::optional<size_t> num_labels;
    std::optional<Model> model;
  };

  static bool CheckLabelCount(const Instance& instance, size_t num_labels, std::string* error) {
    if (num_labels == 0) return Refuse(error, "num_labels must be positive");
    if (!instance.num_labels || *instance.num_labels == num_labels) return true;
    return Refuse(error, "the model has " + std::to_string(num_labels) +
                             " labels, the host expects " + std::to_string(*instance.num_labels));
  }

  static bool ParseOptionsText(const char* json_text, const Options& base, Options* out,
                               std::string* error) {
    nlohmann::json object;
    return ParseOptionsObject(json_text, &object, error) &&
           Backend::ParseOptions(object, base, out, error);
  }

  static void* Create(const char* config_json, affmap_error* err) {
    void* created = nullptr;
    Guarded(err, [&] {
      nlohmann::json config;
      std::string error;
      Instance instance;
      if (!ParseOptionsObject(config_json, &config, &error) ||
          !TakeLabelCount(&config, &instance.num_labels, &error) ||
          !Backend::ParseOptions(config, Options{}, &instance.defaults, &error)) {
        return sdk::Fail(err, error);
      }
      created = new Instance(std::move(instance));
      return 0;
    });
    return created;
  }

  static void Destroy(void* self) { delete static_cast<Instance*>(self); }

  static int Load(void* self, const char* model_json, affmap_error* err) {
    return Guarded(err, [&] {
      if (self == nullptr || model_json == nullptr) return sdk::Fail(err, "NULL instance or model");
      auto* instance = static_cast<Instance*>(self);
      const nlohmann::json parameters = nlohmann::json::parse(model_json, nullptr, false);
      if (parameters.is_discarded()) return sdk::Fail(err, "model is not valid JSON");
      Model model;
      std::string error;
      if (!Backend::FromJson(parameters, &model, &error) ||
          !CheckLabelCount(*instance, Backend::NumLabels(model), &error)) {
        return sdk::Fail(err, error);
      }
      instance->model = std::move(model);
      return 0;
    });
  }

  static int Train(void* self, const float* features, const uint8_t* targets, size_t rows,
                   size_t cols, size_t num_labels, const char* options_json, char** model_json_out,
                   affmap_error* err) {
    return Guarded(err, [&] {
      if (self == nullptr) return sdk::Fail(err, "NULL instance");
      auto* instance = static_cast<Instance*>(self);
      if (const char* problem =
              TrainArgumentProblem(features, targets, rows, cols, model_json_out)) {
        return sdk::Fail(err, problem);
      }
      std::string error;
      Options options;
      if (!CheckLabelCount(*instance, num_labels, &error) ||
          !CheckFiniteFeatures(features, rows, cols, &error) ||
          !CheckBinaryTargets(targets, rows, num_labels, &error) ||
          !ParseOptionsText(options_json, instance->defaults, &options, &error) ||
          !Backend::CheckShape(options, cols, num_labels, &error)) {
        return sdk::Fail(err, error);
      }
      const auto rows_index = static_cast<Eigen::Index>(rows);
      Model model = Backend::Train(
          RowMajorFloats(features, rows_index, static_cast<Eigen::Index>(cols)),
          RowMajorTargets(targets, rows_index, static_cast<Eigen::Index>(num_labels)), options);
      char* text = CopyToMalloc(Backend::ToJson(model).dump());
      if (text == nullptr) return sdk::Fail(err, "out of memory");
      instance->model = std::move(model);
      *model_json_out = text;
      return 0;
    });
  }

  static int Predict(void* self, const float* features, size_t rows, size_t cols, float* out,
                     affmap_error* err) {
    return Guarded(err, [&] {
      if (self == nullptr) return sdk::Fail(err, "NULL instance");
      const auto* instance = static_cast<const Instance*>(self);
      if (!instance->model) return sdk::Fail(err, "no model: train or load one first");
      const Model& model = *instance->model;
      if (cols != Backend::NumFeatures(model)) {
        return sdk::Fail(err, "the model takes " + std::to_string(Backend::NumFeatures(model)) +
                                  " features per row, got " + std::to_string(cols));
      }
      if (rows == 0) return 0;
      if (out == nullptr || (features == nullptr && cols > 0)) return sdk::Fail(err, "NULL buffer");
      std::string error;
      if (!CheckFiniteFeatures(features, rows, cols, &error)) return sdk::Fail(err, error);
      const Eigen::MatrixXf probabilities =
          Backend::Predict(model, RowMajorFloats(features, static_cast<Eigen::Index>(rows),
                                                 static_cast<Eigen::Index>(cols)));
      Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          out, probabilities.rows(), probabilities.cols()) = probabilities;
      return 0;
    });
  }

  static void FreeString(void* /*self*/, char* text) { std::free(text); }
};

}  // namespace affmap::classifier
