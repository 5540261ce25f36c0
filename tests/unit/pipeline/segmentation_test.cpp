#include "segmentation/segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace affmap {
namespace {

/// An organised 160 x 120 view from a sensor at the origin looking along +z (focal length 130
/// pixels): point_of(ray, u, v) gives the point of pixel (u, v), whose ray has z = 1.
template <typename PointOf>
Cloud OrganisedView(PointOf point_of) {
  Cloud cloud;
  cloud.width = 160;
  cloud.height = 120;
  const float f = 130.f;
  for (uint32_t v = 0; v < cloud.height; ++v) {
    for (uint32_t u = 0; u < cloud.width; ++u) {
      const Eigen::Vector3f ray((u - 79.5f) / f, (v - 59.5f) / f, 1.f);
      cloud.points.push_back(point_of(ray, u, v));
    }
  }
  return cloud;
}

/// Two planes meeting at a right angle in a ridge towards the sensor (z = 2 + |x|, like the
/// corner of a box), with a NaN hole.
Cloud TwoPlanes() {
  return OrganisedView([](const Eigen::Vector3f& ray, uint32_t u, uint32_t v) {
    if (u > 10 && u < 20 && v > 10 && v < 20) return Eigen::Vector3f::Constant(NAN).eval();
    return (ray * (2.f / (1.f - std::abs(ray.x())))).eval();
  });
}

TEST(SegmentationTest, OrganisedPathSeparatesTwoPlanesAndSkipsNaN) {
  const Cloud cloud = TwoPlanes();
  SegmentationConfig config;
  auto result = SegmentOrganised(cloud, config);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_EQ(result->point_segment.size(), cloud.size());
  // Each big segment must lie on one plane.
  std::vector<uint32_t> big;
  for (int s = 0; s < result->num_segments(); ++s) {
    if (result->segment_point_counts[s] > 1000) big.push_back(s);
  }
  ASSERT_EQ(big.size(), 2u);
  for (uint32_t s : big) {
    std::set<bool> left_plane;
    for (size_t i = 0; i < cloud.size(); ++i) {
      // Points within 2 cm of the ridge may go either way.
      if (result->point_segment[i] == static_cast<int32_t>(s) && std::abs(cloud.points[i].x()) > 0.02f) {
        left_plane.insert(cloud.points[i].x() < 0);
      }
    }
    EXPECT_EQ(left_plane.size(), 1u) << "segment " << s << " mixes the two planes";
  }
  EXPECT_EQ(result->point_segment[15 * cloud.width + 15], -1);  // the NaN hole
}

/// A wall 2 m ahead, 2.4 x 1.8 m, its depth jittered by up to 2 mm per pixel (so no cell's
/// curvature is zero).
Cloud Wall() {
  return OrganisedView([](const Eigen::Vector3f& ray, uint32_t u, uint32_t v) {
    const uint32_t hash = (u * 73856093u) ^ (v * 19349663u);
    const float depth_m = 2.f + 0.004f * (static_cast<float>(hash % 1000) / 999.f - 0.5f);
    return (ray * depth_m).eval();
  });
}

/// The largest distance between two sample points (cells) of one segment.
float LargestSegmentDiameterM(const Cloud& cloud, const Segmentation& segmentation) {
  float largest_m = 0.f;
  for (const auto& samples : segmentation.segment_samples) {
    for (size_t a = 0; a < samples.size(); ++a) {
      for (size_t b = a + 1; b < samples.size(); ++b) {
        const float d_m = (cloud.points[samples[a]] - cloud.points[samples[b]]).norm();
        largest_m = std::max(largest_m, d_m);
      }
    }
  }
  return largest_m;
}

/// The cells in any segment.
size_t SegmentedCells(const Segmentation& segmentation) {
  size_t cells = 0;
  for (const auto& samples : segmentation.segment_samples) cells += samples.size();
  return cells;
}

TEST(SegmentationTest, RegroupedComponentsStopAtTheirRadius) {
  const Cloud cloud = Wall();
  SegmentationConfig config;
  // No cell but a seed grows a region, so regions hold at most 9 cells and all dissolve: region
  // growing leaves the whole wall to the regroup.
  config.curvature_threshold = 1e-9;
  config.min_segment_points = 12;
  config.max_residual_radius_m = 0.0;
  auto unbounded = SegmentOrganised(cloud, config);
  ASSERT_TRUE(unbounded.ok()) << unbounded.status().ToString();
  EXPECT_GT(LargestSegmentDiameterM(cloud, *unbounded), 2.5f);  // the 2.4 x 1.8 m wall
  config.max_residual_radius_m = 0.3;
  auto bounded = SegmentOrganised(cloud, config);
  ASSERT_TRUE(bounded.ok()) << bounded.status().ToString();
  // Every cell lies within 0.3 m of its component's first one.
  EXPECT_LE(LargestSegmentDiameterM(cloud, *bounded), 0.6f + 1e-4f);
  EXPECT_GT(bounded->num_segments(), unbounded->num_segments());
  // With no component too small to keep, the bound loses no cell.
  config.min_residual_points = 1;
  auto every_cell = SegmentOrganised(cloud, config);
  ASSERT_TRUE(every_cell.ok()) << every_cell.status().ToString();
  EXPECT_EQ(SegmentedCells(*every_cell), SegmentedCells(*unbounded));
}

TEST(SegmentationTest, PclPathSegmentsAnUnorganisedCloud) {
  Cloud organised = TwoPlanes();
  Cloud cloud;
  for (const auto& p : organised.points) {
    if (IsFinitePoint(p)) cloud.points.push_back(p);
  }
  cloud.width = static_cast<uint32_t>(cloud.points.size());
  SegmentationConfig config;
  config.min_segment_points = 200;
  auto result = SegmentCloud(cloud, config);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_GE(result->num_segments(), 2);
  EXPECT_LE(result->num_segments(), 6);
}

TEST(SegmentationTest, ConfigValidationNamesTheField) {
  SegmentationConfig config;
  config.smoothness_angle_deg = 120;
  Status status = config.Validate();
  EXPECT_EQ(status.code(), ErrorCode::kInvalidValue);
  EXPECT_NE(status.message().find("smoothness_angle_deg"), std::string::npos);
  for (double radius_m : {-0.1, 10.0, static_cast<double>(NAN)}) {
    config = SegmentationConfig();
    config.max_residual_radius_m = radius_m;
    status = config.Validate();
    EXPECT_EQ(status.code(), ErrorCode::kInvalidValue);
    EXPECT_NE(status.message().find("max_residual_radius_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace affmap
