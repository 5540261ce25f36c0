// Prior shift: a model trained on scored rows mixed with train-only rows (generated scenes, say)
// predicts with the mix's label frequencies. Adding, per label, the log-odds of the scored rows'
// frequency minus that of the mix's moves its prior to the scored rows' and leaves what the
// features say unchanged (Bayes' rule with the class-conditional densities held fixed). This
// assumes the classifier's own prior is the mix's frequency, so it does not fit a classifier
// that balances its classes (the logistic regression's balance_classes).
#pragma once

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/labels.h"
#include "core/status.h"

namespace affmap {

/// Per label, the log-odds added to the classifier's before the probability is taken.
using LogOddsOffsets = std::array<double, kNumLabels>;

/// How a model trained on scored and train-only rows sets its prior.
enum class PriorSource {
  kTrainingRows,  ///< "training": the classifier's own, the frequencies of every row it trained on
  kScoredRows,    ///< "scored": shifted to the frequencies of the scored rows (group >= 0) alone
};

/// The source a name ("training" or "scored") means; kInvalidArgument "prior must be training
/// or scored, not 'NAME'" for another name.
Result<PriorSource> PriorSourceFromName(std::string_view name);
/// The name of a source: "training" or "scored".
std::string PriorSourceName(PriorSource source);
/// kInvalidValue when the source does not fit the classifier's training options: "scored" with
/// "balance_classes": true, whose prior is one half and not the mix's.
Status CheckPriorSourceFits(PriorSource source, const nlohmann::json& options);

/// The offsets that move a prior from all rows to the rows of a non-negative group (targets and
/// group_of_row have one entry per row). Frequencies are (positives + 0.5) / (rows + 1), so a
/// label no row has stays finite. All zero when every row is scored or none is.
LogOddsOffsets ScoredPriorOffsets(const std::vector<LabelTruth>& targets,
                                  const std::vector<int>& group_of_row);
/// The offsets a model trained on these rows predicts with: ScoredPriorOffsets for kScoredRows,
/// all zero for kTrainingRows.
LogOddsOffsets PriorOffsets(PriorSource source, const std::vector<LabelTruth>& targets,
                            const std::vector<int>& group_of_row);

/// The log-odds of p clamped to [1e-7, 1 - 1e-7], so that 0 and 1 give finite values.
double ClampedLogOdds(double p);
/// The probability of log-odds: 1 / (1 + exp(-log_odds)).
double Sigmoid(double log_odds);

/// Adds each non-zero offset to its label's log-odds in every row (in place). Those labels'
/// probabilities are first clamped to [1e-7, 1 - 1e-7], so that 0 and 1 move too; a label with
/// a zero offset is left exactly as it is.
void ApplyLogOddsOffsets(const LogOddsOffsets& offsets,
                         std::vector<LabelProbabilities>* probabilities);

}  // namespace affmap
