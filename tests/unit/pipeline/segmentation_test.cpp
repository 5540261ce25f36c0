#include <gtest/gtest.h>

#include <set>

#include "segmentation/segmentation.h"

namespace affmap {
namespace {

/// An organised 160 x 120 view of two planes meeting at a right angle in a ridge towards the
/// sensor (z = 2 + |x|, like the corner of a box), sensor at the origin looking along +z, with a
/// NaN hole.
Cloud TwoPlanes() {
  Cloud cloud;
  cloud.width = 160;
  cloud.height = 120;
  const float f = 130.f;
  for (uint32_t v = 0; v < cloud.height; ++v) {
    for (uint32_t u = 0; u < cloud.width; ++u) {
      const Eigen::Vector3f ray((u - 79.5f) / f, (v - 59.5f) / f, 1.f);
      Eigen::Vector3f p = ray * (2.f / (1.f - std::abs(ray.x())));
      if (u > 10 && u < 20 && v > 10 && v < 20) p = Eigen::Vector3f::Constant(NAN);
      cloud.points.push_back(p);
    }
  }
  return cloud;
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
}

}  // namespace
}  // namespace affmap
