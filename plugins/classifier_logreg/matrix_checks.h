// Input checks shared by train and predict: finite features and 0/1 targets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace affmap::logreg {

/// False with "row r, column c is NaN/Inf" for the first non-finite value of a row-major matrix.
bool CheckFiniteFeatures(const float* features, size_t rows, size_t cols, std::string* error);
/// False with the row and label of the first target that is neither 0 nor 1.
bool CheckBinaryTargets(const uint8_t* targets, size_t rows, size_t num_labels, std::string* error);

}  // namespace affmap::logreg
