// Table II of the paper: per-label precision and recall over segments, thresholded at 0.5.
//
// Conventions (the spec's "Segments" section):
// - A segment is predicted positive when its probability is >= kDecisionThreshold.
// - Precision and recall are of the positive class (true = the robot can do it).
// - Weighted precision / recall are WEKA's "weighted avg.": the positive- and negative-class
//   values averaged with weights = class support (rows whose truth is that class). The weighted
//   recall therefore equals the accuracy.
// - A ratio with a zero denominator is 1.0: precision when nothing is predicted in the class
//   (no prediction, no false alarm), recall when the class has no true member (nothing to find).
//   WEKA reports 0 there; with weighted averages the difference is multiplied by a zero support
//   for recall, but not for precision.
// - The "average" row is the unweighted mean over the six labels of each column.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/labels.h"
#include "core/status.h"

namespace affmap {

/// Probabilities at or above this are a positive prediction.
inline constexpr double kDecisionThreshold = 0.5;

/// Counts of one label's binary confusion matrix.
struct ConfusionCounts {
  int64_t true_positives = 0;
  int64_t false_positives = 0;
  int64_t false_negatives = 0;
  int64_t true_negatives = 0;

  /// All counted segments.
  int64_t total() const {
    return true_positives + false_positives + false_negatives + true_negatives;
  }
};

/// Precision and recall, as fractions in [0, 1].
struct PrecisionRecall {
  double precision = 1.0;
  double recall = 1.0;
};

/// Positive class: TP / (TP + FP) and TP / (TP + FN), each 1.0 on a zero denominator.
PrecisionRecall PositiveClassScores(const ConfusionCounts& counts);
/// Negative class: TN / (TN + FN) and TN / (TN + FP), each 1.0 on a zero denominator.
PrecisionRecall NegativeClassScores(const ConfusionCounts& counts);
/// WEKA's weighted average of both classes by support (1.0 for both when there are no rows).
PrecisionRecall ClassWeightedScores(const ConfusionCounts& counts);

/// One row of Table II.
struct LabelScores {
  ConfusionCounts counts;
  PrecisionRecall positive;  ///< the paper's Precision and Recall columns, positive class
  PrecisionRecall weighted;  ///< WEKA's class-weighted averages
};

/// Table II: six label rows and their column averages.
struct Table2 {
  std::array<LabelScores, kNumLabels> labels{};
  PrecisionRecall average_positive;  ///< mean over labels of the positive-class columns
  PrecisionRecall average_weighted;  ///< mean over labels of the weighted columns
  size_t segments = 0;               ///< rows scored
};

/// Counts one label's confusion over rows (truth[i] against probability[i] >= threshold).
ConfusionCounts CountConfusion(const std::vector<LabelTruth>& truth,
                               const std::vector<LabelProbabilities>& probabilities, int label);
/// Builds the table's scores and averages from six confusion matrices.
Table2 Table2FromCounts(const std::array<ConfusionCounts, kNumLabels>& counts);
/// Scores predictions against truth, one entry per segment. Errors when the sizes differ, when
/// there are no segments or when a probability is not finite.
Result<Table2> ComputeTable2(const std::vector<LabelTruth>& truth,
                             const std::vector<LabelProbabilities>& probabilities);

/// A fixed-width table in percent with one decimal: label, precision, recall, weighted
/// precision, weighted recall, then the "Average" row.
std::string FormatTable2(const Table2& table);
/// {"threshold", "segments", "labels": [{"label", "tp", "fp", "fn", "tn", "precision", "recall",
/// "weighted_precision", "weighted_recall"} x 6], "average": {...}}; values are fractions.
nlohmann::json Table2ToJson(const Table2& table);

}  // namespace affmap
