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
  const affmap_segmented_view joint_abi = joint.Abi();
  auto together = extractor.ComputeScene({first.Abi(), second.Abi()}, &joint_abi);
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

TEST(SceneFeaturesTest, AnObjectIsOnTheFloorWhenItReachesDownToTheFloorsHeight) {
  std::vector<Eigen::Vector3f> face;  // a box's front face, upright, from 0.10 m to 0.40 m
  for (float y = -0.2f; y <= 0.2f + 1e-4f; y += 0.01f)
    for (float z = 0.1f; z <= 0.4f + 1e-4f; z += 0.01f) face.emplace_back(1.0f, y, z);
  HandBuiltView view;
  view.sensor_origin_base[2] = 1.3f;
  view.AddSegment(face);
  for (const auto& [config, on_floor] :
       {std::pair{R"({"grouping": "rules"})", 0.f},
        std::pair{R"({"grouping": "rules", "floor_max_z_m": 0.15})", 1.f}}) {
    FeatureExtractor extractor;
    ASSERT_TRUE(extractor.Add(features_context_descriptor(), config).ok()) << config;
    auto rows = extractor.Compute(view.Abi());
    ASSERT_TRUE(rows.ok()) << rows.status().ToString();
    EXPECT_EQ((*rows)(0, Column(extractor, "object_on_floor")), on_floor) << config;
  }
}

TEST(SceneFeaturesTest, AJointViewWhoseSegmentsAreNotTheViewsIsRefused) {
  HandBuiltView view;
  view.AddSegment(Square(1.0f, 1.2f, 0.0f, 0.2f, 0.5f));
  FeatureExtractor extractor;
  ASSERT_TRUE(extractor.Add(features_paper_descriptor()).ok());
  const affmap_segmented_view single = view.Abi();
  const Status refused = extractor.ComputeScene({view.Abi(), view.Abi()}, &single).status();
  EXPECT_EQ(refused.code(), ErrorCode::kInvalidArgument);
}

/// A segmented view of hand-placed points, one segment per list of point indices.
SegmentedCloud HandSegmented(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<std::vector<uint32_t>>& segments, float sensor_z) {
  SegmentedCloud out;
  out.cloud_sensor.points = points;
  out.segmented.points_base = points;
  out.segmented.normals_base.assign(points.size(), Eigen::Vector3f::UnitZ());
  out.segmented.segment_offsets = {0};
  for (const auto& segment : segments) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (uint32_t i : segment) {
      out.segmented.segment_samples.push_back(i);
      sum += points[i];
    }
    out.segmented.segment_offsets.push_back(
        static_cast<uint32_t>(out.segmented.segment_samples.size()));
    out.segmented.centroids_base.push_back(sum / static_cast<float>(segment.size()));
  }
  out.segmented.sensor_origin_base = {0, 0, sensor_z};
  out.segmented.robot_profile_json = "{}";
  return out;
}

TEST(SceneFeaturesTest, JoinedViewsKeepEachViewsSegmentsInOrder) {
  std::vector<SegmentedCloud> views;
  views.push_back(HandSegmented({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{2}, {0, 1}}, 1.3f));
  views.push_back(HandSegmented({{5, 0, 0}, {6, 0, 0}}, {{1, 0}}, 1.4f));
  views[0].cloud_sensor.rgb = {1, 2, 3};
  const JointView joint = JoinViews(views);
  EXPECT_EQ(joint.view.points_base.size(), 5u);
  EXPECT_EQ(joint.view.segment_offsets, (std::vector<uint32_t>{0, 1, 3, 5}));
  EXPECT_EQ(joint.view.segment_samples, (std::vector<uint32_t>{2, 0, 1, 4, 3}));
  EXPECT_EQ(joint.view.points_base[4], Eigen::Vector3f(6, 0, 0));
  EXPECT_EQ(joint.view.centroids_base.size(), 3u);
  EXPECT_EQ(joint.view.sensor_origin_base.z(), 1.3f) << "the first view's sensor";
  EXPECT_TRUE(joint.rgb.empty()) << "the second view has no colour";
  views[1].cloud_sensor.rgb = {4, 5};
  EXPECT_EQ(JoinViews(views).rgb, (std::vector<uint32_t>{1, 2, 3, 4, 5}));
}

