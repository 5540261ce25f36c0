#include "regression_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  double left_weight = 0.0, right_weight = 0.0;  ///< the children's leaf weights, within bounds
};

double Score(const GradientSums& sums, double l2) {
  return sums.gradient * sums.gradient / (sums.hessian + l2);
}

/// The range a node's leaf weights must stay in (monotone constraints narrow it).
struct WeightBounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();

  /// False while no constrained split above the node has narrowed the range.
  bool bounded() const { return std::isfinite(lower) || std::isfinite(upper); }
};

/// The loss-minimising leaf weight of sums (before the learning rate), within bounds.
double LeafWeight(const GradientSums& sums, double l2, const WeightBounds& bounds) {
  return std::clamp(-sums.gradient / (sums.hessian + l2), bounds.lower, bounds.upper);
}

/// The loss reduction of a leaf of weight w over sums (Score when w is unclamped).
double ScoreAtWeight(const GradientSums& sums, double l2, double w) {
  return -(2.0 * sums.gradient * w + (sums.hessian + l2) * w * w);
}

/// Grows nodes of one tree; owns the scratch histogram.
class TreeGrower {
 public:
  TreeGrower(const TreeTrainingData& data, const TreeOptions& options)
      : data_(data), options_(options), histogram_(256) {}

  RegressionTree Grow() {
    std::vector<int> rows = data_.rows;
    GrowNode(rows, 0, WeightBounds{});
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

  /// The column's monotone sign: +1, -1, or 0 when free (or when no list covers it).
  int Constraint(int col) const {
    const std::vector<int8_t>* signs = data_.monotone;
    return signs != nullptr && static_cast<size_t>(col) < signs->size() ? (*signs)[col] : 0;
  }

  /// The best split of rows on one column that keeps the leaf weights within bounds and the
  /// column's constraint, kept in best when it beats it.
  void ScanColumn(const std::vector<int>& rows, int col, const GradientSums& total,
                  const WeightBounds& bounds, Split* best) {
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
    const double l2 = options_.l2;
    const int constraint = Constraint(col);
    // Without constraints the plain scores: the same splits, to the bit, as before constraints.
    const bool constrained = constraint != 0 || bounds.bounded();
    const double parent_score =
        constrained ? ScoreAtWeight(total, l2, LeafWeight(total, l2, bounds)) : Score(total, l2);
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
      if (!constrained) {
        const double gain = Score(left, l2) + Score(right, l2) - parent_score;
        if (gain > best->gain) *best = {col, bin, gain};
        continue;
      }
      const double left_w = LeafWeight(left, l2, bounds), right_w = LeafWeight(right, l2, bounds);
      if (constraint * (right_w - left_w) < 0) continue;
      const double gain =
          ScoreAtWeight(left, l2, left_w) + ScoreAtWeight(right, l2, right_w) - parent_score;
      if (gain > best->gain) *best = {col, bin, gain, left_w, right_w};
    }
  }

  Split FindSplit(const std::vector<int>& rows, const GradientSums& total,
                  const WeightBounds& bounds) {
    Split best;
    best.gain = std::max(options_.min_split_gain, 1e-12);
    for (int col : data_.columns) ScanColumn(rows, col, total, bounds, &best);
    return best;
  }

  int AddLeaf(const GradientSums& total, const WeightBounds& bounds) {
    TreeNode leaf;
    leaf.value = static_cast<float>(
        bounds.bounded()
            ? options_.learning_rate * LeafWeight(total, options_.l2, bounds)
            : -options_.learning_rate * total.gradient / (total.hessian + options_.l2));
    tree_.nodes.push_back(leaf);
    return static_cast<int>(tree_.nodes.size()) - 1;
  }

  /// Adds the subtree of rows at depth, its leaf weights within bounds, and returns its node
  /// index.
  int GrowNode(std::vector<int>& rows, int depth, const WeightBounds& bounds) {
    const GradientSums total = Sum(rows);
    if (depth >= options_.max_depth) return AddLeaf(total, bounds);
    const Split split = FindSplit(rows, total, bounds);
    if (split.feature < 0) return AddLeaf(total, bounds);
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
    // Under a monotone split every leaf of the left subtree stays on its side of the midpoint
    // of the two children's weights and every leaf of the right subtree on the other.
    WeightBounds left_bounds = bounds, right_bounds = bounds;
    const double middle_weight = 0.5 * (split.left_weight + split.right_weight);
    if (Constraint(split.feature) > 0) {
      left_bounds.upper = right_bounds.lower = middle_weight;
    } else if (Constraint(split.feature) < 0) {
      left_bounds.lower = right_bounds.upper = middle_weight;
    }
    const int left = GrowNode(left_rows, depth + 1, left_bounds);
    const int right = GrowNode(right_rows, depth + 1, right_bounds);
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
