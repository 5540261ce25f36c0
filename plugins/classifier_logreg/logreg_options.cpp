#include "logreg_options.h"

#include <limits>
#include <nlohmann/json.hpp>

#include "classifier_checks.h"

namespace affmap::logreg {
namespace {

using classifier::ReadBoundedNumber;
using classifier::Refuse;
using nlohmann::json;

constexpr int kMaxIterationsLimit = 1000;
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// Applies one option key; false with an error for a bad value or an unknown key.
bool ApplyFitOption(const std::string& key, const json& value, FitOptions* options,
                    std::string* error) {
  if (key == "l2") return ReadBoundedNumber(value, key, 0, false, kUnbounded, &options->l2, error);
  if (key == "gradient_tolerance") {
    return ReadBoundedNumber(value, key, 0, true, kUnbounded, &options->gradient_tolerance, error);
  }
  if (key == "positive_weight") {
    return ReadBoundedNumber(value, key, 0, true, classifier::kMaxPositiveWeight,
                             &options->positive_weight, error);
  }
  if (key == "balance_classes") {
    if (!value.is_boolean()) return Refuse(error, "option balance_classes must be true or false");
    options->balance_classes = value.get<bool>();
    return true;
  }
  if (key == "max_iterations") {
    long long iterations = 0;
    if (!classifier::ReadBoundedInteger(value, key, 1, kMaxIterationsLimit, &iterations, error)) {
      return false;
    }
    options->max_iterations = static_cast<int>(iterations);
    return true;
  }
  return Refuse(error, "unknown option '" + key + "'");
}

}  // namespace

bool ParseFitOptions(const json& object, const FitOptions& base, FitOptions* out,
                     std::string* error) {
  if (!object.is_object()) return Refuse(error, "options must be a JSON object");
  FitOptions options = base;
  for (const auto& [key, value] : object.items()) {
    if (!ApplyFitOption(key, value, &options, error)) return false;
  }
  *out = options;
  return true;
}

nlohmann::json FitOptionsToJson(const FitOptions& options) {
  nlohmann::json recorded = {{"l2", options.l2},
                             {"balance_classes", options.balance_classes},
                             {"max_iterations", options.max_iterations},
                             {"gradient_tolerance", options.gradient_tolerance}};
  // Recorded only when set, so that builds without the option still read the file.
  if (options.positive_weight != 1.0) recorded["positive_weight"] = options.positive_weight;
  return recorded;
}

}  // namespace affmap::logreg
