// The Classifier wrapper over the default plugin: training, prediction and its error paths.
#include "learning/classifier.h"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_data.h"

namespace affmap {
namespace {

TEST(ClassifierTest, SeparableDataIsLearnedForEveryLabel) {
  const testing::Dataset train = testing::MakeSeparableDataset(200, 1);
  const testing::Dataset test = testing::MakeSeparableDataset(200, 2);
  auto classifier = Classifier::Create(DefaultClassifierDescriptor());
  ASSERT_TRUE(classifier.ok()) << classifier.status().ToString();
  ASSERT_TRUE(classifier->Train(train.features, train.targets).ok());
  EXPECT_TRUE(classifier->has_model());
  EXPECT_EQ(classifier->name(), "classifier_logreg");
  auto probabilities = classifier->Predict(test.features);
  ASSERT_TRUE(probabilities.ok()) << probabilities.status().ToString();
  ASSERT_EQ(probabilities->size(), 200u);
  for (int label = 0; label < kNumLabels; ++label) {
    EXPECT_GT(testing::Accuracy(test.targets, *probabilities, label), 0.97) << label;
  }
}

TEST(ClassifierTest, ScalingAColumnLeavesProbabilitiesUnchanged) {
  const testing::Dataset data = testing::MakeSeparableDataset(60, 3, 0.0f);
  std::vector<LabelTruth> noisy = data.targets;
  for (size_t row = 0; row < noisy.size(); row += 7) noisy[row][0] = !noisy[row][0];
  Eigen::MatrixXf scaled = data.features;
  scaled.col(0) = scaled.col(0) * 1000.0f;
  scaled.col(2) = scaled.col(2).array() * 0.01f + 50.0f;

  auto original = Classifier::Create(DefaultClassifierDescriptor());
  auto rescaled = Classifier::Create(DefaultClassifierDescriptor());
  ASSERT_TRUE(original.ok() && rescaled.ok());
  ASSERT_TRUE(original->Train(data.features, noisy).ok());
  ASSERT_TRUE(rescaled->Train(scaled, noisy).ok());
  auto p = original->Predict(data.features);
  auto q = rescaled->Predict(scaled);
  ASSERT_TRUE(p.ok() && q.ok());
  for (size_t row = 0; row < p->size(); ++row) {
    for (int label = 0; label < kNumLabels; ++label) {
      EXPECT_NEAR((*p)[row][label], (*q)[row][label], 1e-4) << row << " " << label;
    }
  }
}

TEST(ClassifierTest, AllPositiveAndAllNegativeColumnsGiveFiniteProbabilities) {
  testing::Dataset data = testing::MakeSeparableDataset(30, 4);
  for (auto& row : data.targets) {
    row[kLiftable] = true;
    row[kGraspable] = false;
  }
  auto classifier = Classifier::Create(DefaultClassifierDescriptor());
  ASSERT_TRUE(classifier.ok());
  ASSERT_TRUE(classifier->Train(data.features, data.targets).ok());
  auto probabilities = classifier->Predict(data.features);
  ASSERT_TRUE(probabilities.ok());
  for (const auto& row : *probabilities) {
    for (float p : row) EXPECT_TRUE(std::isfinite(p));
    EXPECT_GT(row[kLiftable], 0.5f);
    EXPECT_LT(row[kGraspable], 0.5f);
  }
}

TEST(ClassifierTest, RowMajorVectorsMatchEigenInput) {
  const testing::Dataset data = testing::MakeSeparableDataset(40, 5);
  std::vector<float> row_major;
  for (int row = 0; row < data.features.rows(); ++row) {
    for (int col = 0; col < data.features.cols(); ++col) {
      row_major.push_back(data.features(row, col));
    }
  }
  auto a = Classifier::Create(DefaultClassifierDescriptor());
  auto b = Classifier::Create(DefaultClassifierDescriptor());
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(a->Train(data.features, data.targets).ok());
  ASSERT_TRUE(b->Train(row_major, 4, data.targets).ok());
  EXPECT_EQ(a->parameters(), b->parameters());
  auto p = a->Predict(data.features);
  auto q = b->Predict(row_major, 40, 4);
  ASSERT_TRUE(p.ok() && q.ok());
  EXPECT_EQ(*p, *q);
  EXPECT_FALSE(b->Predict(row_major, 41, 4).ok());
}

TEST(ClassifierTest, LoadReproducesPredictions) {
  const testing::Dataset data = testing::MakeSeparableDataset(40, 6);
  auto trained = Classifier::Create(DefaultClassifierDescriptor());
  ASSERT_TRUE(trained.ok() && trained->Train(data.features, data.targets).ok());
  auto loaded = Classifier::Create(DefaultClassifierDescriptor());
  ASSERT_TRUE(loaded.ok());
  ASSERT_TRUE(loaded->Load(trained->parameters()).ok());
  EXPECT_EQ(*loaded->Predict(data.features), *trained->Predict(data.features));
}

TEST(ClassifierTest, ErrorsAreStatuses) {
  EXPECT_FALSE(Classifier::Create(nullptr).ok());
  affmap_plugin_descriptor features_kind = *DefaultClassifierDescriptor();
  features_kind.kind = AFFMAP_PLUGIN_FEATURES;
  EXPECT_FALSE(Classifier::Create(&features_kind).ok());
  affmap_plugin_descriptor newer = *DefaultClassifierDescriptor();
  newer.abi_minor = AFFMAP_ABI_MINOR + 1;
  EXPECT_EQ(Classifier::Create(&newer).status().code(), ErrorCode::kUnsupported);
  EXPECT_FALSE(Classifier::Create(DefaultClassifierDescriptor(), {{"bogus", 1}}).ok());

  auto classifier = Classifier::Create(DefaultClassifierDescriptor());
  ASSERT_TRUE(classifier.ok());
  EXPECT_EQ(classifier->Predict(Eigen::MatrixXf::Zero(1, 4)).status().code(), ErrorCode::kConflict);
  EXPECT_FALSE(classifier->Train(Eigen::MatrixXf::Zero(0, 4), {}).ok());
  Eigen::MatrixXf features = Eigen::MatrixXf::Zero(3, 2);
  features(1, 0) = std::nanf("");
  Status status = classifier->Train(features, std::vector<LabelTruth>(3));
  EXPECT_EQ(status.code(), ErrorCode::kInvalidValue);
  EXPECT_NE(status.message().find("row 1, column 0"), std::string::npos) << status.message();
  EXPECT_FALSE(classifier->Train(Eigen::MatrixXf::Zero(3, 2), std::vector<LabelTruth>(2)).ok());
  EXPECT_FALSE(classifier->has_model());
}

TEST(ClassifierTest, MovedClassifierKeepsItsModel) {
  const testing::Dataset data = testing::MakeSeparableDataset(20, 7);
  auto created = Classifier::Create(DefaultClassifierDescriptor());
  ASSERT_TRUE(created.ok());
  Classifier classifier = std::move(created).value();
  ASSERT_TRUE(classifier.Train(data.features, data.targets).ok());
  Classifier moved = std::move(classifier);
  EXPECT_TRUE(moved.Predict(data.features).ok());
  EXPECT_FALSE(classifier.has_model());  // NOLINT: checking the moved-from state on purpose
}

}  // namespace
}  // namespace affmap
