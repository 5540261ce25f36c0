// The gradient-boosted trees plugin through its C ABI: a hand-computed stump, a non-linear
// target a linear model cannot fit, model JSON round trips and hostile models, options and
// input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "classifier_gbt/classifier_gbt.h"
#include "classifier_logreg/classifier_logreg.h"
#include "raw_classifier.h"

namespace affmap {
namespace {

double Sigmoid(double eta) { return 1.0 / (1.0 + std::exp(-eta)); }

/// The boosted trees plugin through its raw ABI.
class RawGbt : public RawClassifierInstance {
 public:
  explicit RawGbt(const char* config = "{}")
      : RawClassifierInstance(classifier_gbt_descriptor(), config) {}
};

/// One tree of depth 1, unshrunk, unregularised, on every row and feature.
constexpr const char* kOneStump =
    R"({"num_trees": 1, "max_depth": 1, "learning_rate": 1, "l2": 0, "min_child_hessian": 0,
        "row_subsample": 1, "column_subsample": 1})";

/// Rows of two features near the corners of the unit square, labelled a XOR b.
struct XorData {
  std::vector<float> features;
  std::vector<uint8_t> targets;
  size_t rows = 0;
};

XorData MakeXor(size_t rows_per_corner, float jitter) {
  XorData data;
  for (size_t i = 0; i < rows_per_corner; ++i) {
    const float offset = jitter * (static_cast<float>(i % 7) / 6.0f - 0.5f);
    for (int corner = 0; corner < 4; ++corner) {
      const int a = corner & 1, b = corner >> 1;
      data.features.push_back(static_cast<float>(a) + offset);
      data.features.push_back(static_cast<float>(b) - offset);
      data.targets.push_back(static_cast<uint8_t>(a ^ b));
      ++data.rows;
    }
  }
  return data;
}

/// The share of rows whose probability falls on the side of 0.5 their target is on.
double Accuracy(const std::vector<float>& probabilities, const std::vector<uint8_t>& targets) {
  size_t right = 0;
  for (size_t i = 0; i < targets.size(); ++i) right += (probabilities[i] >= 0.5f) == targets[i];
  return static_cast<double>(right) / static_cast<double>(targets.size());
}

/// The refusal of training two rows of one feature with options; empty when trained.
std::string TrainingError(const char* options) {
  RawGbt classifier;
  return classifier.Train({0, 1}, {0, 1}, 2, 1, 1, options).is_null() ? classifier.error() : "";
}

TEST(GbtPluginTest, DescriptorIsAClassifierOfThisAbi) {
  const affmap_plugin_descriptor* descriptor = classifier_gbt_descriptor();
  ASSERT_NE(descriptor, nullptr);
  EXPECT_EQ(descriptor->abi_major, AFFMAP_ABI_MAJOR);
  EXPECT_EQ(descriptor->kind, AFFMAP_PLUGIN_CLASSIFIER);
  EXPECT_STREQ(descriptor->name, "classifier_gbt");
  ASSERT_NE(descriptor->classifier, nullptr);
}

// x = {0, 1, 2, 3}, y = {0, 0, 1, 1}. The prior share is 1/2, so the base score is 0, every
// p is 1/2, the gradients p - y are {1/2, 1/2, -1/2, -1/2} and the hessians p (1 - p) = 1/4.
// Gain G^2 / H per side: the split at 1.5 gives 1 / 0.5 + 1 / 0.5 = 4, at 0.5 only
// 0.25 / 0.25 + 0.25 / 0.75 = 4/3. The leaves are -G / H = -2 and +2.
TEST(GbtPluginTest, OneStumpMatchesTheHandComputedSplitAndLeaves) {
  RawGbt classifier;
  const json parameters = classifier.Train({0, 1, 2, 3}, {0, 0, 1, 1}, 4, 1, 1, kOneStump);
  ASSERT_FALSE(parameters.is_null()) << classifier.error();
  EXPECT_DOUBLE_EQ(parameters["labels"][0]["base_score"].get<double>(), 0.0);
  const json& tree = parameters["labels"][0]["trees"][0];
  EXPECT_EQ(tree["feature"], json({0, -1, -1}));
  EXPECT_FLOAT_EQ(tree["threshold"][0].get<float>(), 1.5f);
  EXPECT_FLOAT_EQ(tree["value"][1].get<float>(), -2.0f);
  EXPECT_FLOAT_EQ(tree["value"][2].get<float>(), 2.0f);
  const std::vector<float> p = classifier.Predict({1.4f, 1.6f}, 2, 1, 1);
  ASSERT_EQ(p.size(), 2u) << classifier.error();
  EXPECT_NEAR(p[0], Sigmoid(-2.0), 1e-6);
  EXPECT_NEAR(p[1], Sigmoid(2.0), 1e-6);
}

