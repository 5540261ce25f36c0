// k-fold cross-validation grouped by scene: all segments of a scene fall in the same fold, so a
// model is never scored on a scene it has seen.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/labels.h"
#include "core/status.h"
#include "learning/metrics.h"
#include "learning/prior_shift.h"
#include "sdk/affmap_plugin.h"

namespace affmap {

/// The fold of rows that every fold trains on and none tests (rows of a negative group).
inline constexpr int kTrainOnlyFold = -1;

/// The fold (0 .. num_folds-1) of every row. Groups are whole: sorted by row count descending
/// (ties: smaller group id first), each goes to the fold with the fewest rows so far (ties:
/// lower fold index). Rows of a negative group get kTrainOnlyFold: they are in every fold's
/// training set and in no test set. Deterministic. Errors when num_folds < 2 or there are fewer
/// (non-negative) groups.
Result<std::vector<int>> AssignFoldsByGroup(const std::vector<int>& group_of_row, int num_folds);

/// What cross-validation returns.
struct CrossValidationResult {
  std::vector<LabelProbabilities> out_of_fold;  ///< per row, from the model that did not see it
                                                ///< (zeros for train-only rows)
  std::vector<int> fold_of_row;                 ///< AssignFoldsByGroup's output
  Table2 table;  ///< Table II over the out-of-fold output of every row but the train-only ones
};

/// Trains fresh classifier instances per fold (descriptor, options as their training options)
/// on the other folds and the train-only rows, and predicts the held-out fold. features is rows x
/// cols; targets and group_of_row (e.g. scene index, negative for train-only rows) have one entry
/// per row. With PriorSource::kScoredRows each fold's output is shifted to the label frequencies
/// of that fold's scored training rows (ScoredPriorOffsets), as the final model's would be.
/// With num_members K >= 2 each fold trains K members, one per train-only group -1 ... -K
/// (TrainOnlyGroupOfMember), and predicts their mean log-odds (TrainMembers, PredictMeanLogOdds);
/// train-only rows of groups below -K then train no member.
Result<CrossValidationResult> CrossValidate(
    const Eigen::MatrixXf& features, const std::vector<LabelTruth>& targets,
    const std::vector<int>& group_of_row, int num_folds, const affmap_plugin_descriptor* classifier,
    const nlohmann::json& options = nlohmann::json::object(),
    PriorSource prior = PriorSource::kTrainingRows, int num_members = 1);

}  // namespace affmap
