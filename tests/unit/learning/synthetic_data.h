// Synthetic labelled feature rows for the learning tests.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "core/labels.h"

namespace affmap::testing {

/// Features with their six labels.
struct Dataset {
  Eigen::MatrixXf features;
  std::vector<LabelTruth> targets;
};

/// rows x 4 Gaussian features, each moved margin away from 0. Labels 0-3 are "feature l > 0",
/// labels 4 and 5 are "feature l - 4 < 0": every label is linearly separable with a margin.
inline Dataset MakeSeparableDataset(int rows, unsigned seed, float margin = 0.3f) {
  std::mt19937 random(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Dataset data;
  data.features.resize(rows, 4);
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < 4; ++col) {
      float value = normal(random);
      data.features(row, col) = value + (value >= 0 ? margin : -margin);
    }
  }
  data.targets.resize(rows);
  for (int row = 0; row < rows; ++row) {
    for (int label = 0; label < kNumLabels; ++label) {
      const float value = data.features(row, label % 4);
      data.targets[row][label] = label < 4 ? value > 0 : value < 0;
    }
  }
  return data;
}

/// Fraction of rows whose thresholded probability (>= 0.5) matches the label.
inline double Accuracy(const std::vector<LabelTruth>& truth,
                       const std::vector<LabelProbabilities>& probabilities, int label) {
  int correct = 0;
  for (size_t row = 0; row < truth.size(); ++row) {
    correct += (probabilities[row][label] >= 0.5f) == truth[row][label];
  }
  return static_cast<double>(correct) / static_cast<double>(truth.size());
}

}  // namespace affmap::testing
