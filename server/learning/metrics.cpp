#include "learning/metrics.h"

#include <cmath>

namespace affmap {
namespace {

/// numerator / denominator, 1.0 when the denominator is zero (see metrics.h).
double RatioOrOne(int64_t numerator, int64_t denominator) {
  return denominator == 0 ? 1.0 : static_cast<double>(numerator) / static_cast<double>(denominator);
}

Status CheckPredictions(const std::vector<LabelTruth>& truth,
                        const std::vector<LabelProbabilities>& probabilities) {
  if (truth.size() != probabilities.size()) {
    return Status(ErrorCode::kInvalidArgument, std::to_string(truth.size()) + " truth rows but " +
                                                   std::to_string(probabilities.size()) +
                                                   " predicted rows");
  }
  if (truth.empty()) return Status(ErrorCode::kInvalidArgument, "no segments to score");
  for (size_t row = 0; row < probabilities.size(); ++row) {
    for (int label = 0; label < kNumLabels; ++label) {
      if (std::isfinite(probabilities[row][label])) continue;
      return Status(ErrorCode::kInvalidValue, "probability of row " + std::to_string(row) + ", " +
                                                  std::string(kLabelNames[label]) +
                                                  " is not finite");
    }
  }
  return Status::Ok();
}

}  // namespace

PrecisionRecall PositiveClassScores(const ConfusionCounts& c) {
  return {RatioOrOne(c.true_positives, c.true_positives + c.false_positives),
          RatioOrOne(c.true_positives, c.true_positives + c.false_negatives)};
}

PrecisionRecall NegativeClassScores(const ConfusionCounts& c) {
  return {RatioOrOne(c.true_negatives, c.true_negatives + c.false_negatives),
          RatioOrOne(c.true_negatives, c.true_negatives + c.false_positives)};
}

PrecisionRecall ClassWeightedScores(const ConfusionCounts& c) {
  const int64_t total = c.total();
  if (total == 0) return {};
  const double positive_share =
      static_cast<double>(c.true_positives + c.false_negatives) / static_cast<double>(total);
  const PrecisionRecall positive = PositiveClassScores(c);
  const PrecisionRecall negative = NegativeClassScores(c);
  return {positive_share * positive.precision + (1.0 - positive_share) * negative.precision,
          positive_share * positive.recall + (1.0 - positive_share) * negative.recall};
}

ConfusionCounts CountConfusion(const std::vector<LabelTruth>& truth,
                               const std::vector<LabelProbabilities>& probabilities, int label) {
  ConfusionCounts counts;
  for (size_t row = 0; row < truth.size() && row < probabilities.size(); ++row) {
    const bool predicted = probabilities[row][label] >= kDecisionThreshold;
    const bool actual = truth[row][label];
    if (predicted && actual) ++counts.true_positives;
    if (predicted && !actual) ++counts.false_positives;
    if (!predicted && actual) ++counts.false_negatives;
    if (!predicted && !actual) ++counts.true_negatives;
  }
  return counts;
}

Table2 Table2FromCounts(const std::array<ConfusionCounts, kNumLabels>& counts) {
  Table2 table;
  table.segments = static_cast<size_t>(counts[0].total());
  table.average_positive = {0.0, 0.0};
  table.average_weighted = {0.0, 0.0};
  for (int label = 0; label < kNumLabels; ++label) {
    LabelScores& row = table.labels[label];
    row.counts = counts[label];
    row.positive = PositiveClassScores(row.counts);
    row.weighted = ClassWeightedScores(row.counts);
    table.average_positive.precision += row.positive.precision / kNumLabels;
    table.average_positive.recall += row.positive.recall / kNumLabels;
    table.average_weighted.precision += row.weighted.precision / kNumLabels;
    table.average_weighted.recall += row.weighted.recall / kNumLabels;
  }
  return table;
}

Result<Table2> ComputeTable2(const std::vector<LabelTruth>& truth,
                             const std::vector<LabelProbabilities>& probabilities) {
  if (Status status = CheckPredictions(truth, probabilities); !status.ok()) return status;
  std::array<ConfusionCounts, kNumLabels> counts;
  for (int label = 0; label < kNumLabels; ++label) {
    counts[label] = CountConfusion(truth, probabilities, label);
  }
  return Table2FromCounts(counts);
}

}  // namespace affmap
