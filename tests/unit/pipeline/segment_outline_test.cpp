// Known answers of the outline from above and its travel to a point
// (plugins/features_context/segment_outline.h), on hand-computed squares and diamonds.
#include "features_context/segment_outline.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

namespace affmap::plugins {
namespace {

const Eigen::Vector2f kForward(1, 0), kLeft(0, 1);

/// The unit square's corners, an interior point and a point on an edge.
std::vector<Eigen::Vector2f> SquareWithExtras() {
  return {{0, 0}, {1, 0}, {0.5f, 0.5f}, {1, 1}, {0, 1}, {0.5f, 0}, {1, 1}};
}

TEST(SegmentOutlineTest, HullKeepsTheCornersCounterClockwise) {
  const std::vector<Eigen::Vector2f> hull = ConvexOutline(SquareWithExtras());
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], Eigen::Vector2f(0, 0));
  EXPECT_EQ(hull[1], Eigen::Vector2f(1, 0));
  EXPECT_EQ(hull[2], Eigen::Vector2f(1, 1));
  EXPECT_EQ(hull[3], Eigen::Vector2f(0, 1));
}

TEST(SegmentOutlineTest, PointsOnALineKeepTheirEnds) {
  const auto hull = ConvexOutline({{0, 0}, {0.5f, 0}, {1, 0}, {1, 0}});
  ASSERT_EQ(hull.size(), 2u);
  EXPECT_EQ(hull[0], Eigen::Vector2f(0, 0));
  EXPECT_EQ(hull[1], Eigen::Vector2f(1, 0));
  EXPECT_TRUE(ConvexOutline({}).empty());
}

TEST(SegmentOutlineTest, TravelIsTheGapAheadOfTheLeadingEdge) {
  const auto square = ConvexOutline(SquareWithExtras());
  EXPECT_NEAR(TravelToPoint(square, {1.05f, 0.5f}, kForward, 0.01f), 0.05f, 1e-6f);
  EXPECT_NEAR(TravelToPoint(square, {0.5f, 1.07f}, kLeft, 0.01f), 0.07f, 1e-6f);
  EXPECT_FLOAT_EQ(TravelToPoint(square, {0.995f, 0.5f}, kForward, 0.01f), 0.f)
      << "within the margin behind the edge: touching";
  EXPECT_NEAR(TravelToPoint(square, {1.05f, 1.005f}, kForward, 0.01f), 0.05f, 1e-6f)
      << "within the margin beside the path";
}

TEST(SegmentOutlineTest, PointsBesideBehindOrOverTheOutlineAreNotMet) {
  const auto square = ConvexOutline(SquareWithExtras());
  EXPECT_TRUE(std::isinf(TravelToPoint(square, {1.05f, 1.02f}, kForward, 0.01f))) << "beside";
  EXPECT_TRUE(std::isinf(TravelToPoint(square, {0.5f, 0.5f}, kForward, 0.01f))) << "over it";
  EXPECT_TRUE(std::isinf(TravelToPoint(square, {-0.05f, 0.5f}, kForward, 0.01f))) << "behind";
  EXPECT_TRUE(std::isinf(TravelToPoint({}, {1.05f, 0.5f}, kForward, 0.01f))) << "no outline";
}

TEST(SegmentOutlineTest, ContainsWhatLiesInsideOrOnTheBoundary) {
  const auto square = ConvexOutline(SquareWithExtras());
  EXPECT_TRUE(OutlineContains(square, {0.5f, 0.5f}));
  EXPECT_TRUE(OutlineContains(square, {1.0f, 0.3f})) << "on an edge";
  EXPECT_FALSE(OutlineContains(square, {1.01f, 0.5f}));
  EXPECT_FALSE(OutlineContains(square, {0.5f, -0.01f}));
  const auto diamond = ConvexOutline({{1, 0}, {0, 1}, {-1, 0}, {0, -1}});
  EXPECT_TRUE(OutlineContains(diamond, {0.45f, 0.45f}));
  EXPECT_FALSE(OutlineContains(diamond, {0.55f, 0.55f})) << "inside the box, outside the diamond";
  EXPECT_FALSE(OutlineContains(ConvexOutline({{0, 0}, {1, 0}}), {0.5f, 0})) << "a line";
}