// The same stump with positive_weight 0.5. The weighted prior odds are 0.5 * 1/1, so the base
// score is ln 0.5 and every p is 1/3. Gradients: 1/3 for the negatives, 0.5 (1/3 - 1) = -1/3
// for the positives; hessians p (1 - p) = 2/9, halved to 1/9 for the positives. The split at
// 1.5 still wins (gain 1 + 2 = 3 against 0.75 at 0.5 and 1.2 at 2.5); its leaves are
// -(2/3) / (4/9) = -1.5 and (2/3) / (2/9) = +3.
TEST(GbtPluginTest, PositiveWeightScalesThePositivesInThePriorAndTheLoss) {
  RawGbt classifier;
  const std::string options = std::string(kOneStump).insert(1, R"("positive_weight": 0.5, )");
  const json parameters = classifier.Train({0, 1, 2, 3}, {0, 0, 1, 1}, 4, 1, 1, options.c_str());
  ASSERT_FALSE(parameters.is_null()) << classifier.error();
  EXPECT_NEAR(parameters["labels"][0]["base_score"].get<double>(), std::log(0.5), 1e-12);
  const json& tree = parameters["labels"][0]["trees"][0];
  EXPECT_EQ(tree["feature"], json({0, -1, -1}));
  EXPECT_FLOAT_EQ(tree["threshold"][0].get<float>(), 1.5f);
  EXPECT_FLOAT_EQ(tree["value"][1].get<float>(), -1.5f);
  EXPECT_FLOAT_EQ(tree["value"][2].get<float>(), 3.0f);
  EXPECT_EQ(parameters["options"]["positive_weight"], 0.5);
  const std::vector<float> p = classifier.Predict({1.4f, 1.6f}, 2, 1, 1);
  ASSERT_EQ(p.size(), 2u) << classifier.error();
  EXPECT_NEAR(p[0], Sigmoid(std::log(0.5) - 1.5), 1e-6);
  EXPECT_NEAR(p[1], Sigmoid(std::log(0.5) + 3.0), 1e-6);
}

// Three bags of five sampled trees from seed 4 are the mean log-odds of three models trained
// alone with seeds 4, 5 and 6: one ensemble of their 15 trees, every leaf divided by 3. The
// positive weight 0.5 makes the shared prior ln 0.5, so a prior summed over the bags shows.
TEST(GbtPluginTest, BagsAverageTheLogOddsOfModelsOneSeedApart) {
  const XorData data = MakeXor(20, 0.2f);
  const XorData test = MakeXor(5, 0.1f);
  const std::string common = R"({"num_trees": 5, "row_subsample": 0.5, "positive_weight": 0.5, )";
  std::vector<double> mean_log_odds(test.rows), seed_four_log_odds;
  for (int seed = 4; seed <= 6; ++seed) {
    RawGbt alone;
    const std::string options = common + R"("seed": )" + std::to_string(seed) + "}";
    ASSERT_FALSE(
        alone.Train(data.features, data.targets, data.rows, 2, 1, options.c_str()).is_null());
    const std::vector<float> p = alone.Predict(test.features, test.rows, 2, 1);
    ASSERT_EQ(p.size(), test.rows);
    for (size_t i = 0; i < p.size(); ++i) {
      const double log_odds = std::log(p[i] / (1 - p[i]));
      mean_log_odds[i] += log_odds / 3;
      if (seed == 4) seed_four_log_odds.push_back(log_odds);
    }
  }
  RawGbt bagged, loaded;
  const std::string options = common + R"("seed": 4, "bags": 3})";
  const json parameters =
      bagged.Train(data.features, data.targets, data.rows, 2, 1, options.c_str());
  ASSERT_FALSE(parameters.is_null()) << bagged.error();
  EXPECT_EQ(parameters["labels"][0]["trees"].size(), 15u);
  EXPECT_NEAR(parameters["labels"][0]["base_score"].get<double>(), std::log(0.5), 1e-12);
  EXPECT_EQ(parameters["options"]["bags"], 3);
  const std::vector<float> p = bagged.Predict(test.features, test.rows, 2, 1);
  ASSERT_EQ(p.size(), test.rows);
  double largest_seed_effect = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p[i], Sigmoid(mean_log_odds[i]), 1e-5) << i;
    largest_seed_effect =
        std::max(largest_seed_effect, std::abs(seed_four_log_odds[i] - mean_log_odds[i]));
  }
  EXPECT_GT(largest_seed_effect, 1e-3) << "the bags' seeds must differ";
  ASSERT_TRUE(loaded.Load(parameters)) << loaded.error();
  EXPECT_EQ(loaded.Predict(test.features, test.rows, 2, 1), p);
}

