// Prior shift: a model trained on scored rows mixed with train-only rows (generated scenes, say)
// predicts with the mix's label frequencies. Adding, per label, the log-odds of the scored rows'
// frequency minus that of the mix's moves its prior to the scored rows' and leaves what the
// features say unchanged (Bayes' rule with the class-conditional densities held fixed).
#pragma once

#include <array>
#include <vector>

#include "core/labels.h"

namespace affmap {

/// Per label, the log-odds added to the classifier's before the probability is taken.
using LogOddsOffsets = std::array<double, kNumLabels>;

/// How a model trained on scored and train-only rows sets its prior.
enum class PriorSource {
  kTrainingRows,  ///< the classifier's own: the frequencies of every row it trained on
  kScoredRows,    ///< shifted to the frequencies of the scored rows (group >= 0) alone
};

/// The offsets that move a prior from all rows to the rows of a non-negative group. Frequencies
/// are (positives + 0.5) / (rows + 1), so a label no row has stays finite. All zero when every
/// row is scored or none is.
LogOddsOffsets ScoredPriorOffsets(const std::vector<LabelTruth>& targets,
                                  const std::vector<int>& group_of_row);

/// Adds each label's offset to the log-odds of every probability (in place).
void ApplyLogOddsOffsets(const LogOddsOffsets& offsets,
                         std::vector<LabelProbabilities>* probabilities);

}  // namespace affmap
