#include "binary_logistic.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace affmap::logreg {
namespace {

constexpr double kArmijoSlope = 1e-4;
constexpr int kMaxStepHalvings = 40;
constexpr double kRoundingRelative = 1e-13;

/// log(1 + e^eta) without overflow.
double Softplus(double eta) { return std::max(eta, 0.0) + std::log1p(std::exp(-std::abs(eta))); }

/// The penalised problem on the design [1 | z]: parameters theta = [intercept; weights].
struct Problem {
  Eigen::MatrixXd design;
  Eigen::VectorXd targets;
  Eigen::VectorXd sample_weights;
  double l2 = 0.0;

  double Objective(const Eigen::VectorXd& theta) const {
    const Eigen::VectorXd eta = design * theta;
    double loss = 0.0;
    for (Eigen::Index i = 0; i < eta.size(); ++i) {
      loss += sample_weights(i) * (Softplus(eta(i)) - targets(i) * eta(i));
    }
    return loss + 0.5 * l2 * theta.tail(theta.size() - 1).squaredNorm();
  }

  Eigen::VectorXd Probabilities(const Eigen::VectorXd& theta) const {
    return (design * theta).unaryExpr([](double eta) { return Sigmoid(eta); });
  }

  Eigen::VectorXd Gradient(const Eigen::VectorXd& theta, const Eigen::VectorXd& p) const {
    Eigen::VectorXd gradient =
        design.transpose() * (sample_weights.array() * (p - targets).array()).matrix();
    gradient.tail(theta.size() - 1) += l2 * theta.tail(theta.size() - 1);
    return gradient;
  }

  Eigen::MatrixXd Hessian(const Eigen::VectorXd& p) const {
    const Eigen::VectorXd curvature = sample_weights.array() * p.array() * (1.0 - p.array());
    Eigen::MatrixXd hessian = design.transpose() * curvature.asDiagonal() * design;
    hessian.diagonal().tail(hessian.rows() - 1).array() += l2;
    return hessian;
  }
};

/// Per row: the class-balancing weight when asked for (and both classes occur), the positives'
/// times options.positive_weight.
Eigen::VectorXd SampleWeights(const Eigen::VectorXd& targets, const FitOptions& options) {
  const double rows = static_cast<double>(targets.size());
  const double positives = targets.sum();
  double positive_weight = options.positive_weight, negative_weight = 1.0;
  if (options.balance_classes && positives > 0 && positives < rows) {
    positive_weight *= rows / (2.0 * positives);
    negative_weight = rows / (2.0 * (rows - positives));
  }
  return targets.unaryExpr([&](double y) { return y > 0.5 ? positive_weight : negative_weight; });
}

/// Solves hessian * step = -gradient; adds a small ridge when the Hessian is (nearly) singular.
Eigen::VectorXd NewtonStep(const Eigen::MatrixXd& hessian, const Eigen::VectorXd& gradient) {
  Eigen::LDLT<Eigen::MatrixXd> solver(hessian);
  Eigen::VectorXd step = solver.solve(-gradient);
  if (solver.info() == Eigen::Success && solver.isPositive() && step.allFinite()) return step;
  const double jitter = 1e-10 * (1.0 + hessian.diagonal().cwiseAbs().sum());
  Eigen::MatrixXd damped = hessian;
  damped.diagonal().array() += jitter;
  step = Eigen::LDLT<Eigen::MatrixXd>(damped).solve(-gradient);
  return step.allFinite() ? step : Eigen::VectorXd(-gradient);
}

/// Halves the step until the objective decreases enough; false when no step helps.
bool LineSearch(const Problem& problem, const Eigen::VectorXd& gradient,
                const Eigen::VectorXd& step, Eigen::VectorXd* theta) {
  const double start = problem.Objective(*theta);
  const double slope = gradient.dot(step);
  double scale = 1.0;
  for (int halving = 0; halving < kMaxStepHalvings; ++halving, scale *= 0.5) {
    const Eigen::VectorXd candidate = *theta + scale * step;
    const double value = problem.Objective(candidate);
    if (value <= start + kArmijoSlope * scale * slope) {
      *theta = candidate;
      return true;
    }
    // At the optimum the decrease drowns in rounding: accept a step that shrinks the gradient.
    const bool within_rounding = value <= start + kRoundingRelative * (1.0 + std::abs(start));
    if (within_rounding &&
        problem.Gradient(candidate, problem.Probabilities(candidate)).norm() < gradient.norm()) {
      *theta = candidate;
      return true;
    }
  }
  return false;
}

BinaryFit ConstantLabelFit(const Eigen::VectorXd& targets, Eigen::Index cols) {
  const double positives = targets.sum();
  const double negatives = static_cast<double>(targets.size()) - positives;
  BinaryFit fit;
  fit.intercept = std::log((positives + 0.5) / (negatives + 0.5));
  fit.weights = Eigen::VectorXd::Zero(cols);
  fit.converged = true;
  return fit;
}

Problem MakeProblem(const Eigen::MatrixXd& standardized, const Eigen::VectorXd& targets,
                    const FitOptions& options) {
  Problem problem;
  problem.design.resize(standardized.rows(), standardized.cols() + 1);
  problem.design.col(0).setOnes();
  problem.design.rightCols(standardized.cols()) = standardized;
  problem.targets = targets;
  problem.sample_weights = SampleWeights(targets, options);
  problem.l2 = options.l2;
  return problem;
}

}  // namespace

double Sigmoid(double eta) {
  if (eta >= 0) return 1.0 / (1.0 + std::exp(-eta));
  const double e = std::exp(eta);
  return e / (1.0 + e);
}

BinaryFit FitBinaryLogistic(const Eigen::MatrixXd& standardized, const Eigen::VectorXd& targets,
                            const FitOptions& options) {
  const double positives = targets.sum();
  if (positives == 0 || positives == static_cast<double>(targets.size())) {
    return ConstantLabelFit(targets, standardized.cols());
  }
  const Problem problem = MakeProblem(standardized, targets, options);
  const double tolerance = options.gradient_tolerance * problem.sample_weights.sum();
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(standardized.cols() + 1);
  theta(0) = std::log(positives / (static_cast<double>(targets.size()) - positives));
  BinaryFit fit;
  for (;;) {
    const Eigen::VectorXd p = problem.Probabilities(theta);
    const Eigen::VectorXd gradient = problem.Gradient(theta, p);
    fit.converged = gradient.norm() <= tolerance;
    if (fit.converged || fit.iterations >= options.max_iterations) break;
    const Eigen::VectorXd step = NewtonStep(problem.Hessian(p), gradient);
    if (!LineSearch(problem, gradient, step, &theta)) break;
    ++fit.iterations;
  }
  fit.intercept = theta(0);
  fit.weights = theta.tail(standardized.cols());
  return fit;
}

}  // namespace affmap::logreg