// The stump's data again, with the log-odds made to fall with x. Every split raises them from
// left to right: at 0.5 the leaves are -0.5 / 0.25 = -2 and 0.5 / 0.75 = +2/3, at 1.5 -2 and
// +2, at 2.5 -2/3 and +2. So none is allowed and the tree is one leaf of -G / H = 0.
TEST(GbtPluginTest, AFallingConstraintRefusesEveryRisingSplit) {
  RawGbt classifier;
  const std::string options = std::string(kOneStump).insert(1, R"("monotone": [[-1]], )");
  const json parameters = classifier.Train({0, 1, 2, 3}, {0, 0, 1, 1}, 4, 1, 1, options.c_str());
  ASSERT_FALSE(parameters.is_null()) << classifier.error();
  const json& tree = parameters["labels"][0]["trees"][0];
  EXPECT_EQ(tree["feature"], json({-1}));
  EXPECT_FLOAT_EQ(tree["value"][0].get<float>(), 0.0f);
  EXPECT_EQ(parameters["options"]["monotone"], json({{-1}}));
  const std::string rising = std::string(kOneStump).insert(1, R"("monotone": [[1]], )");
  const json allowed = classifier.Train({0, 1, 2, 3}, {0, 0, 1, 1}, 4, 1, 1, rising.c_str());
  ASSERT_FALSE(allowed.is_null()) << classifier.error();
  EXPECT_FLOAT_EQ(allowed["labels"][0]["trees"][0]["threshold"][0].get<float>(), 1.5f);
}

// A target true only in the middle of x: free trees rise and fall again; constrained to rise,
// the whole ensemble (deep trees, many rounds) never falls along x, while the second feature,
// left free, still shapes the fit.
TEST(GbtPluginTest, ARisingConstraintHoldsForTheWholeEnsemble) {
  std::vector<float> x;
  std::vector<uint8_t> y;
  for (int i = 0; i < 200; ++i) {
    const float a = static_cast<float>(i % 50) / 50.0f, b = static_cast<float>(i % 7) / 7.0f;
    x.insert(x.end(), {a, b});
    y.push_back(static_cast<uint8_t>(a > 0.3f && a < 0.7f && b > 0.2f));
  }
  std::vector<float> grid;
  for (int i = 0; i <= 100; ++i) grid.insert(grid.end(), {i / 100.0f, 0.5f});
  const auto falls = [](const std::vector<float>& p) {
    double largest = 0;
    for (size_t i = 1; i < p.size(); ++i) largest = std::max<double>(largest, p[i - 1] - p[i]);
    return largest;
  };
  const char* common = R"("num_trees": 60, "max_depth": 6, "row_subsample": 1)";
  RawGbt free_trees, rising;
  ASSERT_FALSE(
      free_trees.Train(x, y, 200, 2, 1, (std::string("{") + common + "}").c_str()).is_null());
  ASSERT_FALSE(rising
                   .Train(x, y, 200, 2, 1,
                          (std::string(R"({"monotone": [[1, 0]], )") + common + "}").c_str())
                   .is_null())
      << rising.error();
  EXPECT_GT(falls(free_trees.Predict(grid, 101, 2, 1)), 0.3);
  EXPECT_EQ(falls(rising.Predict(grid, 101, 2, 1)), 0.0);
  const std::vector<float> corners = rising.Predict({0.9f, 0.0f, 0.9f, 0.9f}, 2, 2, 1);
  EXPECT_LT(corners[0], corners[1]) << "the free feature b must still count";
  // Constrained to fall, the mirror image: it never rises along x.
  RawGbt falling, loaded;
  const json parameters = falling.Train(
      x, y, 200, 2, 1, (std::string(R"({"monotone": [[-1, 0]], )") + common + "}").c_str());
  ASSERT_FALSE(parameters.is_null()) << falling.error();
  std::vector<float> p = falling.Predict(grid, 101, 2, 1);
  std::reverse(p.begin(), p.end());
  EXPECT_EQ(falls(p), 0.0);
  ASSERT_TRUE(loaded.Load(parameters)) << loaded.error();
  EXPECT_EQ(loaded.Predict(grid, 101, 2, 1), falling.Predict(grid, 101, 2, 1));
}

