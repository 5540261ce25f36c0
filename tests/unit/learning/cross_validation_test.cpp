// Grouped fold assignment and cross-validation on a separable synthetic problem.
#include "learning/cross_validation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "learning/classifier.h"
#include "synthetic_data.h"

namespace affmap {
namespace {

std::vector<int> RowsOfGroups(const std::vector<std::pair<int, int>>& group_and_rows) {
  std::vector<int> groups;
  for (const auto& [group, rows] : group_and_rows) groups.insert(groups.end(), rows, group);
  return groups;
}

std::map<int, int> FoldOfEachGroup(const std::vector<int>& groups, const std::vector<int>& folds) {
  std::map<int, int> fold_of_group;
  for (size_t row = 0; row < groups.size(); ++row) {
    auto [it, inserted] = fold_of_group.emplace(groups[row], folds[row]);
    EXPECT_EQ(it->second, folds[row]) << "group " << groups[row] << " is split";
  }
  return fold_of_group;
}

TEST(FoldAssignmentTest, LargestGroupsFirstIntoTheSmallestFold) {
  // Sizes 5, 3, 3, 2, 1 into 2 folds: 0 -> f0 (5), 1 -> f1 (3), 2 -> f1 (6), 3 -> f0 (7),
  // 4 -> f1 (7).
  const std::vector<int> groups = RowsOfGroups({{2, 3}, {0, 5}, {4, 1}, {1, 3}, {3, 2}});
  auto folds = AssignFoldsByGroup(groups, 2);
  ASSERT_TRUE(folds.ok()) << folds.status().ToString();
  const std::map<int, int> expected = {{0, 0}, {1, 1}, {2, 1}, {3, 0}, {4, 1}};
  EXPECT_EQ(FoldOfEachGroup(groups, *folds), expected);
}

TEST(FoldAssignmentTest, DeterministicAndIndependentOfRowOrder) {
  std::vector<int> groups;
  for (int row = 0; row < 97; ++row) groups.push_back((row * 7) % 10);
  auto first = AssignFoldsByGroup(groups, 4);
  auto second = AssignFoldsByGroup(groups, 4);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(*first, *second);
  std::vector<int> reversed(groups.rbegin(), groups.rend());
  auto third = AssignFoldsByGroup(reversed, 4);
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(FoldOfEachGroup(groups, *first), FoldOfEachGroup(reversed, *third));
  for (int fold = 0; fold < 4; ++fold) {
    EXPECT_GT(std::count(first->begin(), first->end(), fold), 0) << fold;
  }
}

TEST(FoldAssignmentTest, RefusesFewerGroupsThanFolds) {
  auto folds = AssignFoldsByGroup(RowsOfGroups({{0, 4}, {1, 4}, {2, 4}}), 4);
  ASSERT_FALSE(folds.ok());
  EXPECT_NE(folds.status().message().find("got 3"), std::string::npos);
  EXPECT_FALSE(AssignFoldsByGroup({0, 1}, 1).ok());
}

TEST(FoldAssignmentTest, NegativeGroupsAreTrainOnlyAndCountAsNoGroup) {
  const std::vector<int> groups = RowsOfGroups({{-1, 6}, {0, 2}, {-2, 1}, {1, 3}});
  auto folds = AssignFoldsByGroup(groups, 2);
  ASSERT_TRUE(folds.ok()) << folds.status().ToString();
  for (size_t row = 0; row < groups.size(); ++row) {
    EXPECT_EQ((*folds)[row] == kTrainOnlyFold, groups[row] < 0) << row;
  }
  EXPECT_EQ(FoldOfEachGroup({0, 1}, {(*folds)[6], (*folds)[9]}),
            (std::map<int, int>{{0, 1}, {1, 0}}));
  auto three = AssignFoldsByGroup(groups, 3);
  ASSERT_FALSE(three.ok());
  EXPECT_NE(three.status().message().find("got 2"), std::string::npos);
}

TEST(CrossValidationTest, SeparableProblemScoresAboveNinetyPercent) {
  const testing::Dataset data = testing::MakeSeparableDataset(160, 11);
  std::vector<int> scenes;
  for (int row = 0; row < 160; ++row) scenes.push_back(row / 20);
  auto result =
      CrossValidate(data.features, data.targets, scenes, 4, DefaultClassifierDescriptor());
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->out_of_fold.size(), 160u);
  FoldOfEachGroup(scenes, result->fold_of_row);
  EXPECT_EQ(result->table.segments, 160u);
  EXPECT_GT(result->table.average_positive.precision, 0.9);
  EXPECT_GT(result->table.average_positive.recall, 0.9);
  EXPECT_GT(result->table.average_weighted.precision, 0.9);
  EXPECT_GT(result->table.average_weighted.recall, 0.9);
}

/// 40 scored rows in 4 scenes, then 120 train-only rows (group -1) whose labels are flipped when
/// flip_train_only is set.
struct ScoredAndTrainOnly {
  testing::Dataset data = testing::MakeSeparableDataset(160, 13);
  std::vector<int> groups;
  explicit ScoredAndTrainOnly(bool flip_train_only) {
    for (int row = 0; row < 160; ++row) groups.push_back(row < 40 ? row / 10 : -1);
    if (!flip_train_only) return;
    for (int row = 40; row < 160; ++row) {
      for (bool& label : data.targets[row]) label = !label;
    }
  }
};

TEST(CrossValidationTest, TrainOnlyRowsTrainEveryFoldAndAreNotScored) {
  const ScoredAndTrainOnly plain(false), flipped(true);
  auto result = CrossValidate(plain.data.features, plain.data.targets, plain.groups, 4,
                              DefaultClassifierDescriptor());
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->table.segments, 40u);
  for (int row = 40; row < 160; ++row) {
    EXPECT_EQ(result->fold_of_row[row], kTrainOnlyFold);
    EXPECT_EQ(result->out_of_fold[row], LabelProbabilities{}) << row;
  }
  EXPECT_GT(result->table.average_positive.precision, 0.9);
  // 120 train-only rows with every label flipped outweigh 30 scored training rows per fold: the
  // held-out rows are then mostly wrong, which they can only be if those rows were trained on.
  auto misled = CrossValidate(flipped.data.features, flipped.data.targets, flipped.groups, 4,
                              DefaultClassifierDescriptor());
  ASSERT_TRUE(misled.ok()) << misled.status().ToString();
  EXPECT_EQ(misled->table.segments, 40u);
  EXPECT_LT(misled->table.average_positive.precision, 0.5);
}

TEST(CrossValidationTest, ReportsBadInput) {
  const testing::Dataset data = testing::MakeSeparableDataset(20, 12);
  std::vector<int> scenes(20, 0);
  EXPECT_FALSE(
      CrossValidate(data.features, data.targets, scenes, 2, DefaultClassifierDescriptor()).ok());
  scenes.pop_back();
  EXPECT_EQ(CrossValidate(data.features, data.targets, scenes, 2, DefaultClassifierDescriptor())
                .status()
                .code(),
            ErrorCode::kInvalidArgument);
  std::vector<int> two_scenes(20, 0);
  std::fill(two_scenes.begin() + 10, two_scenes.end(), 1);
  EXPECT_FALSE(CrossValidate(data.features, data.targets, two_scenes, 2, nullptr).ok());
  EXPECT_FALSE(CrossValidate(data.features, data.targets, two_scenes, 2,
                             DefaultClassifierDescriptor(), {{"l2", -1}})
                   .ok());
}

}  // namespace
}  // namespace affmap
