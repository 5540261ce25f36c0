#include "logreg_options.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace affmap::logreg {
namespace {

using nlohmann::json;

constexpr int kMaxIterationsLimit = 1000;

/// Sets error to message and returns false, for one-line refusals.
bool Refuse(std::string* error, const std::string& message) {
  *error = message;
  return false;
}

/// Parses JSON text into an object; NULL or empty text is an empty object.
bool ParseObject(const char* json_text, json* out, std::string* error) {
  if (json_text == nullptr || *json_text == '\0') {
    *out = json::object();
    return true;
  }
  *out = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (out->is_discarded() || !out->is_object()) {
    return Refuse(error, "options must be a JSON object");
  }
  return true;
}

/// Reads a finite number that is positive, or also zero when allow_zero.
bool ReadNonNegative(const json& value, const std::string& key, bool allow_zero, double* out,
                     std::string* error) {
  const char* requirement =
      allow_zero ? " must be a finite number >= 0" : " must be a finite number > 0";
  const bool finite = value.is_number() && std::isfinite(value.get<double>());
  const double number = finite ? value.get<double>() : -1.0;
  if (number < 0 || (!allow_zero && number == 0)) {
    return Refuse(error, "option " + key + requirement);
  }
  *out = number;
  return true;
}

/// Applies one option key; false with an error for a bad value or an unknown key.
bool ApplyFitOption(const std::string& key, const json& value, FitOptions* options,
                    std::string* error) {
  if (key == "l2") return ReadNonNegative(value, key, true, &options->l2, error);
  if (key == "gradient_tolerance") {
    return ReadNonNegative(value, key, false, &options->gradient_tolerance, error);
  }
  if (key == "balance_classes") {
    if (!value.is_boolean()) return Refuse(error, "option balance_classes must be true or false");
    options->balance_classes = value.get<bool>();
    return true;
  }
  if (key == "max_iterations") {
    if (!value.is_number_integer() || value.get<long long>() < 1 ||
        value.get<long long>() > kMaxIterationsLimit) {
      return Refuse(error, "option max_iterations must be an integer in [1, " +
                               std::to_string(kMaxIterationsLimit) + "]");
    }
    options->max_iterations = value.get<int>();
    return true;
  }
  return Refuse(error, "unknown option '" + key + "'");
}

}  // namespace

bool ParseFitOptions(const char* json_text, const FitOptions& base, FitOptions* out,
                     std::string* error) {
  json object;
  if (!ParseObject(json_text, &object, error)) return false;
  FitOptions options = base;
  for (const auto& [key, value] : object.items()) {
    if (!ApplyFitOption(key, value, &options, error)) return false;
  }
  *out = options;
  return true;
}

bool ParsePluginConfig(const char* json_text, PluginConfig* out, std::string* error) {
  json object;
  if (!ParseObject(json_text, &object, error)) return false;
  PluginConfig config;
  for (const auto& [key, value] : object.items()) {
    if (key != "num_labels") {
      if (!ApplyFitOption(key, value, &config.defaults, error)) return false;
      continue;
    }
    if (!value.is_number_unsigned() || value.get<unsigned long long>() == 0) {
      return Refuse(error, "num_labels must be a positive integer");
    }
    config.num_labels = value.get<size_t>();
  }
  *out = config;
  return true;
}

nlohmann::json FitOptionsToJson(const FitOptions& options) {
  return {{"l2", options.l2},
          {"balance_classes", options.balance_classes},
          {"max_iterations", options.max_iterations},
          {"gradient_tolerance", options.gradient_tolerance}};
}

}  // namespace affmap::logreg
