#include "standardizer.h"

namespace affmap::logreg {

Standardizer Standardizer::Fit(const Eigen::MatrixXd& features) {
  Standardizer standardizer;
  const double rows = static_cast<double>(features.rows());
  standardizer.mean = features.colwise().mean().transpose();
  standardizer.std.resize(features.cols());
  for (Eigen::Index col = 0; col < features.cols(); ++col) {
    const auto column = features.col(col);
    // Exactly equal values are constant; their rounding residue must not be blown up to O(1).
    if (column.maxCoeff() == column.minCoeff()) {
      standardizer.std(col) = 1.0;
      continue;
    }
    const double variance = (column.array() - standardizer.mean(col)).square().sum() / rows;
    standardizer.std(col) = variance > 0 ? std::sqrt(variance) : 1.0;
  }
  return standardizer;
}

Eigen::MatrixXd Standardizer::Apply(const Eigen::MatrixXd& features) const {
  return (features.rowwise() - mean.transpose()).array().rowwise() / std.transpose().array();
}

}  // namespace affmap::logreg
