// Training options of the logistic regression plugin and their JSON form.
#pragma once

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace affmap::logreg {

/// How a label's model is fitted.
struct FitOptions {
  double l2 = 1.0;               ///< lambda of (lambda / 2) * |w|^2; the intercept is free
  bool balance_classes = false;  ///< weight each class to half of the total sample weight
  /// Weight of a positive row against a negative one (after any balancing): under 1 trades
  /// recall for precision at the 0.5 threshold, over 1 the other way.
  double positive_weight = 1.0;
  int max_iterations = 50;           ///< Newton iterations per label
  double gradient_tolerance = 1e-9;  ///< stop when |gradient| <= this * total sample weight
};

/// Applies the keys of a JSON object to base; unknown keys and bad values are errors.
bool ParseFitOptions(const nlohmann::json& object, const FitOptions& base, FitOptions* out,
                     std::string* error);
/// The options as JSON, recorded in the model parameters.
nlohmann::json FitOptionsToJson(const FitOptions& options);

}  // namespace affmap::logreg
