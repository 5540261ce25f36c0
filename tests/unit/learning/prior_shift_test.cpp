// The prior shift from the mix of scored and train-only rows to the scored rows, by hand and
// through cross-validation.
#include "learning/prior_shift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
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

TEST(PriorShiftTest, TheOffsetIsTheScoredLogOddsMinusTheMixes) {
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

TEST(PriorShiftTest, NoOffsetWhenEveryRowOrNoRowIsScored) {
  const auto targets = RowsWithLabel0({true, false, false});
  EXPECT_EQ(ScoredPriorOffsets(targets, {0, 1, 2}), LogOddsOffsets{});
  EXPECT_EQ(ScoredPriorOffsets(targets, {-1, -1, -1}), LogOddsOffsets{});
}

TEST(PriorShiftTest, OffsetsAddToTheLogOdds) {
  std::vector<LabelProbabilities> rows = {{0.5f, 0.f, 0.9f, 1e-20f, 1.f, 0.25f}};
  ApplyLogOddsOffsets({std::log(3.0), 1, -std::log(9.0), 0, -1, std::log(3.0)}, &rows);
  EXPECT_NEAR(rows[0][0], 0.75, 1e-6);  // odds 1 -> 3
  EXPECT_NEAR(rows[0][2], 0.5, 1e-6);   // odds 9 -> 1
  EXPECT_NEAR(rows[0][5], 0.5, 1e-6);   // odds 1/3 -> 1
  EXPECT_EQ(rows[0][3], 1e-20f);        // no offset: exactly as it was
  // 0 and 1 are clamped to 1e-7 from the ends, so that they move, and stay finite.
  EXPECT_NEAR(rows[0][1], 1e-7 * std::exp(1.0), 1e-9);
  EXPECT_NEAR(1 - rows[0][4], 1e-7 * std::exp(1.0), 1e-7);
}

TEST(PriorShiftTest, SourcesHaveNamesAndScoredRefusesBalancedClasses) {
  EXPECT_EQ(*PriorSourceFromName("scored"), PriorSource::kScoredRows);
  EXPECT_EQ(*PriorSourceFromName("training"), PriorSource::kTrainingRows);
  EXPECT_EQ(PriorSourceFromName("median").status().message(),
            "prior must be training or scored, not 'median'");
  EXPECT_EQ(PriorSourceName(PriorSource::kScoredRows), "scored");
  const nlohmann::json balanced = {{"balance_classes", true}};
  EXPECT_EQ(CheckPriorSourceFits(PriorSource::kScoredRows, balanced).code(),
            ErrorCode::kInvalidValue);
  EXPECT_TRUE(CheckPriorSourceFits(PriorSource::kTrainingRows, balanced).ok());
  EXPECT_TRUE(CheckPriorSourceFits(PriorSource::kScoredRows, {{"balance_classes", false}}).ok());
}

TEST(PriorShiftTest, EachFoldPredictsItsScoredTrainingRowsFrequency) {
  // Features that say nothing: a model can only learn the prior. 4 scenes of 10 scored rows,
  // each its own fold: scene 0 is 60 % positive, the others 10 %. 160 train-only rows are 80 %
  // positive. A fold trains on the other 30 scored rows and the 160 (about 71 % positive) and
  // predicts that, unless shifted to its 30 scored training rows: 3 positives when scene 0 is
  // held out, 8 otherwise (smoothed 3.5 / 31 and 8.5 / 31). Had the shift come from the held-out
  // rows, scene 0 would be predicted near 60 %.
  std::mt19937 random(5);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  Eigen::MatrixXf features(200, 2);
  for (Eigen::Index r = 0; r < features.rows(); ++r)
    features.row(r) << noise(random), noise(random);
  std::vector<bool> positive;
  std::vector<int> groups;
  for (int r = 0; r < 200; ++r) {
    const bool scored = r < 40;
    const int scene = r / 10;
    positive.push_back(scored ? r % 10 < (scene == 0 ? 6 : 1) : r % 5 != 0);
    groups.push_back(scored ? scene : -1);
  }
  const auto targets = RowsWithLabel0(positive);
  auto mix = CrossValidate(features, targets, groups, 4, DefaultClassifierDescriptor());
  auto shifted = CrossValidate(features, targets, groups, 4, DefaultClassifierDescriptor(),
                               nlohmann::json::object(), PriorSource::kScoredRows);
  ASSERT_TRUE(mix.ok()) << mix.status().ToString();
  ASSERT_TRUE(shifted.ok()) << shifted.status().ToString();
  for (int scene = 0; scene < 4; ++scene) {
    double mix_sum = 0, shifted_sum = 0;
    for (int r = scene * 10; r < scene * 10 + 10; ++r) {
      mix_sum += mix->out_of_fold[r][0];
      shifted_sum += shifted->out_of_fold[r][0];
    }
    const int training_positives = scene == 0 ? 3 : 8;
    EXPECT_NEAR(mix_sum / 10, (training_positives + 128) / 190.0, 0.05) << scene;
    EXPECT_NEAR(shifted_sum / 10, (training_positives + 0.5) / 31, 0.05) << scene;
  }
}

}  // namespace
}  // namespace affmap
