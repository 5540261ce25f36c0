// One label's L2-regularised logistic regression, fitted by Newton's method (IRLS).
#pragma once

#include <Eigen/Core>

#include "logreg_options.h"

namespace affmap::logreg {

/// A fitted p(y = 1 | z) = sigmoid(intercept + weights . z) on standardised features z.
struct BinaryFit {
  double intercept = 0.0;
  Eigen::VectorXd weights;
  int iterations = 0;      ///< Newton steps taken
  bool converged = false;  ///< the gradient condition held within the tolerance
};

/// The logistic function, without overflow for any finite eta.
double Sigmoid(double eta);

/// Minimises sum_i c_i * (log(1 + e^eta_i) - y_i * eta_i) + l2 / 2 * |weights|^2 with
/// eta = intercept + weights . z, c_i = 1 (or class-balanced weights), the positives' c_i times
/// options.positive_weight. A constant label has no finite optimum whatever the weights; it gets
/// zero weights and the intercept log((k + 1/2) / (n - k + 1/2)).
/// standardized is rows x cols (rows > 0), targets holds rows 0/1 values.
BinaryFit FitBinaryLogistic(const Eigen::MatrixXd& standardized, const Eigen::VectorXd& targets,
                            const FitOptions& options);

}  // namespace affmap::logreg
