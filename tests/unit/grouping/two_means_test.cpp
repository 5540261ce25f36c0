#include "grouping/two_means.h"

#include <gtest/gtest.h>

#include <vector>

namespace affmap {
namespace {

/// Points that differ only in their first label.
std::vector<LabelVector> OnFirstAxis(const std::vector<double>& values) {
  std::vector<LabelVector> points;
  for (const double value : values) {
    LabelVector point = LabelVector::Zero();
    point[0] = value;
    points.push_back(point);
  }
  return points;
}

const std::vector<LabelVector> kSixPoints = OnFirstAxis({0.0, 0.1, 0.2, 0.8, 0.9, 1.0});

TEST(TwoMeans, ConvergesToTheTwoGroups) {
  const std::vector<uint8_t> clusters = TwoMeans(kSixPoints, 0, 1, {0.0, 100});
  EXPECT_EQ(clusters, (std::vector<uint8_t>{0, 0, 0, 1, 1, 1}));
}

TEST(TwoMeans, OneIterationIsTheNearestSeed) {
  const std::vector<uint8_t> clusters = TwoMeans(kSixPoints, 0, 1, {0.0, 1});
  EXPECT_EQ(clusters, (std::vector<uint8_t>{0, 1, 1, 1, 1, 1}));
}

TEST(TwoMeans, LargeThresholdStopsAfterTheFirstAssignment) {
  const std::vector<uint8_t> clusters = TwoMeans(kSixPoints, 0, 1, {10.0, 100});
  EXPECT_EQ(clusters, (std::vector<uint8_t>{0, 1, 1, 1, 1, 1}));
}

TEST(TwoMeans, TiesGoToTheSecondMean) {
  // 0.5 is equally far from seeds 0 and 1; Algorithm 1 sends it to S^2.
  const std::vector<uint8_t> clusters = TwoMeans(OnFirstAxis({0.0, 1.0, 0.5}), 0, 1, {10.0, 1});
  EXPECT_EQ(clusters, (std::vector<uint8_t>{0, 1, 1}));
}

}  // namespace
}  // namespace affmap
