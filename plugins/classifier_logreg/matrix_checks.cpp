#include "matrix_checks.h"

#include <cmath>

namespace affmap::logreg {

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

}  // namespace affmap::logreg
