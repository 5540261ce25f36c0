// One regression tree of a boosted ensemble: grown on binned features from gradients and
// hessians of the logistic loss, evaluated on raw feature values.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "feature_bins.h"

namespace affmap::gbt {

/// A node: a split "feature <= threshold goes left" or, when feature < 0, a leaf with a value.
struct TreeNode {
  int feature = -1;
  float threshold = 0.0f;
  int left = -1;
  int right = -1;
  float value = 0.0f;  ///< the leaf's additive score (log-odds), already scaled by the rate
                       ///< (and divided by the number of bags, BoostOptions::bags)
};

/// A tree as a node array; node 0 is the root.
struct RegressionTree {
  std::vector<TreeNode> nodes;

  /// The leaf value reached by one row of raw features.
  float Evaluate(const float* row, Eigen::Index stride) const;
};

/// How trees are grown.
struct TreeOptions {
  /// Chosen on the generated scenes alone (README, "The boosted trees' depth").
  int max_depth = 7;
  double l2 = 1.0;                 ///< lambda added to the hessian sum of a leaf
  double min_child_hessian = 1.0;  ///< smallest hessian sum a child may have
  double min_split_gain = 0.0;     ///< smallest loss reduction a split must bring
  double learning_rate = 0.1;      ///< shrinks every leaf value
};

/// The training state a tree is grown from: binned features (rows x cols), the loss's
/// gradient and hessian per row, the rows and columns this tree may use.
struct TreeTrainingData {
  const BinMatrix* bins = nullptr;
  const FeatureBins* edges = nullptr;
  const std::vector<double>* gradients = nullptr;
  const std::vector<double>* hessians = nullptr;
  std::vector<int> rows;
  std::vector<int> columns;
  /// Per feature: +1 the tree's value may only rise with it, -1 only fall, 0 free. nullptr or
  /// empty: all free.
  const std::vector<int8_t>* monotone = nullptr;
};

/// Grows one tree depth-first, choosing at each node the split of largest second-order gain
/// among those data.monotone allows: a split on a constrained feature must order its children's
/// weights that way, and every leaf below it then stays on its side of their midpoint, so the
/// tree's value is monotone in that feature.
RegressionTree GrowTree(const TreeTrainingData& data, const TreeOptions& options);

}  // namespace affmap::gbt
