#include "boosted_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "feature_bins.h"

namespace affmap::gbt {
namespace {

constexpr double kMinHessian = 1e-6;
constexpr double kPriorClamp = 1e-4;

double Sigmoid(double value) { return 1.0 / (1.0 + std::exp(-value)); }

/// Where row's first feature lies in column-major features (NULL without features: the trees
/// are then single leaves and read nothing).
const float* RowStart(const Eigen::MatrixXf& features, Eigen::Index row) {
  return features.cols() > 0 ? features.data() + row : nullptr;
}

/// The log-odds of the positive share of target, the positives weighted by positive_weight,
/// clamped away from 0 and 1 (a label of one class gets the clamp whatever the weight).
double PriorLogOdds(const TargetMatrix& targets, Eigen::Index label, double positive_weight,
                    size_t* positives) {
  *positives = static_cast<size_t>(targets.col(label).cast<int>().sum());
  const double weighted_positives = positive_weight * static_cast<double>(*positives);
  const double negatives = static_cast<double>(targets.rows() - *positives);
  const double share = std::clamp(weighted_positives / (weighted_positives + negatives),
                                  kPriorClamp, 1.0 - kPriorClamp);
  return std::log(share / (1.0 - share));
}

/// Draws the rows and columns one tree may use.
class TreeSampler {
 public:
  TreeSampler(const BoostOptions& options, uint64_t seed, int rows, int cols)
      : options_(options), random_(seed), rows_(rows), all_columns_(cols) {
    std::iota(all_columns_.begin(), all_columns_.end(), 0);
  }

  void Draw(TreeTrainingData* data) {
    data->rows.clear();
    std::bernoulli_distribution keep(options_.row_subsample);
    for (int row = 0; row < rows_; ++row) {
      if (options_.row_subsample >= 1.0 || keep(random_)) data->rows.push_back(row);
    }
    if (data->rows.empty()) data->rows.push_back(static_cast<int>(random_() % rows_));
    std::shuffle(all_columns_.begin(), all_columns_.end(), random_);
    const auto take = std::min(
        all_columns_.size(), static_cast<size_t>(std::max(
                                 1.0, std::ceil(options_.column_subsample * all_columns_.size()))));
    data->columns.assign(all_columns_.begin(), all_columns_.begin() + take);
    std::sort(data->columns.begin(), data->columns.end());
  }

 private:
  const BoostOptions& options_;
  std::mt19937_64 random_;
  int rows_;
  std::vector<int> all_columns_;
};

LabelEnsemble TrainLabel(const Eigen::MatrixXf& features, const BinMatrix& bins,
                         const FeatureBins& edges, const TargetMatrix& targets, Eigen::Index label,
                         const BoostOptions& options) {
  LabelEnsemble ensemble;
  const double w = options.positive_weight;
  ensemble.base_score = PriorLogOdds(targets, label, w, &ensemble.positives);
  const auto rows = static_cast<int>(features.rows());
  std::vector<double> scores(rows, ensemble.base_score), gradients(rows), hessians(rows);
  TreeTrainingData data{&bins, &edges, &gradients, &hessians, {}, {}};
  if (static_cast<size_t>(label) < options.monotone.size()) {
    data.monotone = &options.monotone[label];
  }
  TreeSampler sampler(options, options.seed + 7919 * static_cast<uint64_t>(label), rows,
                      static_cast<int>(features.cols()));
  for (int round = 0; round < options.num_trees; ++round) {
    for (int row = 0; row < rows; ++row) {
      const double p = Sigmoid(scores[row]);
      const double weight = targets(row, label) != 0 ? w : 1.0;
      gradients[row] = weight * (p - targets(row, label));
      hessians[row] = weight * std::max(p * (1.0 - p), kMinHessian);
    }
    sampler.Draw(&data);
    ensemble.trees.push_back(GrowTree(data, options.tree));
    const RegressionTree& tree = ensemble.trees.back();
    for (int row = 0; row < rows; ++row) {
      scores[row] += tree.Evaluate(RowStart(features, row), features.rows());
    }
  }
  return ensemble;
}

/// options.bags ensembles of one label, one seed apart, as one ensemble: the same prior (it does
/// not depend on the seed) and every bag's trees with their leaves divided by the count, so
/// that the sum of the trees is the bags' mean log-odds.
LabelEnsemble TrainBaggedLabel(const Eigen::MatrixXf& features, const BinMatrix& bins,
                               const FeatureBins& edges, const TargetMatrix& targets,
                               Eigen::Index label, const BoostOptions& options) {
  LabelEnsemble bagged;
  BoostOptions bag_options = options;
  for (int bag = 0; bag < options.bags; ++bag) {
    bag_options.seed = options.seed + static_cast<uint64_t>(bag);
    LabelEnsemble one = TrainLabel(features, bins, edges, targets, label, bag_options);
    bagged.base_score = one.base_score;
    bagged.positives = one.positives;
    for (RegressionTree& tree : one.trees) {
      for (TreeNode& node : tree.nodes) node.value /= static_cast<float>(options.bags);
      bagged.trees.push_back(std::move(tree));
    }
  }
  return bagged;
}

}  // namespace

Model TrainModel(const Eigen::MatrixXf& features, const TargetMatrix& targets,
                 const BoostOptions& options) {
  Model model;
  model.options = options;
  model.num_features = static_cast<size_t>(features.cols());
  model.training_rows = static_cast<size_t>(features.rows());
  const FeatureBins edges = FeatureBins::Fit(features, options.max_bins);
  const BinMatrix bins = edges.Apply(features);
  for (Eigen::Index label = 0; label < targets.cols(); ++label) {
    model.labels.push_back(TrainBaggedLabel(features, bins, edges, targets, label, options));
  }
  return model;
}

Eigen::MatrixXf PredictProbabilities(const Model& model, const Eigen::MatrixXf& features) {
  Eigen::MatrixXf probabilities(features.rows(), static_cast<Eigen::Index>(model.labels.size()));
  // One column per row: the trees then read each row's features from a few neighbouring cache
  // lines instead of one line per feature.
  const Eigen::MatrixXf by_row = features.transpose();
  for (size_t label = 0; label < model.labels.size(); ++label) {
    const LabelEnsemble& ensemble = model.labels[label];
    for (Eigen::Index row = 0; row < features.rows(); ++row) {
      double score = ensemble.base_score;
      for (const RegressionTree& tree : ensemble.trees) {
        score += tree.Evaluate(by_row.col(row).data(), 1);
      }
      probabilities(row, static_cast<Eigen::Index>(label)) = static_cast<float>(Sigmoid(score));
    }
  }
  return probabilities;
}

}  // namespace affmap::gbt
