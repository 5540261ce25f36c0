#include "regression_tree.h"

#include <algorithm>

namespace affmap::gbt {
namespace {

/// Gradient and hessian sums of a set of rows.
struct GradientSums {
  double gradient = 0.0;
  double hessian = 0.0;
  int rows = 0;
};

/// The best split found for a node.
struct Split {
  int feature = -1;
  int bin = -1;  ///< rows with bin <= this go left
  double gain = 0.0;
};

double Score(const GradientSums& sums, double l2) {
  return sums.gradient * sums.gradient / (sums.hessian + l2);
}

/// Grows nodes of one tree; owns the scratch histogram.
class TreeGrower {
 public:
  TreeGrower(const TreeTrainingData& data, const TreeOptions& options)
      : data_(data), options_(options), histogram_(256) {}

  RegressionTree Grow() {
    std::vector<int> rows = data_.rows;
    GrowNode(rows, 0);
    return std::move(tree_);
  }

 private:
  GradientSums Sum(const std::vector<int>& rows) const {
    GradientSums sums;
    for (int row : rows) {
      sums.gradient += (*data_.gradients)[row];
      sums.hessian += (*data_.hessians)[row];
      ++sums.rows;
    }
    return sums;
  }

  /// The best split of rows on one column, kept in best when it beats it.
  void ScanColumn(const std::vector<int>& rows, int col, const GradientSums& total, Split* best) {
    const int num_bins = data_.edges->num_bins(col);
    if (num_bins < 2) return;
    std::fill(histogram_.begin(), histogram_.begin() + num_bins, GradientSums{});
    const uint8_t* column = data_.bins->col(col).data();
    for (int row : rows) {
      GradientSums& cell = histogram_[column[row]];
      cell.gradient += (*data_.gradients)[row];
      cell.hessian += (*data_.hessians)[row];
      ++cell.rows;
    }
    const double parent_score = Score(total, options_.l2);
    GradientSums left;
    for (int bin = 0; bin + 1 < num_bins; ++bin) {
      left.gradient += histogram_[bin].gradient;
      left.hessian += histogram_[bin].hessian;
      left.rows += histogram_[bin].rows;
      const GradientSums right{total.gradient - left.gradient, total.hessian - left.hessian,
                               total.rows - left.rows};
      // An empty side would get the leaf 0 / 0 when l2 and min_child_hessian are 0.
      if (left.rows == 0 || left.hessian < options_.min_child_hessian) continue;
      if (right.rows == 0 || right.hessian < options_.min_child_hessian) break;
      const double gain = Score(left, options_.l2) + Score(right, options_.l2) - parent_score;
      if (gain > best->gain) *best = {col, bin, gain};
    }
  }

  Split FindSplit(const std::vector<int>& rows, const GradientSums& total) {
    Split best;
    best.gain = std::max(options_.min_split_gain, 1e-12);
    for (int col : data_.columns) ScanColumn(rows, col, total, &best);
    return best;
  }

  int AddLeaf(const GradientSums& total) {
    TreeNode leaf;
    leaf.value = static_cast<float>(-options_.learning_rate * total.gradient /
                                    (total.hessian + options_.l2));
    tree_.nodes.push_back(leaf);
    return static_cast<int>(tree_.nodes.size()) - 1;
  }

  /// Adds the subtree of rows at depth and returns its node index.
  int GrowNode(std::vector<int>& rows, int depth) {
    const GradientSums total = Sum(rows);
    if (depth >= options_.max_depth) return AddLeaf(total);
    const Split split = FindSplit(rows, total);
    if (split.feature < 0) return AddLeaf(total);
    const int index = static_cast<int>(tree_.nodes.size());
    tree_.nodes.push_back(
        {split.feature, data_.edges->edges_per_feature[split.feature][split.bin], -1, -1, 0.0f});
    const uint8_t* column = data_.bins->col(split.feature).data();
    const auto middle = std::stable_partition(rows.begin(), rows.end(),
                                              [&](int row) { return column[row] <= split.bin; });
    std::vector<int> left_rows(rows.begin(), middle);
    std::vector<int> right_rows(middle, rows.end());
    rows.clear();
    rows.shrink_to_fit();
    const int left = GrowNode(left_rows, depth + 1);
    const int right = GrowNode(right_rows, depth + 1);
    tree_.nodes[index].left = left;
    tree_.nodes[index].right = right;
    return index;
  }

  const TreeTrainingData& data_;
  const TreeOptions& options_;
  std::vector<GradientSums> histogram_;
  RegressionTree tree_;
};

}  // namespace

float RegressionTree::Evaluate(const float* row, Eigen::Index stride) const {
  int index = 0;
  while (nodes[index].feature >= 0) {
    const TreeNode& node = nodes[index];
    index = row[node.feature * stride] <= node.threshold ? node.left : node.right;
  }
  return nodes[index].value;
}

RegressionTree GrowTree(const TreeTrainingData& data, const TreeOptions& options) {
  return TreeGrower(data, options).Grow();
}

}  // namespace affmap::gbt