TEST(SegmentOutlineTest, ASlantedEdgeLeadsWhereItCrossesThePointsLine) {
  // A diamond with corners 1 m from its centre: at 0.5 m left of the centre its right-hand edge
  // (from (1, 0) to (0, 1)) lies at x = 0.5.
  const auto diamond = ConvexOutline({{1, 0}, {0, 1}, {-1, 0}, {0, -1}});
  EXPECT_NEAR(TravelToPoint(diamond, {0.6f, 0.5f}, kForward, 0.01f), 0.1f, 1e-6f);
  EXPECT_TRUE(std::isinf(TravelToPoint(diamond, {0.3f, 0.5f}, kForward, 0.01f)));
}

TEST(SegmentOutlineTest, PointAndLineOutlinesAndADiagonalPush) {
  const std::vector<Eigen::Vector2f> point{{1, 1}};
  EXPECT_NEAR(TravelToPoint(point, {1.04f, 1.005f}, kForward, 0.01f), 0.04f, 1e-6f);
  EXPECT_TRUE(std::isinf(TravelToPoint(point, {1.04f, 1.02f}, kForward, 0.01f)));
  // A bar across the push, from (0, 0) to (0, 1): every point in front of it within its length.
  const auto bar = ConvexOutline({{0, 0}, {0, 1}});
  EXPECT_NEAR(TravelToPoint(bar, {0.07f, 0.3f}, kForward, 0.01f), 0.07f, 1e-6f);
  // The unit square pushed along the diagonal: its corner (1, 1) leads.
  const Eigen::Vector2f diagonal = Eigen::Vector2f(1, 1).normalized();
  const Eigen::Vector2f ahead = Eigen::Vector2f(1, 1) + 0.05f * diagonal;
  EXPECT_NEAR(TravelToPoint(ConvexOutline(SquareWithExtras()), ahead, diagonal, 0.01f), 0.05f,
              1e-5f);
}

TEST(SegmentOutlineTest, TheLeadingEdgeOfABandSpansItsEndsAndTheCornersBetween) {
  // A right triangle with its right angle at the origin: pushed forward (lateral w = y) its
  // leading edge is x = 1 - y, so over y in [0.25, 0.5] it runs from 0.5 to 0.75.
  const auto triangle = ConvexOutline({{0, 0}, {1, 0}, {0, 1}});
  float nearest = 0, furthest = 0;
  ASSERT_TRUE(LeadingEdgeRange(triangle, kForward, 0.25f, 0.5f, 0.01f, nearest, furthest));
  EXPECT_NEAR(nearest, 0.5f, 1e-6f);
  EXPECT_NEAR(furthest, 0.75f, 1e-6f);
  // Pushed left the lateral coordinate is -x: x in [0.25, 0.5] leads at y = 1 - x. Taken as +x,
  // the band would lie beside the triangle.
  ASSERT_TRUE(LeadingEdgeRange(triangle, kLeft, -0.5f, -0.25f, 0.01f, nearest, furthest));
  EXPECT_NEAR(nearest, 0.5f, 1e-6f);
  EXPECT_NEAR(furthest, 0.75f, 1e-6f);
  EXPECT_FALSE(LeadingEdgeRange(triangle, kLeft, 0.25f, 0.5f, 0.01f, nearest, furthest));
  // A corner inside the band leads: the diamond's at w = 0 over the band [-0.25, 0.5].
  const auto diamond = ConvexOutline({{1, 0}, {0, 1}, {-1, 0}, {0, -1}});
  ASSERT_TRUE(LeadingEdgeRange(diamond, kForward, -0.25f, 0.5f, 0.01f, nearest, furthest));
  EXPECT_NEAR(nearest, 0.5f, 1e-6f);
  EXPECT_NEAR(furthest, 1.f, 1e-6f);
  // A band within the margin beside the outline takes the outline's side; one beyond, nothing.
  ASSERT_TRUE(LeadingEdgeRange(diamond, kForward, 1.005f, 1.02f, 0.01f, nearest, furthest));
  EXPECT_NEAR(nearest, 0.f, 1e-6f);
  EXPECT_NEAR(furthest, 0.f, 1e-6f);
  EXPECT_FALSE(LeadingEdgeRange(diamond, kForward, 1.02f, 1.04f, 0.01f, nearest, furthest));
  EXPECT_FALSE(LeadingEdgeRange({}, kForward, 0.f, 1.f, 0.01f, nearest, furthest));
}

TEST(SegmentOutlineTest, PointsThatAreNotFiniteAreLeftOut) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector2f> points = SquareWithExtras();
  points.emplace_back(nan, 0.5f);
  EXPECT_EQ(ConvexOutline(points).size(), 4u);
  EXPECT_TRUE(std::isinf(TravelToPoint(ConvexOutline(points), {nan, 0.5f}, kForward, 0.01f)));
}

}  // namespace
}  // namespace affmap::plugins
