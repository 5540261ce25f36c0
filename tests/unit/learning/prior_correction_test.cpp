// The prior shift from the mix of scored and train-only rows to the scored rows, by hand and
// through cross-validation.
#include "learning/prior_correction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "learning/classifier.h"
#include "learning/cross_validation.h"

namespace affmap {
namespace {

/// Rows whose label 0 is `positive` and every other label false.
std::vector<LabelTruth> RowsWithLabel0(const std::vector<bool>& positive) {
  std::vector<LabelTruth> rows(positive.size(), LabelTruth{});
  for (size_t r = 0; r < positive.size(); ++r) rows[r][0] = positive[r];
  return rows;
}

TEST(PriorCorrectionTest, TheOffsetIsTheScoredLogOddsMinusTheMixes) {
  // 4 scored rows (1 positive) and 6 train-only rows (all positive). Smoothed frequencies:
  // scored (1 + 0.5) / 5 = 0.3, all (7 + 0.5) / 11 = 15/22. Odds 3/7 and 15/7: ratio 1/5.
  const auto targets =
      RowsWithLabel0({true, false, false, false, true, true, true, true, true, true});
  const std::vector<int> groups = {0, 0, 1, 1, -1, -1, -1, -1, -1, -1};
  const LogOddsOffsets offsets = ScoredPriorOffsets(targets, groups);
  EXPECT_NEAR(offsets[0], -std::log(5.0), 1e-12);
  // Label 1 is false everywhere: (0.5 / 5) against (0.5 / 11), odds 1/9 and 1/21.
  EXPECT_NEAR(offsets[1], std::log(21.0 / 9.0), 1e-12);
}

TEST(PriorCorrectionTest, NoOffsetWhenEveryRowOrNoRowIsScored) {
  const auto targets = RowsWithLabel0({true, false, false});
  EXPECT_EQ(ScoredPriorOffsets(targets, {0, 1, 2}), LogOddsOffsets{});
  EXPECT_EQ(ScoredPriorOffsets(targets, {-1, -1, -1}), LogOddsOffsets{});
}

TEST(PriorCorrectionTest, OffsetsAddToTheLogOdds) {
  std::vector<LabelProbabilities> rows = {{0.5f, 0.2f, 0.9f, 0.f, 1.f, 0.25f}};
  ApplyLogOddsOffsets({std::log(3.0), 0, -std::log(9.0), 0, 0, std::log(3.0)}, &rows);
  EXPECT_NEAR(rows[0][0], 0.75, 1e-6);  // odds 1 -> 3
  EXPECT_FLOAT_EQ(rows[0][1], 0.2f);    // no offset: unchanged
  EXPECT_NEAR(rows[0][2], 0.5, 1e-6);   // odds 9 -> 1
  EXPECT_NEAR(rows[0][5], 0.5, 1e-6);   // odds 1/3 -> 1
  EXPECT_LT(rows[0][3], 1e-6);          // the extremes stay finite
  EXPECT_GT(rows[0][4], 1 - 1e-6);
}

/// Mean out-of-fold probability of label 0 over the scored rows.
double MeanScoredProbability(const CrossValidationResult& result) {
  double sum = 0;
  int scored = 0;
  for (size_t r = 0; r < result.out_of_fold.size(); ++r) {
    if (result.fold_of_row[r] == kTrainOnlyFold) continue;
    sum += result.out_of_fold[r][0];
    ++scored;
  }
  return sum / scored;
}

TEST(PriorCorrectionTest, CrossValidationPredictsTheScoredRowsFrequency) {
  // Features that say nothing: the model can only learn the prior. 40 scored rows in 4 scenes,
  // 20 % positive; 160 train-only rows, 80 % positive. A fold trains on 30 + 160 rows (about
  // 71 % positive) and predicts that, unless shifted to its 30 scored rows' 20 %.
  std::mt19937 random(5);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  Eigen::MatrixXf features(200, 2);
  for (Eigen::Index r = 0; r < features.rows(); ++r)
    features.row(r) << noise(random), noise(random);
  std::vector<bool> positive;
  std::vector<int> groups;
  for (int r = 0; r < 200; ++r) {
    const bool scored = r < 40;
    positive.push_back(scored ? r % 5 == 0 : r % 5 != 0);
    groups.push_back(scored ? r / 10 : -1);
  }
  const auto targets = RowsWithLabel0(positive);
  auto mix = CrossValidate(features, targets, groups, 4, DefaultClassifierDescriptor());
  auto shifted = CrossValidate(features, targets, groups, 4, DefaultClassifierDescriptor(),
                               nlohmann::json::object(), PriorSource::kScoredRows);
  ASSERT_TRUE(mix.ok()) << mix.status().ToString();
  ASSERT_TRUE(shifted.ok()) << shifted.status().ToString();
  EXPECT_NEAR(MeanScoredProbability(*mix), 0.71, 0.05);
  EXPECT_NEAR(MeanScoredProbability(*shifted), 0.2, 0.05);
  const auto called_positive = [](const CrossValidationResult& result) {
    const ConfusionCounts& counts = result.table.labels[0].counts;
    return counts.true_positives + counts.false_positives;
  };
  EXPECT_GE(called_positive(*mix), 36);  // of 40, 8 of them positive
  EXPECT_LE(called_positive(*shifted), 4);
}

}  // namespace
}  // namespace affmap
