// A trained multi-label model: per label, an ensemble of gradient-boosted regression trees on
// the logistic loss (second-order boosting on quantile-binned features).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "regression_tree.h"

namespace affmap::gbt {

/// How every label's ensemble is trained.
struct BoostOptions {
  TreeOptions tree;
  int num_trees = 150;            ///< boosting rounds per label
  double row_subsample = 0.8;     ///< fraction of rows each tree sees, in (0, 1]
  double column_subsample = 0.8;  ///< fraction of features each tree may split on, in (0, 1]
  int max_bins = 64;              ///< split candidates per feature, in [2, 256]
  uint64_t seed = 1;              ///< sampling is deterministic for a seed
  /// Weight of a positive row against a negative one in the loss (and the prior): under 1
  /// trades recall for precision at the 0.5 threshold, over 1 the other way. Hessian sums
  /// (min_child_hessian) are then in weighted rows.
  double positive_weight = 1.0;
  /// Independent ensembles per label (sampling seeds seed, seed + 1, ...) whose log-odds are
  /// averaged: their trees are kept side by side with every leaf divided by the count. More
  /// bags cost training time and model size in proportion and remove most of the seed's spread.
  int bags = 1;
  /// Per label, per feature: +1 the label's log-odds may only rise with the feature, -1 only
  /// fall, 0 free. Empty: no constraints; otherwise one list per label of one sign per feature
  /// (the plugin checks this with CheckMonotoneShape before training).
  std::vector<std::vector<int8_t>> monotone;
};

/// One label: the prior log-odds plus the trees' sum is the label's log-odds.
struct LabelEnsemble {
  double base_score = 0.0;
  std::vector<RegressionTree> trees;
  size_t positives = 0;  ///< training rows with target 1
};

/// Everything predict needs, plus how it was trained.
struct Model {
  size_t num_features = 0;
  std::vector<LabelEnsemble> labels;
  BoostOptions options;
  size_t training_rows = 0;
};

/// Rows x num_labels 0/1 targets.
using TargetMatrix = Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

/// Fits every label on rows x cols features (rows > 0) and their targets.
Model TrainModel(const Eigen::MatrixXf& features, const TargetMatrix& targets,
                 const BoostOptions& options);
/// Rows x num_labels probabilities for rows x num_features features.
Eigen::MatrixXf PredictProbabilities(const Model& model, const Eigen::MatrixXf& features);

}  // namespace affmap::gbt