TEST(GbtPluginTest, MonotoneConstraintsMustFitTheRows) {
  EXPECT_FALSE(RawGbt(R"({"monotone": [[2]]})").created());
  EXPECT_FALSE(RawGbt(R"({"monotone": [1, -1]})").created());
  EXPECT_EQ(TrainingError(R"({"monotone": [[1, 0]]})"),
            "monotone lists 2 features for label 0, the rows have 1");
  EXPECT_EQ(TrainingError(R"({"monotone": [[1], [0]]})"),
            "monotone lists 2 labels, the rows have 1");
  EXPECT_EQ(TrainingError(R"({"monotone": []})"), "");
}

TEST(GbtPluginTest, LearnsXorWhichTheLogisticRegressionCannot) {
  const XorData train = MakeXor(50, 0.2f);
  const XorData test = MakeXor(9, 0.15f);
  RawGbt trees;
  ASSERT_FALSE(trees.Train(train.features, train.targets, train.rows, 2, 1).is_null())
      << trees.error();
  EXPECT_EQ(Accuracy(trees.Predict(test.features, test.rows, 2, 1), test.targets), 1.0);
  RawClassifierInstance linear(classifier_logreg_descriptor(), "{}");
  ASSERT_FALSE(linear.Train(train.features, train.targets, train.rows, 2, 1).is_null());
  EXPECT_LE(Accuracy(linear.Predict(test.features, test.rows, 2, 1), test.targets), 0.75);
}

TEST(GbtPluginTest, LoadedModelPredictsExactlyAsTheTrainedOne) {
  const XorData data = MakeXor(30, 0.2f);
  RawGbt trained, loaded;
  const json parameters = trained.Train(data.features, data.targets, data.rows, 2, 1);
  ASSERT_TRUE(loaded.Load(parameters)) << loaded.error();
  EXPECT_EQ(trained.Predict(data.features, data.rows, 2, 1),
            loaded.Predict(data.features, data.rows, 2, 1));
  EXPECT_EQ(parameters["options"]["num_trees"], 150);
}

TEST(GbtPluginTest, TheSeedFixesTheSampling) {
  const XorData data = MakeXor(30, 0.2f);
  RawGbt a, b, c;
  const char* seed_one = R"({"num_trees": 5, "seed": 1})";
  EXPECT_EQ(a.Train(data.features, data.targets, data.rows, 2, 1, seed_one),
            b.Train(data.features, data.targets, data.rows, 2, 1, seed_one));
  EXPECT_NE(
      a.Train(data.features, data.targets, data.rows, 2, 1, seed_one),
      c.Train(data.features, data.targets, data.rows, 2, 1, R"({"num_trees": 5, "seed": 2})"));
}

/// A trained stump's parameters with one tree array entry replaced.
json StumpWith(const std::string& array, size_t node, const json& value) {
  RawGbt classifier;
  json parameters = classifier.Train({0, 1, 2, 3}, {0, 0, 1, 1}, 4, 1, 1, kOneStump);
  parameters["labels"][0]["trees"][0][array][node] = value;
  return parameters;
}

