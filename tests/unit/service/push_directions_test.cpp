#include "service/push_directions.h"

#include <numbers>

#include <gtest/gtest.h>

namespace affmap {
namespace {

constexpr double kPi = std::numbers::pi;
const LabelProbabilities kScanned = {0.9f, 0.1f, 0.6f, 0.3f, 0.7f, 0.2f};

TEST(PushDirections, SameHeadingKeepsEverything) {
  const LabelProbabilities out = ReorientPushProbabilities(kScanned, 0.4, 0.4);
  for (int l = 0; l < kNumLabels; ++l) EXPECT_NEAR(out[l], kScanned[l], 1e-6) << l;
}

TEST(PushDirections, TurnedAroundSwapsForwardWithBackwardAndLeftWithRight) {
  const LabelProbabilities out = ReorientPushProbabilities(kScanned, 0.0, kPi);
  EXPECT_NEAR(out[kPushableForward], 0.1f, 1e-6);
  EXPECT_NEAR(out[kPushableBackward], 0.9f, 1e-6);
  EXPECT_NEAR(out[kPushableLeft], 0.3f, 1e-6);
  EXPECT_NEAR(out[kPushableRight], 0.6f, 1e-6);
  EXPECT_EQ(out[kLiftable], kScanned[kLiftable]);
  EXPECT_EQ(out[kGraspable], kScanned[kGraspable]);
}

TEST(PushDirections, QuarterTurnLeftMakesTheScannedLeftTheNewForward) {
  // A robot facing +90 degrees pushes "forward" towards the scanning base's left.
  const LabelProbabilities out = ReorientPushProbabilities(kScanned, 0.0, kPi / 2);
  EXPECT_NEAR(out[kPushableForward], 0.6f, 1e-6);
  EXPECT_NEAR(out[kPushableLeft], 0.1f, 1e-6);
  EXPECT_NEAR(out[kPushableBackward], 0.3f, 1e-6);
  EXPECT_NEAR(out[kPushableRight], 0.9f, 1e-6);
}

TEST(PushDirections, HalfwayInterpolatesAndNegativeAnglesWrap) {
  const LabelProbabilities out = ReorientPushProbabilities(kScanned, 0.0, kPi / 4);
  EXPECT_NEAR(out[kPushableForward], (0.9f + 0.6f) / 2, 1e-6);
  const LabelProbabilities wrapped = ReorientPushProbabilities(kScanned, 0.0, -kPi / 2);
  EXPECT_NEAR(wrapped[kPushableForward], 0.3f, 1e-6);
}

}  // namespace
}  // namespace affmap
