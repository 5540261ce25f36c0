// Input checks and option parsing shared by the classifier plugins.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace affmap::classifier {

/// False with "row r, column c is NaN/Inf" for the first non-finite value of a row-major matrix.
bool CheckFiniteFeatures(const float* features, size_t rows, size_t cols, std::string* error);
/// False with the row and label of the first target that is neither 0 nor 1.
bool CheckBinaryTargets(const uint8_t* targets, size_t rows, size_t num_labels, std::string* error);

/// The largest positive_weight either classifier accepts (the weight of a positive row against a
/// negative one in training).
constexpr double kMaxPositiveWeight = 100;

/// Sets error to message and returns false, for one-line refusals.
bool Refuse(std::string* error, const std::string& message);
/// Parses JSON text into an object; NULL or empty text is an empty object.
bool ParseOptionsObject(const char* json_text, nlohmann::json* out, std::string* error);
/// Reads option key as a finite number in [low, high] (low excluded when low_open).
bool ReadBoundedNumber(const nlohmann::json& value, const std::string& key, double low,
                       bool low_open, double high, double* out, std::string* error);
/// Reads option key as an integer in [low, high].
bool ReadBoundedInteger(const nlohmann::json& value, const std::string& key, long long low,
                        long long high, long long* out, std::string* error);
/// Removes "num_labels" from config and returns it; false when it is not a positive integer.
bool TakeLabelCount(nlohmann::json* config, std::optional<size_t>* num_labels, std::string* error);

}  // namespace affmap::classifier
