// Per-column standardisation: z = (x - mean) / std, fitted on the training rows.
#pragma once

#include <Eigen/Core>

namespace affmap::logreg {

/// Column means and standard deviations (population, divided by n); constant columns get std 1.
struct Standardizer {
  Eigen::VectorXd mean;
  Eigen::VectorXd std;

  /// Fits on rows x cols features (rows > 0).
  static Standardizer Fit(const Eigen::MatrixXd& features);
  /// The standardised copy of rows x cols features (cols must match the fit).
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& features) const;
};

}  // namespace affmap::logreg
