// Table II on hand-made confusions with known precision, recall and weighted averages.
#include "learning/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace affmap {
namespace {

/// Ten segments. Label 0: TP 3, FP 1, FN 2, TN 4. Label 1: four positives, none predicted.
/// Label 2: perfect, two positives. Labels 3-5: no positives, none predicted.
struct HandMadeCase {
  std::vector<LabelTruth> truth = std::vector<LabelTruth>(10);
  std::vector<LabelProbabilities> predicted = std::vector<LabelProbabilities>(10);

  HandMadeCase() {
    const bool truth0[10] = {1, 1, 1, 0, 1, 1, 0, 0, 0, 0};
    const float predicted0[10] = {0.9f, 0.5f, 0.7f, 0.6f, 0.4f, 0.1f, 0.2f, 0.3f, 0.0f, 0.49f};
    for (int row = 0; row < 10; ++row) {
      truth[row][0] = truth0[row];
      predicted[row][0] = predicted0[row];
      truth[row][1] = row < 4;
      predicted[row][1] = 0.2f;
      truth[row][2] = row >= 8;
      predicted[row][2] = row >= 8 ? 0.8f : 0.3f;
    }
  }
};

TEST(MetricsTest, CountsAndScoresOfAHandMadeConfusion) {
  HandMadeCase data;
  auto table = ComputeTable2(data.truth, data.predicted);
  ASSERT_TRUE(table.ok()) << table.status().ToString();
  const LabelScores& pushable_forward = table->labels[kPushableForward];
  EXPECT_EQ(pushable_forward.counts.true_positives, 3);  // 0.5 counts as positive
  EXPECT_EQ(pushable_forward.counts.false_positives, 1);
  EXPECT_EQ(pushable_forward.counts.false_negatives, 2);
  EXPECT_EQ(pushable_forward.counts.true_negatives, 4);
  EXPECT_DOUBLE_EQ(pushable_forward.positive.precision, 0.75);
  EXPECT_DOUBLE_EQ(pushable_forward.positive.recall, 0.6);
  // Negative class: precision 4/6, recall 4/5; both classes have support 5.
  EXPECT_DOUBLE_EQ(pushable_forward.weighted.precision, 0.5 * 0.75 + 0.5 * 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(pushable_forward.weighted.recall, 0.7);

  // Nothing predicted positive: precision 1 by convention, recall 0. Negative class: precision
  // 6/10, recall 1; supports 4 and 6.
  const LabelScores& backward = table->labels[kPushableBackward];
  EXPECT_DOUBLE_EQ(backward.positive.precision, 1.0);
  EXPECT_DOUBLE_EQ(backward.positive.recall, 0.0);
  EXPECT_DOUBLE_EQ(backward.weighted.precision, 0.4 * 1.0 + 0.6 * 0.6);
  EXPECT_DOUBLE_EQ(backward.weighted.recall, 0.6);

  EXPECT_DOUBLE_EQ(table->labels[kPushableLeft].positive.precision, 1.0);
  EXPECT_DOUBLE_EQ(table->labels[kPushableLeft].weighted.recall, 1.0);
  // No positives at all: recall 1 by convention.
  EXPECT_DOUBLE_EQ(table->labels[kGraspable].positive.recall, 1.0);
  EXPECT_DOUBLE_EQ(table->labels[kGraspable].weighted.precision, 1.0);

  EXPECT_DOUBLE_EQ(table->average_positive.precision, (0.75 + 1 + 1 + 3) / 6.0);
  EXPECT_DOUBLE_EQ(table->average_positive.recall, (0.6 + 0 + 1 + 3) / 6.0);
  EXPECT_DOUBLE_EQ(table->average_weighted.recall, (0.7 + 0.6 + 1 + 3) / 6.0);
  EXPECT_EQ(table->segments, 10u);
}

TEST(MetricsTest, FormatsPercentWithOneDecimal) {
  HandMadeCase data;
  const std::string text = FormatTable2(*ComputeTable2(data.truth, data.predicted));
  EXPECT_NE(text.find("Label"), std::string::npos);
  EXPECT_NE(text.find("Pushable Forward        75.0    60.0         70.8      70.0"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Average"), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 8);
}

TEST(MetricsTest, JsonHoldsCountsAndFractions) {
  HandMadeCase data;
  const nlohmann::json json = Table2ToJson(*ComputeTable2(data.truth, data.predicted));
  ASSERT_EQ(json["labels"].size(), 6u);
  EXPECT_EQ(json["labels"][0]["label"], "pushable_forward");
  EXPECT_EQ(json["labels"][0]["tp"], 3);
  EXPECT_EQ(json["labels"][0]["fn"], 2);
  EXPECT_DOUBLE_EQ(json["labels"][0]["precision"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(json["labels"][0]["weighted_recall"].get<double>(), 0.7);
  EXPECT_EQ(json["segments"], 10);
  EXPECT_DOUBLE_EQ(json["threshold"].get<double>(), 0.5);
  EXPECT_TRUE(json["average"].contains("weighted_precision"));
}

TEST(MetricsTest, RefusesMismatchedEmptyOrNonFiniteInput) {
  HandMadeCase data;
  std::vector<LabelProbabilities> short_predictions(data.predicted.begin(),
                                                    data.predicted.end() - 1);
  EXPECT_FALSE(ComputeTable2(data.truth, short_predictions).ok());
  EXPECT_FALSE(ComputeTable2({}, {}).ok());
  data.predicted[3][2] = std::nanf("");
  auto table = ComputeTable2(data.truth, data.predicted);
  ASSERT_FALSE(table.ok());
  EXPECT_NE(table.status().message().find("row 3, pushable_left"), std::string::npos);
}

TEST(MetricsTest, WeightedScoresOfEmptyCountsAreOne) {
  const PrecisionRecall weighted = ClassWeightedScores(ConfusionCounts{});
  EXPECT_DOUBLE_EQ(weighted.precision, 1.0);
  EXPECT_DOUBLE_EQ(weighted.recall, 1.0);
}

}  // namespace
}  // namespace affmap
