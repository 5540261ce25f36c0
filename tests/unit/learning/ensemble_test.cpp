// Members trained side by side: which rows each trains on, their mean log-odds, and
// cross-validation with one member per set of train-only rows.
#include "learning/ensemble.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "learning/cross_validation.h"
#include "pipeline/affordance_model.h"
#include "synthetic_data.h"

namespace affmap {
namespace {

/// The log-odds of p clamped to [1e-7, 1 - 1e-7], as the code clamps before averaging.
double LogOdds(double p) {
  const double clamped = std::min(std::max(p, 1e-7), 1.0 - 1e-7);
  return std::log(clamped / (1.0 - clamped));
}

/// 40 scored rows in 4 scenes (groups 0-3), 120 train-only rows of member index 0 (group -1) with
/// the true labels and 120 of member index 1 (group -2) with every label flipped.
struct TwoMembersData {
  testing::Dataset data = testing::MakeSeparableDataset(280, 17);
  std::vector<int> groups;
  TwoMembersData() {
    for (int row = 0; row < 280; ++row) {
      groups.push_back(row < 40 ? row / 10 : TrainOnlyGroupOfMember(row < 160 ? 0 : 1));
    }
    for (int row = 160; row < 280; ++row) {
      for (bool& label : data.targets[row]) label = !label;
    }
  }
  /// The rows of one member alone (the scored rows and its own, as group -1).
  void KeepMember(int member) {
    std::vector<Eigen::Index> rows;
    for (int row = 0; row < 280; ++row) {
      if (MemberTrainsOn(groups[row], member, 2)) rows.push_back(row);
    }
    Eigen::MatrixXf features = data.features(rows, Eigen::all);
    std::vector<LabelTruth> targets;
    std::vector<int> kept_groups;
    for (Eigen::Index row : rows) {
      targets.push_back(data.targets[row]);
      kept_groups.push_back(groups[row] < 0 ? TrainOnlyGroupOfMember(0) : groups[row]);
    }
    data.features = features;
    data.targets = targets;
    groups = kept_groups;
  }
};

std::vector<Eigen::Index> AllRows(size_t count) {
  std::vector<Eigen::Index> rows(count);
  std::iota(rows.begin(), rows.end(), Eigen::Index{0});
  return rows;
}

/// The two members of two, trained with that prior.
Result<TrainedMembers> TrainBoth(const TwoMembersData& two, PriorSource prior) {
  return TrainMembers(two.data.features, two.data.targets, two.groups, AllRows(280), 2,
                      DefaultClassifierDescriptor(), nlohmann::json::object(), prior);
}

TEST(EnsembleTest, EachMemberTrainsOnTheScoredRowsAndItsOwn) {
  EXPECT_TRUE(MemberTrainsOn(3, 1, 2));
  EXPECT_TRUE(MemberTrainsOn(-2, 1, 2));
  EXPECT_FALSE(MemberTrainsOn(-1, 1, 2));
  EXPECT_TRUE(MemberTrainsOn(-2, 0, 1)) << "one member trains on every train-only row";
}

TEST(EnsembleTest, MembersLearnFromTheirOwnRowsAndShareTheirMeanOffsets) {
  const TwoMembersData two;
  auto members = TrainBoth(two, PriorSource::kScoredRows);
  ASSERT_TRUE(members.ok()) << members.status().ToString();
  ASSERT_EQ(members->classifiers.size(), 2u);
  const testing::Dataset fresh = testing::MakeSeparableDataset(200, 99);
  auto right = members->classifiers[0].Predict(fresh.features);
  auto flipped = members->classifiers[1].Predict(fresh.features);
  ASSERT_TRUE(right.ok() && flipped.ok());
  for (int label = 0; label < kNumLabels; ++label) {
    EXPECT_GT(testing::Accuracy(fresh.targets, *right, label), 0.9) << label;
    EXPECT_LT(testing::Accuracy(fresh.targets, *flipped, label), 0.5) << label;
  }
  LogOddsOffsets expected{};
  for (int member = 0; member < 2; ++member) {
    TwoMembersData alone;
    alone.KeepMember(member);
    const LogOddsOffsets offsets = ScoredPriorOffsets(alone.data.targets, alone.groups);
    for (int label = 0; label < kNumLabels; ++label) expected[label] += offsets[label] / 2;
  }
  for (int label = 0; label < kNumLabels; ++label) {
    EXPECT_NEAR(members->offsets[label], expected[label], 1e-12) << label;
    EXPECT_NE(members->offsets[label], 0.0) << label;
  }
}

TEST(EnsembleTest, PredictionIsTheMeanOfTheMembersLogOdds) {
  const TwoMembersData two;
  auto members = TrainBoth(two, PriorSource::kTrainingRows);
  ASSERT_TRUE(members.ok()) << members.status().ToString();
  EXPECT_EQ(members->offsets, LogOddsOffsets{});
  const Eigen::MatrixXf rows = two.data.features.topRows(20);
  auto first = members->classifiers[0].Predict(rows);
  auto second = members->classifiers[1].Predict(rows);
  auto mean = PredictMeanLogOdds(members->classifiers, rows);
  ASSERT_TRUE(first.ok() && second.ok() && mean.ok());
  for (size_t row = 0; row < 20; ++row) {
    for (int label = 0; label < kNumLabels; ++label) {
      const double log_odds = (LogOdds((*first)[row][label]) + LogOdds((*second)[row][label])) / 2;
      EXPECT_NEAR((*mean)[row][label], 1.0 / (1.0 + std::exp(-log_odds)), 1e-6);
    }
  }
  std::vector<Classifier> one;
  one.push_back(std::move(members->classifiers[0]));
  auto alone = PredictMeanLogOdds(one, rows);
  ASSERT_TRUE(alone.ok());
  EXPECT_EQ(*alone, *first) << "one classifier's output is passed through unchanged";
  EXPECT_FALSE(PredictMeanLogOdds({}, rows).ok());
}

TEST(EnsembleTest, AMemberWithoutTrainOnlyRowsOfItsOwnIsNamed) {
  const testing::Dataset data = testing::MakeSeparableDataset(20, 5);
  std::vector<int> groups(20, TrainOnlyGroupOfMember(0));
  std::fill(groups.begin(), groups.begin() + 10, 0);  // scored rows train every member
  auto members = TrainMembers(data.features, data.targets, groups, AllRows(20), 2,
                              DefaultClassifierDescriptor(), nlohmann::json::object(),
                              PriorSource::kTrainingRows);
  EXPECT_EQ(members.status().message(), "member 2 of 2: no train-only rows of its own");
  EXPECT_TRUE(TrainMembers(data.features, data.targets, groups, AllRows(20), 1,
                           DefaultClassifierDescriptor(), nlohmann::json::object(),
                           PriorSource::kTrainingRows)
                  .ok());
  EXPECT_EQ(TrainMembers(data.features, data.targets, groups, AllRows(20), 0,
                         DefaultClassifierDescriptor(), nlohmann::json::object(),
                         PriorSource::kTrainingRows)
                .status()
                .message(),
            "0 members: at least one is needed");
}

TEST(EnsembleTest, CrossValidationWithMembersIsTheMeanOfEachMembersOwnRun) {
  const TwoMembersData two;
  auto together = CrossValidate(two.data.features, two.data.targets, two.groups, 4,
                                DefaultClassifierDescriptor(), nlohmann::json::object(),
                                PriorSource::kTrainingRows, 2);
  ASSERT_TRUE(together.ok()) << together.status().ToString();
  std::vector<CrossValidationResult> alone;
  for (int member = 0; member < 2; ++member) {
    TwoMembersData one;
    one.KeepMember(member);
    auto result = CrossValidate(one.data.features, one.data.targets, one.groups, 4,
                                DefaultClassifierDescriptor(), nlohmann::json::object(),
                                PriorSource::kTrainingRows);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    alone.push_back(*result);
  }
  // The scored rows come first in both layouts, so row r < 40 is the same row in each. Without
  // offsets: each member's own run adds them to its float output, which near 0 or 1 rounds them
  // away (the offsets are checked in MembersLearnFromTheirOwnRowsAndShareTheirMeanOffsets).
  for (size_t row = 0; row < 40; ++row) {
    for (int label = 0; label < kNumLabels; ++label) {
      const double log_odds =
          (LogOdds(alone[0].out_of_fold[row][label]) + LogOdds(alone[1].out_of_fold[row][label])) /
          2;
      EXPECT_NEAR(together->out_of_fold[row][label], 1.0 / (1.0 + std::exp(-log_odds)), 1e-5)
          << "row " << row << ", label " << label;
    }
  }
  EXPECT_EQ(together->table.segments, 40u);
}

TEST(EnsembleTest, AModelFileOfMembersPredictsTheirShiftedMeanAndNamesABrokenMember) {
  const TwoMembersData two;
  auto members = TrainBoth(two, PriorSource::kTrainingRows);
  ASSERT_TRUE(members.ok()) << members.status().ToString();
  ModelFile file;
  file.classifier_name = "classifier_logreg";
  file.feature_names = {"f0", "f1", "f2", "f3"};
  for (const Classifier& member : members->classifiers) file.members.push_back(member.parameters());
  file.parameters = file.members.front();
  file.log_odds_offsets = {0.5, -0.5, 0, 0, 1, 0};
  auto model = AffordanceModel::Create(file, file.feature_names);
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  const Eigen::MatrixXf rows = two.data.features.topRows(20);
  auto predicted = model->Predict(rows);
  auto expected = PredictMeanLogOdds(members->classifiers, rows);
  ASSERT_TRUE(predicted.ok() && expected.ok());
  ApplyLogOddsOffsets(file.log_odds_offsets, &*expected);
  EXPECT_EQ(*predicted, *expected);
  file.members[1] = {{"model", "nothing"}};
  auto broken = AffordanceModel::Create(file, file.feature_names);
  EXPECT_EQ(broken.status().message().rfind("member 2 of 2: ", 0), 0u) << broken.status().message();
}

TEST(EnsembleTest, TheModelFileOfMembersRecordsEachMemberAndTheProvenance) {
  const TwoMembersData two;
  auto both = TrainBoth(two, PriorSource::kScoredRows);
  ASSERT_TRUE(both.ok()) << both.status().ToString();
  RobotProfile profile;
  profile.name = "tall";
  const ModelFile file = TrainedModelFile(
      *both, {{"f0", "f1", "f2", "f3"}, profile, {"scene_a", "scene_b"}, 280, {{"voxel_m", 0.02}}});
  EXPECT_EQ(file.classifier_name, "classifier_logreg");
  EXPECT_EQ(file.classifier_version, both->classifiers.front().version());
  ASSERT_EQ(file.members.size(), 2u);
  EXPECT_EQ(file.members[1], both->classifiers[1].parameters());
  EXPECT_EQ(file.parameters, both->classifiers[0].parameters());
  EXPECT_EQ(file.log_odds_offsets, both->offsets);
  EXPECT_EQ(file.feature_names, (std::vector<std::string>{"f0", "f1", "f2", "f3"}));
  EXPECT_EQ(file.robot_profile.name, "tall");
  EXPECT_EQ(file.training.scenes, (std::vector<std::string>{"scene_a", "scene_b"}));
  EXPECT_EQ(file.training.segments, 280u);
  EXPECT_FALSE(file.training.created_at.empty());
  EXPECT_EQ(file.pipeline, (nlohmann::json{{"voxel_m", 0.02}}));
  EXPECT_TRUE(file.metrics.empty());

  TrainedMembers one;
  one.classifiers.push_back(std::move(both->classifiers.front()));
  const ModelFile single = TrainedModelFile(one, {});
  EXPECT_TRUE(single.members.empty()) << "one classifier is a format_version 1 file";
  EXPECT_EQ(single.parameters, one.classifiers.front().parameters());
}

}  // namespace
}  // namespace affmap
