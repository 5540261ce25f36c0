#include "learning/prior_correction.h"

#include <algorithm>
#include <cmath>

namespace affmap {
namespace {

/// Log-odds of a label's smoothed frequency: (positives + 0.5) / (rows + 1).
double SmoothedLogOdds(size_t positives, size_t rows) {
  const double frequency = (static_cast<double>(positives) + 0.5) / (static_cast<double>(rows) + 1);
  return std::log(frequency / (1 - frequency));
}

}  // namespace

LogOddsOffsets ScoredPriorOffsets(const std::vector<LabelTruth>& targets,
                                  const std::vector<int>& group_of_row) {
  LogOddsOffsets offsets{};
  const size_t rows = std::min(targets.size(), group_of_row.size());
  size_t scored_rows = 0;
  std::array<size_t, kNumLabels> positives{}, scored_positives{};
  for (size_t r = 0; r < rows; ++r) {
    const bool scored = group_of_row[r] >= 0;
    scored_rows += scored;
    for (int label = 0; label < kNumLabels; ++label) {
      positives[label] += targets[r][label];
      scored_positives[label] += scored && targets[r][label];
    }
  }
  if (scored_rows == 0 || scored_rows == rows) return offsets;
  for (int label = 0; label < kNumLabels; ++label) {
    offsets[label] = SmoothedLogOdds(scored_positives[label], scored_rows) -
                     SmoothedLogOdds(positives[label], rows);
  }
  return offsets;
}

void ApplyLogOddsOffsets(const LogOddsOffsets& offsets,
                         std::vector<LabelProbabilities>* probabilities) {
  if (std::all_of(offsets.begin(), offsets.end(), [](double o) { return o == 0; })) return;
  for (LabelProbabilities& row : *probabilities) {
    for (int label = 0; label < kNumLabels; ++label) {
      const double p = std::clamp(static_cast<double>(row[label]), 1e-7, 1 - 1e-7);
      const double log_odds = std::log(p / (1 - p)) + offsets[label];
      row[label] = static_cast<float>(1 / (1 + std::exp(-log_odds)));
    }
  }
}

}  // namespace affmap
