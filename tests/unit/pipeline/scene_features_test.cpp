// Known answers of a scene's views featurised together: what one view misses and the other
// shows reaches the scene-scoped plugin (features_context), while the view-scoped ones see
// each view alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hand_built_view.h"
#include "pipeline/feature_extractor.h"
#include "pipeline/view_pipeline.h"

extern "C" const affmap_plugin_descriptor* features_paper_descriptor(void);
extern "C" const affmap_plugin_descriptor* features_context_descriptor(void);

namespace affmap {
namespace {

/// The horizontal square [x0, x1] x [y0, y1] at height z, a point every 0.01 m.
std::vector<Eigen::Vector3f> Square(float x0, float x1, float y0, float y1, float z) {
  std::vector<Eigen::Vector3f> points;
  for (float x = x0; x <= x1 + 1e-4f; x += 0.01f)
    for (float y = y0; y <= y1 + 1e-4f; y += 0.01f) points.emplace_back(x, y, z);
  return points;
}

Eigen::Index Column(const FeatureExtractor& extractor, const std::string& name) {
  const auto& names = extractor.feature_names();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return it - names.begin();
}

TEST(SceneFeaturesTest, ATableTopOnlyTheOtherViewSeesBlocksTheBoxsLift) {
  const std::vector<Eigen::Vector3f> box_top = Square(1.0f, 1.4f, -0.2f, 0.2f, 0.60f);
  const std::vector<Eigen::Vector3f> table_top = Square(0.9f, 1.6f, -0.3f, 0.3f, 0.68f);
  HandBuiltView first, second, joint;  // the box, then the table top 0.08 m over it
  for (HandBuiltView* view : {&first, &second, &joint}) view->sensor_origin_base[2] = 1.3f;
  first.AddSegment(box_top);
  second.AddSegment(table_top);
  joint.AddSegment(box_top);
  joint.AddSegment(table_top);

  FeatureExtractor extractor;
  ASSERT_TRUE(extractor.Add(features_paper_descriptor()).ok());
  // The rules alone: the learned pairs would take two lone floating squares for one object.
  const std::string rules = R"({"grouping": "rules"})";
  ASSERT_TRUE(extractor.Add(features_context_descriptor(), rules, FeatureScope::kScene).ok());
  auto alone = extractor.Compute(first.Abi());
  auto together = extractor.ComputeScene({first.Abi(), second.Abi()}, joint.Abi());
  ASSERT_TRUE(alone.ok()) << alone.status().ToString();
  ASSERT_TRUE(together.ok()) << together.status().ToString();
  ASSERT_EQ(together->size(), 2u);
  ASSERT_EQ((*together)[0].rows(), 1);
  ASSERT_EQ((*together)[1].rows(), 1);

  const Eigen::Index lift_hits = Column(extractor, "lift_log_hits");
  EXPECT_EQ((*alone)(0, lift_hits), 0.f) << "alone, the box has nothing over it";
  EXPECT_GT((*together)[0](0, lift_hits), 0.f) << "the other view's table top is over it";
  // The paper's features see each view alone: the box's occupancy has no table top above.
  const Eigen::Index last_paper = Column(extractor, "occupancy_above_right");
  EXPECT_EQ((*together)[0].leftCols(last_paper + 1), alone->leftCols(last_paper + 1));
  EXPECT_EQ((*together)[0](0, Column(extractor, "occupancy_above_front")), 0.f);
}

TEST(SceneFeaturesTest, AJointViewWhoseSegmentsAreNotTheViewsIsRefused) {
  HandBuiltView view;
  view.AddSegment(Square(1.0f, 1.2f, 0.0f, 0.2f, 0.5f));
  FeatureExtractor extractor;
  ASSERT_TRUE(extractor.Add(features_paper_descriptor()).ok());
  const Status refused = extractor.ComputeScene({view.Abi(), view.Abi()}, view.Abi()).status();
  EXPECT_EQ(refused.code(), ErrorCode::kInvalidArgument);
}

TEST(SceneFeaturesTest, JoinedViewsKeepEachViewsSegmentsInOrder) {
  Cloud first_cloud, second_cloud;
  first_cloud.points.resize(3, Eigen::Vector3f::Zero());
  second_cloud.points.resize(2, Eigen::Vector3f::Zero());
  first_cloud.rgb = {1, 2, 3};
  SegmentedView first, second;
  first.points_base = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  first.normals_base = first.points_base;
  first.segment_offsets = {0, 1, 3};  // segments {2}, {0, 1}
  first.segment_samples = {2, 0, 1};
  first.centroids_base = {{2, 0, 0}, {0.5f, 0, 0}};
  first.sensor_origin_base = {0, 0, 1.3f};
  second.points_base = {{5, 0, 0}, {6, 0, 0}};
  second.normals_base = second.points_base;
  second.segment_offsets = {0, 2};  // segment {1, 0}
  second.segment_samples = {1, 0};
  second.centroids_base = {{5.5f, 0, 0}};
  second.sensor_origin_base = {0, 0, 1.4f};

  const JointView joint = JoinViews({&first, &second}, {&first_cloud, &second_cloud});
  EXPECT_EQ(joint.view.points_base.size(), 5u);
  EXPECT_EQ(joint.view.segment_offsets, (std::vector<uint32_t>{0, 1, 3, 5}));
  EXPECT_EQ(joint.view.segment_samples, (std::vector<uint32_t>{2, 0, 1, 4, 3}));
  EXPECT_EQ(joint.view.points_base[4], Eigen::Vector3f(6, 0, 0));
  EXPECT_EQ(joint.view.centroids_base.size(), 3u);
  EXPECT_EQ(joint.view.sensor_origin_base.z(), 1.3f) << "the first view's sensor";
  EXPECT_TRUE(joint.rgb.empty()) << "the second view has no colour";
  second_cloud.rgb = {4, 5};
  EXPECT_EQ(JoinViews({&first, &second}, {&first_cloud, &second_cloud}).rgb,
            (std::vector<uint32_t>{1, 2, 3, 4, 5}));
}

}  // namespace
}  // namespace affmap