TEST(SceneFeaturesTest, EachViewGetsItsOwnRowsOfTheJointViewAnEmptyOneNone) {
  // Three views, the middle one empty: a box top, nothing, a table top 0.08 m over the box and
  // a lone post. The context columns of each view's rows are the joint view's rows in turn.
  std::vector<Eigen::Vector3f> box = Square(1.0f, 1.4f, -0.2f, 0.2f, 0.60f);
  std::vector<Eigen::Vector3f> far_side = Square(0.9f, 1.6f, -0.3f, 0.3f, 0.68f);
  const std::vector<Eigen::Vector3f> post = Square(3.0f, 3.04f, 1.0f, 1.04f, 0.9f);
  const auto first_post = static_cast<uint32_t>(far_side.size());
  far_side.insert(far_side.end(), post.begin(), post.end());
  const auto indices = [](uint32_t from, uint32_t to) {
    std::vector<uint32_t> out;
    for (uint32_t i = from; i < to; ++i) out.push_back(i);
    return out;
  };
  std::vector<SegmentedCloud> views;
  views.push_back(HandSegmented(box, {indices(0, static_cast<uint32_t>(box.size()))}, 1.3f));
  views.push_back(HandSegmented({}, {}, 1.3f));
  views.push_back(HandSegmented(
      far_side,
      {indices(0, first_post), indices(first_post, static_cast<uint32_t>(far_side.size()))}, 1.3f));
  FeatureExtractor extractor;
  ASSERT_TRUE(extractor.Add(features_paper_descriptor()).ok());
  const std::string rules = R"({"grouping": "rules"})";
  ASSERT_TRUE(extractor.Add(features_context_descriptor(), rules, FeatureScope::kScene).ok());
  auto features = ComputeSceneFeatures(views, extractor);
  ASSERT_TRUE(features.ok()) << features.status().ToString();
  ASSERT_EQ(features->size(), 3u);
  EXPECT_EQ((*features)[0].rows(), 1);
  EXPECT_EQ((*features)[1].rows(), 0);
  EXPECT_EQ((*features)[2].rows(), 2);

  const JointView joint = JoinViews(views);
  auto whole = extractor.Compute(joint.view.AbiView(joint.rgb));
  ASSERT_TRUE(whole.ok()) << whole.status().ToString();
  const Eigen::Index first_context = Column(extractor, "role_floor");
  const Eigen::Index width = whole->cols() - first_context;
  EXPECT_EQ((*features)[0].rightCols(width), whole->topRows(1).rightCols(width));
  EXPECT_EQ((*features)[2].rightCols(width), whole->bottomRows(2).rightCols(width));
  for (const Eigen::MatrixXf& rows : *features) EXPECT_TRUE(rows.allFinite()) << "a cell unwritten";
  // Known answers that do not go through JoinViews: the table top is over the box, nothing is
  // over the post; the paper's columns of the first and last views are their own, alone.
  const Eigen::Index lift_hits = Column(extractor, "lift_log_hits");
  EXPECT_GT((*features)[0](0, lift_hits), 0.f);
  EXPECT_EQ((*features)[2](1, lift_hits), 0.f);
  for (size_t v : {size_t{0}, size_t{2}}) {
    auto alone = extractor.Compute(views[v].segmented.AbiView(views[v].cloud_sensor.rgb));
    ASSERT_TRUE(alone.ok());
    EXPECT_EQ((*features)[v].leftCols(first_context), alone->leftCols(first_context)) << v;
  }
  // Without a scene-scoped plugin every view is featurised alone.
  FeatureExtractor paper_only;
  ASSERT_TRUE(paper_only.Add(features_paper_descriptor()).ok());
  auto per_view = ComputeSceneFeatures(views, paper_only);
  ASSERT_TRUE(per_view.ok());
  auto last_alone = paper_only.Compute(views[2].segmented.AbiView(views[2].cloud_sensor.rgb));
  ASSERT_TRUE(last_alone.ok());
  EXPECT_EQ((*per_view)[2], *last_alone);
}

}  // namespace
}  // namespace affmap
