#include "classifier_checks.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace affmap::classifier {
namespace {

/// A bound as a message shows it: 0, 0.5, 1e-09.
std::string Shortest(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

bool CheckFiniteFeatures(const float* features, size_t rows, size_t cols, std::string* error) {
  for (size_t row = 0; row < rows; ++row) {
    for (size_t col = 0; col < cols; ++col) {
      const float value = features[row * cols + col];
      if (std::isfinite(value)) continue;
      *error = "feature row " + std::to_string(row) + ", column " + std::to_string(col) + " is " +
               (std::isnan(value) ? "NaN" : "infinite");
      return false;
    }
  }
  return true;
}

bool CheckBinaryTargets(const uint8_t* targets, size_t rows, size_t num_labels,
                        std::string* error) {
  for (size_t row = 0; row < rows; ++row) {
    for (size_t label = 0; label < num_labels; ++label) {
      const uint8_t value = targets[row * num_labels + label];
      if (value <= 1) continue;
      *error = "target row " + std::to_string(row) + ", label " + std::to_string(label) + " is " +
               std::to_string(value) + " (targets are 0 or 1)";
      return false;
    }
  }
  return true;
}

bool Refuse(std::string* error, const std::string& message) {
  *error = message;
  return false;
}

bool ParseOptionsObject(const char* json_text, nlohmann::json* out, std::string* error) {
  if (json_text == nullptr || *json_text == '\0') {
    *out = nlohmann::json::object();
    return true;
  }
  *out = nlohmann::json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (out->is_discarded() || !out->is_object()) {
    return Refuse(error, "options must be a JSON object");
  }
  return true;
}

bool ReadBoundedNumber(const nlohmann::json& value, const std::string& key, double low,
                       bool low_open, double high, double* out, std::string* error) {
  const bool finite = value.is_number() && std::isfinite(value.get<double>());
  const double number = finite ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
  const bool above_low = low_open ? number > low : number >= low;
  if (!finite || !above_low || number > high) {
    std::string range(low_open ? "(" : "[");
    range += Shortest(low);
    range += ", ";
    range += std::isfinite(high) ? Shortest(high) + "]" : std::string("inf)");
    return Refuse(error, "option " + key + " must be a finite number in " + range);
  }
  *out = number;
  return true;
}

bool ReadBoundedInteger(const nlohmann::json& value, const std::string& key, long long low,
                        long long high, long long* out, std::string* error) {
  if (!value.is_number_integer() || value.get<long long>() < low || value.get<long long>() > high) {
    return Refuse(error, "option " + key + " must be an integer in [" + std::to_string(low) + ", " +
                             std::to_string(high) + "]");
  }
  *out = value.get<long long>();
  return true;
}

bool TakeLabelCount(nlohmann::json* config, std::optional<size_t>* num_labels, std::string* error) {
  if (!config->contains("num_labels")) return true;
  const nlohmann::json value = (*config)["num_labels"];
  if (!value.is_number_unsigned() || value.get<unsigned long long>() == 0) {
    return Refuse(error, "num_labels must be a positive integer");
  }
  *num_labels = value.get<size_t>();
  config->erase("num_labels");
  return true;
}

}  // namespace affmap::classifier
