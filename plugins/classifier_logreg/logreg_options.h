// Training options of the logistic regression plugin and their JSON form.
#pragma once

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

namespace affmap::logreg {

/// How a label's model is fitted.
struct FitOptions {
  double l2 = 1.0;                   ///< lambda of (lambda / 2) * |w|^2; the intercept is free
  bool balance_classes = false;      ///< weight each class to half of the total sample weight
  int max_iterations = 50;           ///< Newton iterations per label
  double gradient_tolerance = 1e-9;  ///< stop when |gradient| <= this * total sample weight
};

/// What create's configuration holds: default fit options and an optional label count check.
struct PluginConfig {
  FitOptions defaults;
  std::optional<size_t> num_labels;  ///< when set, train and load refuse other label counts
};

/// Reads fit options from JSON text (NULL or empty: base unchanged); unknown keys are errors.
bool ParseFitOptions(const char* json_text, const FitOptions& base, FitOptions* out,
                     std::string* error);
/// Reads create's configuration: the fit option keys plus "num_labels".
bool ParsePluginConfig(const char* json_text, PluginConfig* out, std::string* error);
/// The options as JSON, recorded in the model parameters.
nlohmann::json FitOptionsToJson(const FitOptions& options);

}  // namespace affmap::logreg
