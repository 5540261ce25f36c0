#include "learning/cross_validation.h"

#include "learning/classifier.h"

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

/// The entries of values at rows, in their order.
template <typename T>
std::vector<T> Select(const std::vector<T>& values, const std::vector<Eigen::Index>& rows) {
  std::vector<T> selected;
  selected.reserve(rows.size());
  for (Eigen::Index row : rows) selected.push_back(values[static_cast<size_t>(row)]);
  return selected;
}

/// What one fold needs besides the rows.
struct FoldSetup {
  const affmap_plugin_descriptor* descriptor;
  const nlohmann::json& options;
  PriorSource prior;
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

/// Trains on every fold but one and writes the held-out fold's probabilities into out_of_fold,
/// shifted by the training rows' offsets when setup.prior is kScoredRows.
Status RunFold(const Eigen::MatrixXf& features, const std::vector<LabelTruth>& targets,
               const std::vector<int>& group_of_row, const std::vector<int>& fold_of_row, int fold,
               const FoldSetup& setup, std::vector<LabelProbabilities>* out_of_fold) {
  Result<Classifier> classifier = Classifier::Create(setup.descriptor);
  if (!classifier.ok()) return classifier.status();
  const std::vector<Eigen::Index> train_rows = RowsWhere(fold_of_row, fold, false);
  const std::vector<Eigen::Index> test_rows = RowsWhere(fold_of_row, fold, true);
  const Eigen::MatrixXf train_features = features(train_rows, Eigen::all);
  const std::vector<LabelTruth> train_targets = Select(targets, train_rows);
  Status trained = classifier->Train(train_features, train_targets, setup.options);
  if (!trained.ok()) {
    return Status(trained.code(), "fold " + std::to_string(fold) + ": " + trained.message());
  }
  const Eigen::MatrixXf test_features = features(test_rows, Eigen::all);
  Result<std::vector<LabelProbabilities>> predicted = classifier->Predict(test_features);
  if (!predicted.ok()) return predicted.status();
  ApplyLogOddsOffsets(PriorOffsets(setup.prior, train_targets, Select(group_of_row, train_rows)),
                      &*predicted);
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
                                            const nlohmann::json& options, PriorSource prior) {
  if (Status status = CheckSizes(features, targets, group_of_row); !status.ok()) return status;
  Result<std::vector<int>> folds = AssignFoldsByGroup(group_of_row, num_folds);
  if (!folds.ok()) return folds.status();
  CrossValidationResult result;
  result.fold_of_row = std::move(*folds);
  result.out_of_fold.assign(targets.size(), LabelProbabilities{});
  for (int fold = 0; fold < num_folds; ++fold) {
    Status status = RunFold(features, targets, group_of_row, result.fold_of_row, fold,
                            FoldSetup{classifier, options, prior}, &result.out_of_fold);
    if (!status.ok()) return status;
  }
  Result<Table2> table = ScoreTestedRows(targets, result);
  if (!table.ok()) return table.status();
  result.table = *table;
  return result;
}

}  // namespace affmap
