// Known answers for the footprint, bounding box and positive-volume overlap tests.
#include "synth/geometry.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "test_scenes.h"

namespace affmap::synth {
namespace {

using testing::BoxOnZ;
using testing::CylinderOnZ;

const Eigen::Vector3d kNoOffset = Eigen::Vector3d::Zero();
constexpr double kQuarterPi = std::numbers::pi / 4.0;

TEST(GeometryTest, BoxesTouchingFacesDoNotOverlap) {
  const Part a = BoxOnZ(0, 0, 0, 1, 1, 1), b = BoxOnZ(1.0, 0, 0, 1, 1, 1);
  EXPECT_FALSE(PartsOverlap(a, kNoOffset, b));
  EXPECT_TRUE(PartsOverlap(a, {0.001, 0, 0}, b));
  EXPECT_FALSE(PartsOverlap(a, {5e-7, 0, 0}, b)) << "below the 1e-6 m threshold";
}

TEST(GeometryTest, StackedBoxesDoNotOverlap) {
  const Part bottom = BoxOnZ(0, 0, 0, 1, 1, 0.5), top = BoxOnZ(0.2, 0, 0.5, 0.5, 0.5, 0.5);
  EXPECT_FALSE(PartsOverlap(top, kNoOffset, bottom));
  EXPECT_TRUE(PartsOverlap(top, {0, 0, -0.01}, bottom));
}

TEST(GeometryTest, YawedBoxCornerPokesIntoSquare) {
  const Part square = BoxOnZ(0, 0, 0, 1, 1, 1);
  const double corner = std::sqrt(0.5);  // centre to corner of a unit square
  EXPECT_TRUE(
      PartsOverlap(BoxOnZ(0.5 + corner - 0.01, 0, 0, 1, 1, 1, kQuarterPi), kNoOffset, square));
  EXPECT_FALSE(
      PartsOverlap(BoxOnZ(0.5 + corner + 0.01, 0, 0, 1, 1, 1, kQuarterPi), kNoOffset, square));
}

TEST(GeometryTest, SeparatingAxisBeatsBoundingBoxes) {
  // Axis-aligned bounds overlap, but the 45-degree box's face separates them along the diagonal.
  const Part square = BoxOnZ(0, 0, 0, 1, 1, 1);
  const Part diamond = BoxOnZ(0.9, 0.9, 0, 1, 1, 1, kQuarterPi);
  EXPECT_FALSE(PartsOverlap(diamond, kNoOffset, square));
  EXPECT_TRUE(PartsOverlap(diamond, {-0.1, -0.1, 0}, square));
}

TEST(GeometryTest, CylinderNearBoxCornerUsesClosestPoint) {
  const Part box = BoxOnZ(0, 0, 0, 1, 1, 1);
  EXPECT_TRUE(PartsOverlap(CylinderOnZ(0.56, 0.56, 0, 0.1, 1), kNoOffset, box));   // 0.085 away
  EXPECT_FALSE(PartsOverlap(CylinderOnZ(0.58, 0.58, 0, 0.1, 1), kNoOffset, box));  // 0.113 away
  EXPECT_TRUE(PartsOverlap(CylinderOnZ(0.0, 0.0, 0.5, 0.1, 1), kNoOffset, box));   // inside
}

TEST(GeometryTest, CylindersCompareCentreDistance) {
  const Part a = CylinderOnZ(0, 0, 0, 0.1, 1);
  EXPECT_TRUE(PartsOverlap(a, kNoOffset, CylinderOnZ(0.199, 0, 0, 0.1, 1)));
  EXPECT_FALSE(PartsOverlap(a, kNoOffset, CylinderOnZ(0.2, 0, 0, 0.1, 1)));
  EXPECT_FALSE(PartsOverlap(a, kNoOffset, CylinderOnZ(0.1, 0, 1.0, 0.1, 1))) << "on top";
}

TEST(GeometryTest, ObjectBoxFollowsSharedYaw) {
  const double yaw = 0.3;
  SceneObject table = testing::Table(1, 0, 0, 1.2, 0.6);
  for (Part& part : table.parts) {
    const Eigen::Vector2d xy = Eigen::Rotation2Dd(yaw) * part.centre_m.head<2>();
    part.centre_m.head<2>() = xy;
    part.yaw_rad = yaw;
  }
  const ObjectBox box = ComputeObjectBox(table);
  EXPECT_NEAR(box.footprint.half_size_m.x(), 0.6, 1e-12);
  EXPECT_NEAR(box.footprint.half_size_m.y(), 0.3, 1e-12);
  EXPECT_NEAR(box.footprint.centre_m.norm(), 0.0, 1e-12);
  EXPECT_NEAR(box.bottom_z_m, 0.0, 1e-12);
  EXPECT_NEAR(box.top_z_m, 0.74, 1e-12);
}

TEST(GeometryTest, SmallestDimension) {
  EXPECT_DOUBLE_EQ(PartSmallestDimension(BoxOnZ(0, 0, 0, 0.3, 0.2, 0.05)), 0.05);
  EXPECT_DOUBLE_EQ(PartSmallestDimension(CylinderOnZ(0, 0, 0, 0.03, 0.12)), 0.06);
}

}  // namespace
}  // namespace affmap::synth
