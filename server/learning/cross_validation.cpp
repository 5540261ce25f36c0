#include "learning/cross_validation.h"

#include "learning/ensemble.h"

namespace affmap {
namespace {

/// Row indices inside (or outside) one fold.
std::vector<Eigen::Index> RowsWhere(const std::vector<int>& fold_of_row, int fold, bool inside) {
  std::vector<Eigen::Index> rows;
  for (size_t row = 0; row < fold_of_row.size(); ++row) {
    if ((fold_of_row[row] == fold) == inside) rows.push_back(static_cast<Eigen::Index>(row));
  }
  return rows;
}

/// What one fold needs besides the rows.
struct FoldSetup {
  const affmap_plugin_descriptor* descriptor;
  const nlohmann::json& options;
  PriorSource prior;
  int num_members;
  int num_folds;
};

Status CheckSizes(const Eigen::MatrixXf& features, const std::vector<LabelTruth>& targets,
                  const std::vector<int>& group_of_row) {
  const auto rows = static_cast<size_t>(features.rows());
  if (targets.size() == rows && group_of_row.size() == rows) return Status::Ok();
  return Status(ErrorCode::kInvalidArgument, std::to_string(rows) + " feature rows, " +
                                                 std::to_string(targets.size()) + " targets and " +
                                                 std::to_string(group_of_row.size()) +
                                                 " group ids: one of each per row");
}

/// Trains every member on every fold but one and writes the held-out fold's probabilities (the
/// members' mean log-odds) into out_of_fold, shifted by the members' mean prior offsets.
Status RunFold(const Eigen::MatrixXf& features, const std::vector<LabelTruth>& targets,
               const std::vector<int>& group_of_row, const std::vector<int>& fold_of_row, int fold,
               const FoldSetup& setup, std::vector<LabelProbabilities>* out_of_fold) {
  const std::vector<Eigen::Index> train_rows = RowsWhere(fold_of_row, fold, false);
  const std::vector<Eigen::Index> test_rows = RowsWhere(fold_of_row, fold, true);
  Result<TrainedMembers> members =
      TrainMembers(features, targets, group_of_row, train_rows, setup.num_members, setup.descriptor,
                   setup.options, setup.prior);
  if (!members.ok()) {
    return Status(members.status().code(),
                  NumberedName("fold", fold, setup.num_folds) + ": " + members.status().message());
  }
  const Eigen::MatrixXf test_features = features(test_rows, Eigen::all);
  Result<std::vector<LabelProbabilities>> predicted =
      PredictMeanLogOdds(members->classifiers, test_features);
  if (!predicted.ok()) return predicted.status();
  ApplyLogOddsOffsets(members->offsets, &*predicted);
  for (size_t i = 0; i < test_rows.size(); ++i) {
    (*out_of_fold)[static_cast<size_t>(test_rows[i])] = (*predicted)[i];
  }
  return Status::Ok();
}

/// The truth and out-of-fold output of the rows that were tested.
Result<Table2> ScoreTestedRows(const std::vector<LabelTruth>& targets,
                               const CrossValidationResult& result) {
  std::vector<LabelTruth> truth;
  std::vector<LabelProbabilities> predicted;
  for (size_t row = 0; row < targets.size(); ++row) {
    if (result.fold_of_row[row] == kTrainOnlyFold) continue;
    truth.push_back(targets[row]);
    predicted.push_back(result.out_of_fold[row]);
  }
  return ComputeTable2(truth, predicted);
}

}  // namespace

Result<CrossValidationResult> CrossValidate(const Eigen::MatrixXf& features,
                                            const std::vector<LabelTruth>& targets,
                                            const std::vector<int>& group_of_row, int num_folds,
                                            const affmap_plugin_descriptor* classifier,
                                            const nlohmann::json& options, PriorSource prior,
                                            int num_members) {
  if (Status status = CheckSizes(features, targets, group_of_row); !status.ok()) return status;
  Result<std::vector<int>> folds = AssignFoldsByGroup(group_of_row, num_folds);
  if (!folds.ok()) return folds.status();
  CrossValidationResult result;
  result.fold_of_row = std::move(*folds);
  result.out_of_fold.assign(targets.size(), LabelProbabilities{});
  const FoldSetup setup{classifier, options, prior, num_members, num_folds};
  for (int fold = 0; fold < num_folds; ++fold) {
    Status status = RunFold(features, targets, group_of_row, result.fold_of_row, fold, setup,
                            &result.out_of_fold);
    if (!status.ok()) return status;
  }
  Result<Table2> table = ScoreTestedRows(targets, result);
  if (!table.ok()) return table.status();
  result.table = *table;
  return result;
}

}  // namespace affmap
