// The logistic regression plugin through its C ABI: the fitted optimum, standardisation,
// degenerate labels, options and input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "classifier_logreg/classifier_logreg.h"
#include "raw_classifier.h"

namespace affmap {
namespace {

using nlohmann::json;

double Sigmoid(double eta) { return 1.0 / (1.0 + std::exp(-eta)); }

/// The logistic regression plugin through its raw ABI.
class RawClassifier : public RawClassifierInstance {
 public:
  explicit RawClassifier(const char* config = "{}")
      : RawClassifierInstance(classifier_logreg_descriptor(), config) {}
};

TEST(LogregPluginTest, DescriptorIsAClassifierOfThisAbi) {
  const affmap_plugin_descriptor* descriptor = classifier_logreg_descriptor();
  ASSERT_NE(descriptor, nullptr);
  EXPECT_EQ(descriptor->abi_major, AFFMAP_ABI_MAJOR);
  EXPECT_EQ(descriptor->kind, AFFMAP_PLUGIN_CLASSIFIER);
  EXPECT_STREQ(descriptor->name, "classifier_logreg");
  ASSERT_NE(descriptor->classifier, nullptr);
}

// x = {-2, -1, 1, 2}, y = {0, 0, 1, 1}: mean 0, population std sqrt(2.5), z = x / sqrt(2.5).
// The data is symmetric under (z, y) -> (-z, 1 - y), so the intercept is 0 and the gradient
// condition for the weight w is
//   d/dw [sum_i log(1 + e^{w z_i}) - y_i w z_i + lambda / 2 w^2]
//     = lambda w - 2 * sum_{z in {z1, z2}} z (1 - sigmoid(w z)) = 0.
// The test solves it with its own 1-D Newton iteration.
double SymmetricCaseWeight(double lambda) {
  const double z1 = 1.0 / std::sqrt(2.5), z2 = 2.0 / std::sqrt(2.5);
  double w = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    double f = lambda * w, df = lambda;
    for (double z : {z1, z2}) {
      const double p = Sigmoid(w * z);
      f -= 2.0 * z * (1.0 - p);
      df += 2.0 * z * z * p * (1.0 - p);
    }
    w -= f / df;
  }
  return w;
}

TEST(LogregPluginTest, SymmetricFourPointCaseMatchesHandDerivedOptimum) {
  for (double lambda : {0.1, 1.0, 4.0}) {
    RawClassifier classifier;
    const std::string options = json{{"l2", lambda}}.dump();
    const json parameters =
        classifier.Train({-2, -1, 1, 2}, {0, 0, 1, 1}, 4, 1, 1, options.c_str());
    ASSERT_FALSE(parameters.is_null()) << classifier.error();
    const json& label = parameters["labels"][0];
    EXPECT_NEAR(label["intercept"].get<double>(), 0.0, 1e-9) << "lambda " << lambda;
    EXPECT_NEAR(label["weights"][0].get<double>(), SymmetricCaseWeight(lambda), 1e-7);
    EXPECT_TRUE(label["converged"].get<bool>());
    EXPECT_NEAR(parameters["standardization"]["std"][0].get<double>(), std::sqrt(2.5), 1e-12);
  }
}

TEST(LogregPluginTest, OptimumSatisfiesGradientConditionsAndPredictUsesIt) {
  // x = {0, 1, 2, 3}, y = {0, 1, 0, 1}, lambda = 0.5: mean 1.5, std sqrt(1.25). At the optimum
  //   sum_i (p_i - y_i) = 0                   (intercept, not penalised)
  //   sum_i z_i (p_i - y_i) + lambda w = 0    (weight)
  const std::vector<float> x = {0, 1, 2, 3};
  const std::vector<double> y = {0, 1, 0, 1};
  RawClassifier classifier;
  const json parameters = classifier.Train(x, {0, 1, 0, 1}, 4, 1, 1, R"({"l2": 0.5})");
  ASSERT_FALSE(parameters.is_null()) << classifier.error();
  const double mean = parameters["standardization"]["mean"][0];
  const double std = parameters["standardization"]["std"][0];
  EXPECT_DOUBLE_EQ(mean, 1.5);
  EXPECT_NEAR(std, std::sqrt(1.25), 1e-12);
  const double b = parameters["labels"][0]["intercept"];
  const double w = parameters["labels"][0]["weights"][0];
  EXPECT_GT(w, 0.0);
  double intercept_gradient = 0.0, weight_gradient = 0.5 * w;
  const std::vector<float> probabilities = classifier.Predict(x, 4, 1, 1);
  ASSERT_EQ(probabilities.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const double z = (x[i] - mean) / std;
    const double p = Sigmoid(b + w * z);
    intercept_gradient += p - y[i];
    weight_gradient += z * (p - y[i]);
    EXPECT_NEAR(probabilities[i], p, 1e-6);
  }
  EXPECT_NEAR(intercept_gradient, 0.0, 1e-8);
  EXPECT_NEAR(weight_gradient, 0.0, 1e-8);
}

TEST(LogregPluginTest, ConstantLabelsGiveFiniteBaseRateModels) {
  // Label 0 always true, label 1 always false: no finite optimum; expect zero weights and the
  // smoothed log-odds log((k + 1/2) / (n - k + 1/2)).
  RawClassifier classifier;
  const std::vector<float> x = {0, 1, 2, 3, 4, 5};
  const json parameters = classifier.Train(x, {1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0}, 6, 1, 2);
  ASSERT_FALSE(parameters.is_null()) << classifier.error();
  EXPECT_NEAR(parameters["labels"][0]["intercept"].get<double>(), std::log(6.5 / 0.5), 1e-12);
  EXPECT_NEAR(parameters["labels"][1]["intercept"].get<double>(), std::log(0.5 / 6.5), 1e-12);
  EXPECT_EQ(parameters["labels"][0]["weights"][0].get<double>(), 0.0);
  const std::vector<float> probabilities = classifier.Predict({-100, 100}, 2, 1, 2);
  ASSERT_EQ(probabilities.size(), 4u);
  for (size_t row = 0; row < 2; ++row) {
    EXPECT_TRUE(std::isfinite(probabilities[2 * row]) && std::isfinite(probabilities[2 * row + 1]));
    EXPECT_GT(probabilities[2 * row], 0.9f);
    EXPECT_LT(probabilities[2 * row + 1], 0.1f);
  }
}

TEST(LogregPluginTest, UnregularisedSeparableDataStaysFinite) {
  RawClassifier classifier;
  const json parameters =
      classifier.Train({-2, -1, 1, 2}, {0, 0, 1, 1}, 4, 1, 1, R"({"l2": 0, "max_iterations": 50})");
  ASSERT_FALSE(parameters.is_null()) << classifier.error();
  EXPECT_TRUE(std::isfinite(parameters["labels"][0]["weights"][0].get<double>()));
  const std::vector<float> probabilities = classifier.Predict({-1.5f, 1.5f}, 2, 1, 1);
  ASSERT_EQ(probabilities.size(), 2u);
  EXPECT_LT(probabilities[0], 0.01f);
  EXPECT_GT(probabilities[1], 0.99f);
}

TEST(LogregPluginTest, ConstantFeatureColumnGetsUnitStd) {
  RawClassifier classifier;
  const json parameters =
      classifier.Train({0.1f, -2, 0.1f, -1, 0.1f, 1, 0.1f, 2}, {0, 0, 1, 1}, 4, 2, 1);
  ASSERT_FALSE(parameters.is_null()) << classifier.error();
  EXPECT_EQ(parameters["standardization"]["std"][0].get<double>(), 1.0);
  EXPECT_NEAR(parameters["labels"][0]["weights"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(parameters["labels"][0]["weights"][1].get<double>(), SymmetricCaseWeight(1.0), 1e-7);
}

TEST(LogregPluginTest, BalancedClassesRaiseTheRareClassProbability) {
  // One positive in eight rows, not separable: balancing moves the intercept up.
  const std::vector<float> x = {0, 1, 2, 3, 4, 5, 6, 7};
  const std::vector<uint8_t> y = {0, 0, 0, 1, 0, 0, 0, 0};
  RawClassifier plain, balanced;
  const json p = plain.Train(x, y, 8, 1, 1);
  const json q = balanced.Train(x, y, 8, 1, 1, R"({"balance_classes": true})");
  ASSERT_FALSE(p.is_null() || q.is_null());
  EXPECT_GT(q["labels"][0]["intercept"].get<double>(), p["labels"][0]["intercept"].get<double>());
  EXPECT_TRUE(q["options"]["balance_classes"].get<bool>());
}

TEST(LogregPluginTest, PositiveWeightMovesTheInterceptToTheWeightedBaseRate) {
  // A constant feature standardises to 0, so only the intercept fits; it solves sum_i c_i (p - y_i)
  // = 0, so p = w k / (w k + n - k): one positive in four rows gives 1/4 unweighted and, with the
  // positive weighted 3, 3 / (3 + 3) = 1/2 (intercept 0).
  const std::vector<float> x = {5, 5, 5, 5};
  const std::vector<uint8_t> y = {0, 0, 0, 1};
  RawClassifier plain, weighted;
  const json p = plain.Train(x, y, 4, 1, 1);
  const json q = weighted.Train(x, y, 4, 1, 1, R"({"positive_weight": 3})");
  ASSERT_FALSE(p.is_null() || q.is_null()) << weighted.error();
  EXPECT_NEAR(p["labels"][0]["intercept"].get<double>(), std::log(1.0 / 3.0), 1e-7);
  EXPECT_NEAR(q["labels"][0]["intercept"].get<double>(), 0.0, 1e-7);
  EXPECT_EQ(q["options"]["positive_weight"], 3.0);
  EXPECT_TRUE(RawClassifier().Train(x, y, 4, 1, 1, R"({"positive_weight": 0})").is_null());
}

TEST(LogregPluginTest, RefusesNonFiniteFeaturesNamingRowAndColumn) {
  RawClassifier classifier;
  std::vector<float> x = {0, 0, 1, 1, 2, 2, 3, 3};
  x[2 * 2 + 1] = std::nanf("");
  EXPECT_TRUE(classifier.Train(x, {0, 1, 0, 1}, 4, 2, 1).is_null());
  EXPECT_NE(classifier.error().find("row 2, column 1 is NaN"), std::string::npos)
      << classifier.error();

  x[2 * 2 + 1] = 2;
  ASSERT_FALSE(classifier.Train(x, {0, 1, 0, 1}, 4, 2, 1).is_null());
  EXPECT_TRUE(classifier.Predict({1, INFINITY}, 1, 2, 1).empty());
  EXPECT_NE(classifier.error().find("row 0, column 1 is infinite"), std::string::npos)
      << classifier.error();
}

TEST(LogregPluginTest, RefusesBadArguments) {
  RawClassifier classifier;
  EXPECT_TRUE(classifier.Predict({1}, 1, 1, 1).empty());
  EXPECT_NE(classifier.error().find("no model"), std::string::npos);
  EXPECT_TRUE(classifier.Train({}, {}, 0, 1, 1).is_null());
  EXPECT_NE(classifier.error().find("no training rows"), std::string::npos);
  EXPECT_TRUE(classifier.Train({0, 1}, {0, 2}, 2, 1, 1).is_null());
  EXPECT_NE(classifier.error().find("target row 1"), std::string::npos);
  EXPECT_TRUE(classifier.Train({0, 1}, {0, 1}, 2, 1, 1, R"({"l2": -1})").is_null());
  EXPECT_NE(classifier.error().find("l2"), std::string::npos);
  EXPECT_TRUE(classifier.Train({0, 1}, {0, 1}, 2, 1, 1, R"({"lambda": 1})").is_null());
  EXPECT_NE(classifier.error().find("unknown option 'lambda'"), std::string::npos);
  EXPECT_TRUE(classifier.Train({0, 1}, {0, 1}, 2, 1, 1, "not json").is_null());
  ASSERT_FALSE(classifier.Train({0, 1}, {0, 1}, 2, 1, 1).is_null());
  EXPECT_TRUE(classifier.Predict({1, 2}, 1, 2, 1).empty());
  EXPECT_NE(classifier.error().find("takes 1 features"), std::string::npos);
  EXPECT_FALSE(RawClassifier(R"({"l2": "big"})").created());
}

TEST(LogregPluginTest, LoadedParametersPredictLikeTheTrainedModel) {
  RawClassifier trained;
  const std::vector<float> x = {0, 5, 1, 3, 2, 8, 3, 1, 4, 4};
  const json parameters = trained.Train(x, {0, 1, 1, 0, 0, 1, 1, 1, 1, 0}, 5, 2, 2);
  ASSERT_FALSE(parameters.is_null()) << trained.error();
  RawClassifier loaded;
  ASSERT_TRUE(loaded.Load(json::parse(parameters.dump()))) << loaded.error();
  EXPECT_EQ(loaded.Predict(x, 5, 2, 2), trained.Predict(x, 5, 2, 2));

  json broken = parameters;
  broken["standardization"]["std"][1] = 0.0;
  EXPECT_FALSE(loaded.Load(broken));
  EXPECT_NE(loaded.error().find("std"), std::string::npos);
  broken = parameters;
  broken["labels"][1]["weights"] = {1.0};
  EXPECT_FALSE(loaded.Load(broken));
  EXPECT_NE(loaded.error().find("labels[1].weights"), std::string::npos) << loaded.error();

  RawClassifier six_labels(R"({"num_labels": 6})");
  EXPECT_FALSE(six_labels.Load(parameters));
  EXPECT_NE(six_labels.error().find("host expects 6"), std::string::npos) << six_labels.error();
}

}  // namespace
}  // namespace affmap
