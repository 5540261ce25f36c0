// Known answers of what the sensor saw along a ray (plugins/features_context/view_visibility.h):
// a wall 2 m in front of the sensor hides what lies behind it and shows what lies before it.
#include "features_context/view_visibility.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "hand_built_view.h"

namespace affmap::plugins {
namespace {

/// A sensor at (0, 0, 1) facing a wall: the plane x = 2 m from y = -1 to 1 and z = 0 to 2,
/// every 0.01 m.
HandBuiltView WallView() {
  HandBuiltView view;
  view.sensor_origin_base[2] = 1.f;
  std::vector<Eigen::Vector3f> wall;
  for (int j = 0; j <= 200; ++j) {
    for (int k = 0; k <= 200; ++k) wall.emplace_back(2.f, -1.f + 0.01f * j, 0.01f * k);
  }
  view.AddSegment(wall);
  return view;
}

TEST(ViewVisibilityTest, AWallShowsTheSpaceBeforeItAndHidesTheSpaceBehindIt) {
  const HandBuiltView scene = WallView();
  const ViewVisibility visibility(scene.Abi());
  constexpr float kToleranceM = 0.02f;
  EXPECT_EQ(visibility.SightOf({1.0f, 0.3f, 0.5f}, kToleranceM), Sight::kFree);
  EXPECT_EQ(visibility.SightOf({1.9f, -0.5f, 1.5f}, kToleranceM), Sight::kFree);
  EXPECT_EQ(visibility.SightOf({2.0f, 0.3f, 0.5f}, kToleranceM), Sight::kSurface);
  EXPECT_EQ(visibility.SightOf({2.1f, 0.3f, 0.5f}, kToleranceM), Sight::kHidden);
  EXPECT_EQ(visibility.SightOf({4.0f, -0.8f, 0.2f}, kToleranceM), Sight::kHidden);
}

TEST(ViewVisibilityTest, WhereNoPointLiesNothingIsSeen) {
  const HandBuiltView scene = WallView();
  const ViewVisibility visibility(scene.Abi());
  EXPECT_EQ(visibility.SightOf({-1.0f, 0.f, 1.f}, 0.02f), Sight::kNoReturn) << "behind the sensor";
  EXPECT_EQ(visibility.SightOf({1.0f, 3.f, 1.f}, 0.02f), Sight::kNoReturn) << "beside the wall";
  EXPECT_EQ(visibility.SightOf({0.f, 0.f, 1.f}, 0.02f), Sight::kNoReturn) << "the sensor itself";
}

TEST(ViewVisibilityTest, TheSurfaceToleranceGrowsWithTheSquareOfTheRange) {
  // 3 mm per square metre of noise beside the 0.02 m asked for: 0.012 m at 2 m, 0.048 m at 4 m
  // (a tolerance linear in the range, or constant, would take 0.06 m behind the far wall for
  // hidden).
  HandBuiltView scene = WallView();
  std::vector<Eigen::Vector3f> far_wall;  // the plane y = -4 m, x from -1 to 1, z from 0 to 2
  for (int i = 0; i <= 200; ++i) {
    for (int k = 0; k <= 200; ++k) far_wall.emplace_back(-1.f + 0.01f * i, -4.f, 0.01f * k);
  }
  scene.AddSegment(far_wall);
  const ViewVisibility visibility(scene.Abi());
  EXPECT_EQ(visibility.SightOf({2.025f, 0.f, 1.f}, 0.02f), Sight::kSurface);
  EXPECT_EQ(visibility.SightOf({2.045f, 0.f, 1.f}, 0.02f), Sight::kHidden);
  EXPECT_EQ(visibility.SightOf({1.975f, 0.f, 1.f}, 0.02f), Sight::kSurface);
  EXPECT_EQ(visibility.SightOf({1.955f, 0.f, 1.f}, 0.02f), Sight::kFree);
  EXPECT_EQ(visibility.SightOf({0.f, -4.06f, 1.f}, 0.02f), Sight::kSurface);
  EXPECT_EQ(visibility.SightOf({0.f, -4.08f, 1.f}, 0.02f), Sight::kHidden);
  EXPECT_EQ(visibility.SightOf({0.f, -3.94f, 1.f}, 0.02f), Sight::kSurface);
  EXPECT_EQ(visibility.SightOf({0.f, -3.92f, 1.f}, 0.02f), Sight::kFree);
}

TEST(ViewVisibilityTest, NonFinitePointsAreLeftOut) {
  // A NaN or an infinite coordinate across the ray would reach the bin's integer conversion
  // (undefined behaviour, which the sanitizer build reports) were such points not left out.
  HandBuiltView scene = WallView();
  scene.AddSegment({{2.f, NAN, 1.f}, {2.f, INFINITY, 1.f}, {NAN, NAN, NAN}, {0.5f, 0.f, 1.f}});
  const ViewVisibility visibility(scene.Abi());
  EXPECT_EQ(visibility.SightOf({1.0f, 0.f, 1.f}, 0.02f), Sight::kHidden) << "behind 0.5 m";
  EXPECT_EQ(visibility.SightOf({1.0f, 0.3f, 0.5f}, 0.02f), Sight::kFree);
}

}  // namespace
}  // namespace affmap::plugins
