// The ray caster and the Kinect v1 model: known depths, a box seen head-on, noise and dropouts.
#include "synth/sensor.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "synth/generator.h"
#include "synth/raycast.h"
#include "synth/sensor_rig.h"
#include "test_scenes.h"

namespace affmap::synth {
namespace {

using testing::BoxOnZ;
using testing::CylinderOnZ;
using testing::Object;

/// A camera at height 1 m looking straight along +x (optical z = base x).
Pose CameraLookingForward() {
  Eigen::Matrix3d R_base_optical;
  R_base_optical.col(0) = -Eigen::Vector3d::UnitY();  // optical x: right
  R_base_optical.col(1) = -Eigen::Vector3d::UnitZ();  // optical y: down
  R_base_optical.col(2) = Eigen::Vector3d::UnitX();   // optical z: forward
  Pose pose;
  pose.q = Eigen::Quaterniond(R_base_optical);
  pose.t_m = Eigen::Vector3d(0, 0, 1.0);
  return pose;
}

/// A wall whose face toward the camera is at x = face_x.
SceneObject WallAt(uint32_t id, double face_x) {
  return Object(id, "wall", {BoxOnZ(face_x + 0.05, 0, -5, 0.1, 20, 20)});
}

size_t Pixel(const Intrinsics& k, int u, int v) { return static_cast<size_t>(v) * k.width + u; }

TEST(RaycastTest, BoxAndCylinderDistances) {
  const Eigen::Vector3d origin(0, 0, 0.5), along_x(1, 0, 0);
  RayHit hit;
  ASSERT_TRUE(IntersectWithNormal(PreparePart(BoxOnZ(2, 0, 0, 1, 1, 1), origin), along_x, &hit));
  EXPECT_NEAR(hit.t, 1.5, 1e-12);
  EXPECT_NEAR(hit.normal_base.x(), -1.0, 1e-12);
  ASSERT_TRUE(
      IntersectWithNormal(PreparePart(CylinderOnZ(2, 0, 0, 0.25, 1), origin), along_x, &hit));
  EXPECT_NEAR(hit.t, 1.75, 1e-12);
  EXPECT_LT(IntersectDistance(PreparePart(CylinderOnZ(2, 1, 0, 0.25, 1), origin), along_x), 0);
  // Straight down onto the cap of a cylinder.
  ASSERT_TRUE(IntersectWithNormal(PreparePart(CylinderOnZ(0, 0, 0, 0.1, 0.2), origin),
                                  -Eigen::Vector3d::UnitZ(), &hit));
  EXPECT_NEAR(hit.t, 0.3, 1e-12);
  EXPECT_NEAR(hit.normal_base.z(), 1.0, 1e-12);
}

TEST(RaycastTest, YawedBoxEntryFace) {
  const double yaw = 0.5;
  const Eigen::Vector3d origin(0, 0, 0.5);
  RayHit hit;
  ASSERT_TRUE(IntersectWithNormal(PreparePart(BoxOnZ(2, 0, 0, 1, 1, 1, yaw), origin),
                                  Eigen::Vector3d::UnitX(), &hit));
  // The ray from the left enters the face whose outward normal is -x rotated by the yaw.
  EXPECT_NEAR(hit.normal_base.x(), -std::cos(yaw), 1e-12);
  EXPECT_NEAR(hit.normal_base.y(), -std::sin(yaw), 1e-12);
  EXPECT_NEAR(hit.t, 2.0 - 0.5 / std::cos(yaw), 1e-12);
}

TEST(SensorTest, PlaneAtKnownDepth) {
  const Intrinsics k;
  const Cloud cloud = RenderView({WallAt(7, 2.0)}, CameraLookingForward(), k, 1, 2);
  ASSERT_EQ(cloud.width, 640u);
  ASSERT_EQ(cloud.height, 480u);
  double sum = 0.0;
  size_t finite = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (!IsFinitePoint(cloud.points[i])) continue;
    ++finite;
    sum += cloud.points[i].z();
    ASSERT_NEAR(cloud.points[i].z(), 2.0, 0.05);
    ASSERT_EQ(cloud.label[i], 7u);
    const int u = static_cast<int>(i % k.width);
    ASSERT_NEAR(cloud.points[i].x(), (u - k.cx) * cloud.points[i].z() / k.fx, 1e-5);
  }
  EXPECT_GT(finite, cloud.size() * 99 / 100);
  EXPECT_NEAR(sum / finite, 2.0, 0.003);
}

TEST(SensorTest, BoxSeenHeadOn) {
  const Intrinsics k;
  // A 0.4 m cube whose front face is 1.3 m ahead, centred on the optical axis, before a wall.
  const SceneObject box = Object(3, "box", {BoxOnZ(1.5, 0, 0.8, 0.4, 0.4, 0.4)});
  const Cloud cloud = RenderView({WallAt(2, 3.0), box}, CameraLookingForward(), k, 1, 2);
  const size_t centre = Pixel(k, 320, 240);
  EXPECT_EQ(cloud.label[centre], 3u);
  EXPECT_NEAR(cloud.points[centre].z(), 1.3, 0.02);
  EXPECT_EQ(cloud.label[Pixel(k, 100, 240)], 2u);
  // The face spans 2 * 525 * 0.2 / 1.3 = 161.5 px across the centre row.
  int box_pixels = 0;
  for (int u = 0; u < k.width; ++u) box_pixels += cloud.label[Pixel(k, u, 240)] == 3u;
  EXPECT_NEAR(box_pixels, 161.5, 4.0);
  EXPECT_NE(cloud.rgb[centre], 0u);
}

TEST(SensorTest, NothingHitIsBlackAndUnlabelled) {
  const Cloud cloud = RenderView({}, CameraLookingForward(), Intrinsics{}, 1, 2);
  for (size_t i = 0; i < cloud.size(); i += 997) {
    EXPECT_FALSE(IsFinitePoint(cloud.points[i]));
    EXPECT_EQ(cloud.rgb[i], 0u);
    EXPECT_EQ(cloud.label[i], 0u);
  }
}

TEST(SensorTest, DepthModelRangeAndMillimetres) {
  Random random(5);
  const KinectModel model;
  EXPECT_TRUE(std::isnan(SimulateKinectDepthM(0.45, model, random)));
  EXPECT_TRUE(std::isnan(SimulateKinectDepthM(4.7, model, random)));
  for (double z : {0.8, 1.5, 3.0, 4.2}) {
    const double measured = SimulateKinectDepthM(z, model, random);
    EXPECT_NEAR(measured * 1000.0, std::round(measured * 1000.0), 1e-6);
    EXPECT_NEAR(measured, z, 6 * AxialNoiseSigmaM(z) + z * z / 348.0);
  }
  EXPECT_NEAR(AxialNoiseSigmaM(0.4), 0.0012, 1e-12);
  EXPECT_NEAR(AxialNoiseSigmaM(2.4), 0.0012 + 0.0019 * 4.0, 1e-12);
}

TEST(SensorTest, GeneratedViewDropsAboutOnePercentAndIsFast) {
  auto scene = GenerateScene(3, 2, RobotProfile{});
  ASSERT_TRUE(scene.ok()) << scene.status().ToString();
  const auto start = std::chrono::steady_clock::now();
  const Cloud cloud =
      RenderView(scene->objects, scene->views[0].T_base_sensor, scene->intrinsics, 11, 12);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "one 640x480 view of " << scene->objects.size() << " objects: " << seconds << " s\n";
  size_t hit = 0, dropped = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.rgb[i] == 0) continue;  // nothing hit
    ++hit;
    dropped += !IsFinitePoint(cloud.points[i]);
  }
  ASSERT_GT(hit, 0u);
  EXPECT_GT(dropped, cloud.size() / 400);  // out-of-range returns add to the edge dropouts
  EXPECT_LT(seconds, 2.0);
}

TEST(SensorRigTest, CameraPoseLooksDownAndPans) {
  const double pitch = 0.6, pan = 0.3;
  const Pose pose = HeadCameraPose(1.3, pitch, pan);
  const Eigen::Vector3d forward = pose.q * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(std::asin(-forward.z()), pitch, 1e-12);
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()), pan, 1e-12);
  EXPECT_NEAR((pose.q * Eigen::Vector3d::UnitX()).z(), 0.0, 1e-12) << "no roll";
  EXPECT_NEAR(pose.t_m.z(), 1.3, 1e-12);
}

TEST(SensorRigTest, PansAreDistinctAndInRange) {
  Random random(9);
  const HeadRig rig = SampleHeadRig(random, 3);
  ASSERT_EQ(rig.pan_rad.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(rig.pan_rad[i]), kMaxHeadPanRad);
    if (i > 0) {
      EXPECT_GT(rig.pan_rad[i], rig.pan_rad[i - 1]);
    }
  }
  EXPECT_GE(rig.camera_height_m, 1.2);
  EXPECT_LE(rig.camera_height_m, 1.4);
}

}  // namespace
}  // namespace affmap::synth