TEST(GbtPluginTest, HostileModelsAreRefusedWithTheOffendingNode) {
  RawGbt classifier;
  EXPECT_TRUE(classifier.Load(StumpWith("value", 1, -2.0)));
  EXPECT_FALSE(classifier.Load(StumpWith("left", 0, 0)));  // a cycle: evaluation would not end
  EXPECT_NE(classifier.error().find("node 0: left and right must index later nodes"),
            std::string::npos)
      << classifier.error();
  EXPECT_FALSE(classifier.Load(StumpWith("right", 0, 3)));    // past the end
  EXPECT_FALSE(classifier.Load(StumpWith("feature", 0, 1)));  // the model has one feature
  EXPECT_NE(classifier.error().find("feature must be -1 (leaf) or a feature index"),
            std::string::npos);
  EXPECT_FALSE(classifier.Load(StumpWith("threshold", 0, "x")));
  json short_array = StumpWith("value", 0, 0.0);
  short_array["labels"][0]["trees"][0]["value"].erase(2);
  EXPECT_FALSE(classifier.Load(short_array));
  EXPECT_NE(classifier.error().find("as long as the others"), std::string::npos);
  json other_kind = StumpWith("value", 0, 0.0);
  other_kind["model"] = "logistic_regression";
  EXPECT_FALSE(classifier.Load(other_kind));
}

TEST(GbtPluginTest, OptionsAreCheckedByName) {
  EXPECT_FALSE(RawGbt(R"({"num_trees": 0})").created());
  EXPECT_FALSE(RawGbt(R"({"row_subsample": 1.5})").created());
  EXPECT_FALSE(RawGbt(R"({"bogus": 1})").created());
  EXPECT_FALSE(RawGbt(R"({"positive_weight": 0})").created());
  EXPECT_FALSE(RawGbt(R"({"bags": 0})").created());
  EXPECT_FALSE(RawGbt(R"({"bags": 21})").created());
  EXPECT_EQ(TrainingError(R"({"max_depth": 13})"),
            "option max_depth must be an integer in [1, 12]");
  EXPECT_EQ(TrainingError(R"({"learning_rate": 0})"),
            "option learning_rate must be a finite number in (0, 1]");
}

// Without regularisation a split with an empty side would get the leaf 0 / 0: none is taken,
// every leaf stays finite and the model loads again.
TEST(GbtPluginTest, UnregularisedTreesStayFiniteAndLoad) {
  std::vector<float> x;
  std::vector<uint8_t> y;
  for (int i = 0; i < 40; ++i) {
    x.push_back(static_cast<float>((i * 37) % 41) / 41.0f);
    y.push_back(static_cast<uint8_t>((i * 37) % 41 > 13 && (i * 37) % 41 < 30));
  }
  RawGbt classifier;
  const json parameters = classifier.Train(
      x, y, 40, 1, 1,
      R"({"num_trees": 20, "max_depth": 5, "l2": 0, "min_child_hessian": 0, "row_subsample": 1})");
  ASSERT_FALSE(parameters.is_null()) << classifier.error();
  for (float p : classifier.Predict(x, 40, 1, 1)) EXPECT_TRUE(std::isfinite(p));
  RawGbt loaded;
  EXPECT_TRUE(loaded.Load(parameters)) << loaded.error();
}

TEST(GbtPluginTest, WithoutFeaturesItPredictsThePrior) {
  RawGbt classifier;
  ASSERT_FALSE(classifier.Train({}, {0, 0, 0, 1}, 4, 0, 1).is_null()) << classifier.error();
  const std::vector<float> p = classifier.Predict({}, 2, 0, 1);
  ASSERT_EQ(p.size(), 2u) << classifier.error();
  EXPECT_NEAR(p[0], 0.25, 0.01);  // the prior, nudged by leaves fitted on row samples
}

TEST(GbtPluginTest, BadInputIsRefusedByTheSharedChecks) {
  RawGbt six_labels(R"({"num_labels": 6})");
  EXPECT_TRUE(six_labels.Train({0, 1}, {0, 1}, 2, 1, 1).is_null());
  EXPECT_EQ(six_labels.error(), "the model has 1 labels, the host expects 6");
  RawGbt classifier;
  EXPECT_TRUE(classifier.Train({0, NAN}, {0, 1}, 2, 1, 1).is_null());
  EXPECT_EQ(classifier.error(), "feature row 1, column 0 is NaN");
  EXPECT_TRUE(classifier.Predict({0}, 1, 1, 1).empty());
  EXPECT_EQ(classifier.error(), "no model: train or load one first");
  ASSERT_FALSE(classifier.Train({0, 1, 2, 3}, {0, 0, 1, 1}, 4, 1, 1).is_null());
  EXPECT_TRUE(classifier.Predict({0, 0}, 1, 2, 1).empty());
  EXPECT_EQ(classifier.error(), "the model takes 1 features per row, got 2");
}

}  // namespace
}  // namespace affmap
