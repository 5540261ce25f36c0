// Known answers of the object evidence (plugins/features_context/object_hypotheses.h) on
// hand-built views: what blocks a lift and what only stands beside.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "classifier_gbt/boosted_model.h"
#include "features_context/grouping_model.h"
#include "features_context/object_hypotheses.h"
#include "features_context/segment_pairs.h"
#include "hand_built_view.h"

namespace affmap::plugins {
namespace {

/// A face of an axis-aligned box.
enum class Face { kTop, kFront /* the -x face */ };

/// The points of one face of the box [min, max], every 0.01 m.
std::vector<Eigen::Vector3f> FacePoints(const Eigen::Vector3f& min, const Eigen::Vector3f& max,
                                        Face face) {
  constexpr float kSpacingM = 0.01f;
  const auto steps = [](float from, float to) {
    return static_cast<int>(std::lround((to - from) / kSpacingM));
  };
  std::vector<Eigen::Vector3f> points;
  if (face == Face::kTop) {
    for (int i = 0; i <= steps(min.x(), max.x()); ++i)
      for (int j = 0; j <= steps(min.y(), max.y()); ++j)
        points.emplace_back(min.x() + i * kSpacingM, min.y() + j * kSpacingM, max.z());
  } else {
    for (int j = 0; j <= steps(min.y(), max.y()); ++j)
      for (int k = 0; k <= steps(min.z(), max.z()); ++k)
        points.emplace_back(min.x(), min.y() + j * kSpacingM, min.z() + k * kSpacingM);
  }
  return points;
}

/// A view whose sensor stands where a PR2's head would, 1.3 m over the base.
HandBuiltView HeadView() {
  HandBuiltView view;
  view.sensor_origin_base[2] = 1.3f;
  return view;
}

/// The hypotheses of a view grouped by the rules alone (no pair model).
ViewHypotheses RuleHypotheses(const affmap_segmented_view& view) {
  return BuildHypotheses(view, ComputeSegmentStats(view), ProfileLimits{}, HypothesisConfig{});
}

TEST(ObjectEvidenceTest, ATableLegBesideASeatDoesNotBlockItsLift) {
  HandBuiltView scene = HeadView();
  // A chair seat 0.4 x 0.4 m at 0.45 m (its edge at y = 0.205 m, in the 2 cm cells 10 from
  // y = 0.20 m), tucked under a table top at 0.73 m (0.28 m over it: beyond the 0.10 m lift
  // clearance), one of whose legs rises 3 mm beside the seat's edge. In the seat's edge cells the
  // leg's voxel means lie 8 mm from the seat's, within the half-voxel "over" radius.
  scene.AddSegment(FacePoints({1.005f, -0.195f, 0.41f}, {1.405f, 0.205f, 0.45f}, Face::kTop));
  scene.AddSegment(FacePoints({1.205f, 0.208f, 0.0f}, {1.245f, 0.248f, 0.70f}, Face::kFront));
  scene.AddSegment(FacePoints({1.1f, 0.2f, 0.70f}, {2.1f, 1.0f, 0.73f}, Face::kTop));
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]) << "the leg is not the seat's";
  EXPECT_EQ(h.objects[h.segment_object[0]].lift_hits, 0)
      << "the leg's cells over the seat's edge reach down beside it";
}

TEST(ObjectEvidenceTest, ATableTopJustOverABoxBlocksItsLift) {
  HandBuiltView scene = HeadView();
  scene.AddSegment(
      FacePoints({1.0f, -0.2f, 0.0f}, {1.4f, 0.2f, 0.60f}, Face::kTop));  // box top, 0.60 m
  scene.AddSegment(
      FacePoints({0.9f, -0.3f, 0.66f}, {1.6f, 0.3f, 0.68f}, Face::kTop));  // 0.08 m over it
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  EXPECT_GT(h.objects[h.segment_object[0]].lift_hits, 0);
}

TEST(ObjectEvidenceTest, ATopThatReachesDownElsewhereStillBlocksTheBoxUnderIt) {
  HandBuiltView scene = HeadView();
  scene.AddSegment(
      FacePoints({1.0f, -0.2f, 0.0f}, {1.4f, 0.2f, 0.60f}, Face::kTop));  // box top, 0.60 m
  // A table top 0.08 m over the box and one of its legs, 0.2 m away, in one segment: the
  // segment reaches the floor, but not in the box's columns.
  std::vector<Eigen::Vector3f> table =
      FacePoints({0.9f, -0.3f, 0.66f}, {1.6f, 0.5f, 0.68f}, Face::kTop);
  const auto leg = FacePoints({1.2f, 0.42f, 0.0f}, {1.24f, 0.46f, 0.68f}, Face::kFront);
  table.insert(table.end(), leg.begin(), leg.end());
  scene.AddSegment(table);
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  EXPECT_GT(h.objects[h.segment_object[0]].lift_hits, 0);
}

TEST(ObjectEvidenceTest, APostBesideATopsEdgeBlocksOnlyThePushTowardsIt) {
  HandBuiltView scene = HeadView();
  // A top 0.4 x 0.4 m at 0.73 m whose left edge is at y = 0.205 m, and an upright post 13 mm
  // beyond it (a chair back along a table's edge). Both share the 2 cm cells of y 0.20-0.22 m,
  // so the voxel rows alone put the post 2 cm ahead of the top along x.
  scene.AddSegment(FacePoints({1.005f, -0.195f, 0.73f}, {1.405f, 0.205f, 0.73f}, Face::kTop));
  scene.AddSegment(FacePoints({1.2f, 0.218f, 0.60f}, {1.2f, 0.226f, 0.90f}, Face::kFront));
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]) << "the post is not the top's";
  const ObjectHypothesis& top = h.objects[h.segment_object[0]];
  EXPECT_EQ(top.push_hits[0], 0) << "the post is beside the forward path";
  EXPECT_GT(top.push_free_m[0], ProfileLimits{}.block_clearance_m);
  EXPECT_GT(top.push_hits[1], 0) << "the post is 13 mm to the left";
  EXPECT_LT(top.push_free_m[1], 0.02f);
}

TEST(ObjectEvidenceTest, LowerBoxesBehindAndBesideATallerOneBlockItsPushesAsASolidPrism) {
  HandBuiltView scene = HeadView();
  // Three boxes on the floor of which the view shows only the tops: a 0.70 m one, a 0.50 m one
  // 0.06 m behind it and a 0.30 m one 0.04 m to its right. No visible cell of the tall box
  // shares a 2 cm layer with the others, so the rows of its cells miss both blocks. As a solid
  // prism (its outline, from the floor, since nothing supports it, to its top) it meets them.
  scene.AddSegment(FacePoints({1.0f, -0.2f, 0.0f}, {1.4f, 0.2f, 0.70f}, Face::kTop));
  scene.AddSegment(FacePoints({1.46f, -0.2f, 0.0f}, {1.8f, 0.2f, 0.50f}, Face::kTop));
  scene.AddSegment(FacePoints({1.0f, -0.54f, 0.0f}, {1.4f, -0.24f, 0.30f}, Face::kTop));
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  ASSERT_NE(h.segment_object[0], h.segment_object[2]);
  const ObjectHypothesis& box = h.objects[h.segment_object[0]];
  EXPECT_EQ(box.num_supporters, 0);
  EXPECT_EQ(box.push_hits[0], 0) << "the rows of the visible cells miss the box behind";
  EXPECT_EQ(box.push_hits[3], 0) << "and the one to the right";
  // The free travel is measured between voxel means, which lie up to 1 cm inside the faces.
  EXPECT_GT(box.prism_hits[0], 0);
  EXPECT_NEAR(box.prism_free_m[0], 0.065f, 0.011f);
  EXPECT_GT(box.prism_hits[3], 0);
  EXPECT_NEAR(box.prism_free_m[3], 0.05f, 0.011f);
  for (int d : {1, 2}) {
    EXPECT_EQ(box.prism_hits[d], 0) << "direction " << d;
    EXPECT_GT(box.prism_free_m[d], ProfileLimits{}.block_clearance_m) << "direction " << d;
  }
}

TEST(ObjectEvidenceTest, TheSpaceBehindABoxIsUnseenAndTheSpaceBeforeItIsSeenFree) {
  HandBuiltView scene = HeadView();
  // A 0.5 m box 1 m ahead of the head, its top and front face seen, on a floor seen from 0.5 m
  // to 2.5 m ahead around it. Every ray into the 0.10 m behind it meets the box first, but those
  // into the top layer of cells (centred just over the box's top); the rays into the 0.10 m
  // before it end on its front face.
  scene.AddSegment(FacePoints({1.0f, -0.2f, 0.0f}, {1.4f, 0.2f, 0.5f}, Face::kTop));
  scene.AddSegment(FacePoints({1.0f, -0.2f, 0.0f}, {1.4f, 0.2f, 0.5f}, Face::kFront));
  std::vector<Eigen::Vector3f> floor;
  for (const Eigen::Vector3f& p : FacePoints({0.5f, -1.f, 0.f}, {2.5f, 1.f, 0.f}, Face::kTop)) {
    const bool under_box = p.x() >= 0.99f && p.x() <= 1.41f && std::abs(p.y()) <= 0.21f;
    if (!under_box) floor.push_back(p);
  }
  scene.AddSegment(floor);
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_EQ(h.segment_object[0], h.segment_object[1]);
  const ObjectHypothesis& box = h.objects[h.segment_object[0]];
  EXPECT_GT(box.prism_unseen[0], 0.8f) << "behind the box";
  EXPECT_LT(box.prism_unseen[2], 0.05f) << "before it";
}

TEST(ObjectEvidenceTest, ASupportedObjectsPrismStartsAtItsLowestPointNotTheFloor) {
  HandBuiltView scene = HeadView();
  // A 0.40 m box on the floor, a smaller box (front and top seen) resting on it, and a 0.30 m
  // box on the floor 0.04 m to the right of the lower one, 0.06 m to the right of the upper one.
  // The lower box, supported by nothing, is a prism from the floor and meets the low box; the
  // upper one is a prism from its own foot at 0.40 m, above the low box's top.
  scene.AddSegment(FacePoints({1.0f, -0.12f, 0.0f}, {1.6f, 0.12f, 0.40f}, Face::kTop));
  scene.AddSegment(FacePoints({1.2f, -0.1f, 0.40f}, {1.5f, 0.1f, 0.60f}, Face::kFront));
  scene.AddSegment(FacePoints({1.2f, -0.1f, 0.40f}, {1.5f, 0.1f, 0.60f}, Face::kTop));
  scene.AddSegment(FacePoints({1.2f, -0.45f, 0.0f}, {1.5f, -0.16f, 0.30f}, Face::kTop));
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_EQ(h.segment_object[1], h.segment_object[2]) << "the upper box's faces are one object";
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  ASSERT_NE(h.segment_object[3], h.segment_object[0]);
  const ObjectHypothesis& lower = h.objects[h.segment_object[0]];
  const ObjectHypothesis& upper = h.objects[h.segment_object[1]];
  ASSERT_EQ(lower.num_supporters, 0);
  ASSERT_EQ(upper.num_supporters, 1);
  EXPECT_GT(lower.prism_hits[3], 0);
  EXPECT_NEAR(lower.prism_free_m[3], 0.04f, 0.011f);
  EXPECT_EQ(upper.prism_hits[3], 0) << "the low box is under the upper box's prism";
  EXPECT_GT(upper.prism_free_m[3], ProfileLimits{}.block_clearance_m);
}

TEST(ObjectEvidenceTest, ATableTopOverAChairsTopBarIsNoLoadAndItsEdgeBlocksThePush) {
  HandBuiltView scene = HeadView();
  // The top bar of a chair back tucked at a table (3 cm wide, its top at 0.715 m) and, 1 cm
  // beyond it, a table top whose visible surface is 0.02 m higher (the next 2 cm layer) and
  // whose legs the view does not show. The rules see the top stacked on the bar, but the bar
  // carries nothing: with half-voxel margins the two share 0.8 % of the top's area from above,
  // under the 20 % an object needs to rest. So the top is no load of the chair's and may block
  // it. Pushed forward, the bar meets the top's edge: a slab reaching 0.04 m under its visible
  // surface; the rows of the bar's own layer meet nothing.
  scene.AddSegment(FacePoints({0.95f, -0.23f, 0.715f}, {0.98f, 0.23f, 0.715f}, Face::kTop));
  scene.AddSegment(FacePoints({0.99f, -0.285f, 0.735f}, {1.99f, 0.285f, 0.735f}, Face::kTop));
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  const ObjectHypothesis& bar = h.objects[h.segment_object[0]];
  const ObjectHypothesis& top = h.objects[h.segment_object[1]];
  EXPECT_EQ(bar.num_load, 0);
  EXPECT_EQ(top.num_supporters, 0);
  EXPECT_EQ(bar.push_hits[0], 0) << "no cell of the top shares the bar's layer";
  EXPECT_GT(bar.slab_hits[0], 0) << "the top's slab reaches down to the bar";
  EXPECT_EQ(bar.slab_hits[2], 0) << "pushed back, the bar leaves the top";
}

TEST(ObjectEvidenceTest, ATableOnItsLegsDoesNotRestOnTheBoxUnderItsTop) {
  HandBuiltView scene = HeadView();
  // The top of a box under a table top, 0.02 m under the top's surface and under 29 % of the
  // table's extent from above (the rules see the table top stacked on it); the table's leg,
  // beside the box, reaches the floor. The table's lowest point is the leg's foot, far under the
  // box's top, so the table rests on the floor, not on the box, and is no load of the box's.
  scene.AddSegment(FacePoints({1.0f, -0.2f, 0.70f}, {1.4f, 0.2f, 0.70f}, Face::kTop));
  scene.AddSegment(FacePoints({0.9f, -0.35f, 0.72f}, {1.7f, 0.35f, 0.72f}, Face::kTop));
  scene.AddSegment(FacePoints({1.62f, 0.28f, 0.0f}, {1.62f, 0.32f, 0.71f}, Face::kFront));
  const affmap_segmented_view view = scene.Abi();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_EQ(h.segment_object[1], h.segment_object[2]) << "the leg is the top's";
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  EXPECT_EQ(h.objects[h.segment_object[1]].num_supporters, 0);
  EXPECT_EQ(h.objects[h.segment_object[0]].num_load, 0);
  EXPECT_GT(h.objects[h.segment_object[0]].lift_hits, 0) << "the top over the box blocks its lift";
}

/// The side of an upright cylinder that faces the robot (the -x half), every 0.01 m in height.
std::vector<Eigen::Vector3f> CylinderFront(const Eigen::Vector2f& centre, float radius_m,
                                           float bottom_m, float top_m) {
  std::vector<Eigen::Vector3f> points;
  for (int a = 0; a <= 18; ++a) {
    const float angle = static_cast<float>(M_PI * (0.5 + a / 18.0));  // 90 .. 270 degrees
    for (float z = bottom_m; z <= top_m + 1e-4f; z += 0.01f) {
      points.emplace_back(centre.x() + radius_m * std::cos(angle),
                          centre.y() + radius_m * std::sin(angle), z);
    }
  }
  return points;
}

/// A grouping model that gives every nearby pair the same probability and links the pairs at
/// link_threshold or more.
GroupingModel UniformModel(float probability, float link_threshold) {
  gbt::Model trees;  // one label of one tree that is a single leaf adding nothing
  trees.num_features = PairFeatureNames().size();
  trees.labels.resize(1);
  trees.labels[0].base_score = std::log(probability / (1.0f - probability));
  trees.labels[0].trees.resize(1);
  trees.labels[0].trees[0].nodes.resize(1);
  GroupingModel model;
  std::string error;
  const auto file = GroupingModelToJson(trees, link_threshold, 0.25f, nlohmann::json::object());
  if (!model.Load(file, &error)) ADD_FAILURE() << error;
  return model;
}

/// A grouping model that joins every nearby pair (probability 0.99), or parts every pair (0.01).
GroupingModel ConstantModel(bool same_object) {
  return UniformModel(same_object ? 0.99f : 0.01f, 0.3f);
}

/// The hypotheses of a view under a grouping model that parts (or joins) every pair.
ViewHypotheses ModelHypotheses(const affmap_segmented_view& view, bool join) {
  static const GroupingModel parting = ConstantModel(false), joining = ConstantModel(true);
  HypothesisConfig config;
  config.grouping_model = join ? &joining : &parting;
  return BuildHypotheses(view, ComputeSegmentStats(view), ProfileLimits{}, config);
}

/// The hypotheses of a view under a grouping model that parts every pair.
ViewHypotheses PartedHypotheses(const affmap_segmented_view& view) {
  return ModelHypotheses(view, false);
}

/// PartedHypotheses of a view whose segments 0 and 1 the rules join; records a failure unless
/// the rules join them and the parting model parts them.
ViewHypotheses JoinedByRulesThenParted(const affmap_segmented_view& view) {
  const ViewHypotheses rules = RuleHypotheses(view);
  EXPECT_EQ(rules.segment_object[0], rules.segment_object[1]) << "the rules join them";
  ViewHypotheses parted = PartedHypotheses(view);
  EXPECT_NE(parted.segment_object[0], parted.segment_object[1]) << "the parting model parts them";
  return parted;
}

TEST(ObjectEvidenceTest, ACanTheRulesTakeForAPostStillRestsOnTheTableItStandsOn) {
  HandBuiltView scene = HeadView();
  // A can near a table top's rim: upright, thin and 0.12 m tall, the rules join it to the top
  // as a backrest post on a seat. When a learned grouping parts them, the can rests on the
  // table, which then neither blocks its pushes nor is free of load.
  scene.AddSegment(FacePoints({1.0f, -0.3f, 0.72f}, {1.8f, 0.3f, 0.72f}, Face::kTop));
  scene.AddSegment(CylinderFront({1.06f, 0.0f}, 0.03f, 0.725f, 0.845f));
  const ViewHypotheses h = JoinedByRulesThenParted(scene.Abi());
  ASSERT_FALSE(HasFailure());
  const ObjectHypothesis& can = h.objects[h.segment_object[1]];
  EXPECT_EQ(can.num_supporters, 1);
  EXPECT_EQ(h.objects[h.segment_object[0]].num_load, 1);
  for (int d = 0; d < 4; ++d) EXPECT_EQ(can.push_hits[d], 0) << "direction " << d;
}

TEST(ObjectEvidenceTest, ATopOverAnUprightPartIsNotItsLoadOncePartedFromIt) {
  HandBuiltView scene = HeadView();
  // A chair's backrest ending 33 mm under a table top's edge, in the next 2 cm layer: the rules
  // join them (a top on its upright parts). Parted by a grouping, the top is not the backrest's
  // load (which would keep the table from blocking the chair), and it still blocks its lift.
  scene.AddSegment(FacePoints({0.96f, -0.2f, 0.455f}, {0.96f, 0.2f, 0.725f}, Face::kFront));
  scene.AddSegment(FacePoints({0.95f, -0.3f, 0.758f}, {1.75f, 0.3f, 0.758f}, Face::kTop));
  const ViewHypotheses h = JoinedByRulesThenParted(scene.Abi());
  ASSERT_FALSE(HasFailure());
  const ObjectHypothesis& back = h.objects[h.segment_object[0]];
  EXPECT_EQ(back.num_load, 0);
  EXPECT_EQ(h.objects[h.segment_object[1]].num_supporters, 0);
  EXPECT_GT(back.lift_hits, 0) << "the top over it blocks its lift";
}

/// Under a model joining every nearby pair (probabilities near 1): a table top at 0.73 m from
/// x = 1 m, a seat 0.4 m deep from seat_min_x_m, seat_z_m high, and a backrest at the seat's far
/// edge up to 1 cm under the top. Returns the objects of the top, the seat and the backrest.
std::vector<int> TuckedChairGroups(float seat_min_x_m, float seat_z_m) {
  HandBuiltView scene = HeadView();
  const float seat_max_x_m = seat_min_x_m + 0.4f;
  scene.AddSegment(FacePoints({1.0f, -0.3f, 0.73f}, {1.8f, 0.3f, 0.73f}, Face::kTop));
  scene.AddSegment(
      FacePoints({seat_min_x_m, -0.2f, seat_z_m}, {seat_max_x_m, 0.2f, seat_z_m}, Face::kTop));
  scene.AddSegment(FacePoints({seat_max_x_m - 0.01f, -0.2f, seat_z_m + 0.01f},
                              {seat_max_x_m - 0.01f, 0.2f, 0.72f}, Face::kFront));
  return ModelHypotheses(scene.Abi(), true).segment_object;
}

TEST(ObjectEvidenceTest, ASeatUnderATableTopIsNeverGroupedWithIt) {
  const std::vector<int> tucked = TuckedChairGroups(0.9f, 0.46f);  // 0.27 m under, centre in
  EXPECT_NE(tucked[0], tucked[1]);
  EXPECT_TRUE(tucked[2] == tucked[0] || tucked[2] == tucked[1]) << "the backrest joins one";
  const std::vector<int> near = TuckedChairGroups(0.9f, 0.63f);  // 0.1 m: within the limit
  EXPECT_EQ(near[0], near[1]);
  EXPECT_EQ(near[1], near[2]);
  const std::vector<int> beside = TuckedChairGroups(0.5f, 0.46f);  // centre before the top
  EXPECT_EQ(beside[0], beside[1]);
  EXPECT_EQ(beside[1], beside[2]);
}

/// A head-height view of a table's leg 0.05 m beyond (+x) a box top at 0.30 m. With with_top a
/// table top at 0.73 m over both comes first, so that the linkage meets the top and its leg
/// first. The box is the last segment, the leg the one before: 2 and 1 with the top, else 1, 0.
HandBuiltView LegBehindABox(bool with_top) {
  HandBuiltView scene = HeadView();
  if (with_top) {
    scene.AddSegment(FacePoints({0.9f, -0.3f, 0.73f}, {1.7f, 0.3f, 0.73f}, Face::kTop));
  }
  scene.AddSegment(FacePoints({1.45f, 0.0f, 0.0f}, {1.45f, 0.04f, 0.72f}, Face::kFront));
  scene.AddSegment(FacePoints({1.0f, -0.2f, 0.30f}, {1.4f, 0.2f, 0.30f}, Face::kTop));
  return scene;
}

/// A view of a box top at 0.30 m (segment 2) under a table top at 0.73 m (segment 0), and the
/// table's leg (segment 1) 0.05 m ahead of the box, grouped by the rules or by a model that
/// joins or parts every pair. The box is never grouped with the table: its top lies 0.43 m under
/// the table top.
ViewHypotheses BoxBeforeALeg(const char* grouping) {
  const HandBuiltView scene = LegBehindABox(true);
  const affmap_segmented_view view = scene.Abi();
  const std::string name = grouping;
  const ViewHypotheses h =
      name == "rules" ? RuleHypotheses(view) : ModelHypotheses(view, name == "joining");
  EXPECT_NE(h.segment_object[2], h.segment_object[1]) << grouping << ": the leg is not the box's";
  return h;
}

TEST(ObjectEvidenceTest, ABlockerThePairModelTakesForAPieceOfTheObjectIsNoForeignHit) {
  const ViewHypotheses joined = BoxBeforeALeg("joining");
  const ObjectHypothesis& joined_box = joined.objects[joined.segment_object[2]];
  const ObjectHypothesis& joined_table = joined.objects[joined.segment_object[1]];
  ASSERT_EQ(joined.segment_object[0], joined.segment_object[1]) << "the leg is the top's";
  EXPECT_GT(joined_box.push_hits[0], 0) << "the leg blocks the box's forward push";
  EXPECT_EQ(joined_box.foreign_push_hits[0], 0) << "the model gives the leg and the box near 1";
  EXPECT_GT(joined_table.push_hits[2], 0) << "the box blocks the leg's backward push";
  EXPECT_EQ(joined_table.foreign_push_hits[2], 0) << "and is a likely piece of the table too";
  for (const char* grouping : {"parting", "rules"}) {
    const ViewHypotheses h = BoxBeforeALeg(grouping);
    const ObjectHypothesis& box = h.objects[h.segment_object[2]];
    EXPECT_GT(box.push_hits[0], 0) << grouping;
    for (int d = 0; d < 4; ++d) {
      EXPECT_EQ(box.foreign_push_hits[d], box.push_hits[d]) << grouping << ", direction " << d;
    }
  }
}

TEST(ObjectEvidenceTest, ABlockerIsALikelyPieceFromTheThresholdOn) {
  // Every pair at one probability, none linked: the leg stays apart from the box and blocks its
  // forward push; it is foreign below likely_piece_min_probability and a likely piece from it on
  // (0.5 itself: the model's log-odds are 0).
  const HypothesisConfig defaults;
  ASSERT_FLOAT_EQ(defaults.likely_piece_min_probability, 0.5f);
  for (const float probability : {0.45f, 0.5f, 0.55f}) {
    const GroupingModel model = UniformModel(probability, 1.0f);  // links none
    HypothesisConfig config;
    config.grouping_model = &model;
    const HandBuiltView scene = LegBehindABox(false);
    const affmap_segmented_view view = scene.Abi();
    const ViewHypotheses h = BuildHypotheses(view, ComputeSegmentStats(view), {}, config);
    ASSERT_NE(h.segment_object[0], h.segment_object[1]) << probability;
    const ObjectHypothesis& box = h.objects[h.segment_object[1]];
    EXPECT_GT(box.push_hits[0], 0) << probability;
    const int expected = probability >= 0.5f ? 0 : box.push_hits[0];
    EXPECT_EQ(box.foreign_push_hits[0], expected) << probability;
  }
}

/// The roles the rules give the -x faces of boxes [min, max] in one head-height view, in order.
std::vector<SegmentRole> RolesOfFronts(
    const std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>>& fronts) {
  HandBuiltView scene = HeadView();
  for (const auto& [min, max] : fronts) scene.AddSegment(FacePoints(min, max, Face::kFront));
  return RuleHypotheses(scene.Abi()).roles;
}

constexpr SegmentRole kWall = SegmentRole::kWall, kMovable = SegmentRole::kMovable,
                      kFloor = SegmentRole::kFloor;

TEST(ObjectEvidenceTest, AWideVerticalPlaneIsAWallEvenWhereTheViewSeesOnlyItsFoot) {
  // A head-height sensor sees a wall 2 m away up to about its own height: 1.1 m of a plane 2 m
  // long. A box face as tall and 1 m wide, and a table's side rail 1.5 m long, stay movable.
  const auto roles = RolesOfFronts({{{3.0f, -1.0f, 0.0f}, {3.0f, 1.0f, 1.1f}},
                                    {{1.5f, -0.5f, 0.0f}, {1.5f, 0.5f, 1.1f}},
                                    {{1.0f, -2.5f, 0.62f}, {1.0f, -1.0f, 0.72f}}});
  EXPECT_EQ(roles, (std::vector{kWall, kMovable, kMovable}));
}

TEST(ObjectEvidenceTest, StrayPointsAlongAFaceDoNotMakeItAWall) {
  // A box face 1 m wide with 2 % more points 3 m beside it in its plane: their spread alone
  // would read it as a plane about 2 m long.
  HandBuiltView scene = HeadView();
  auto face = FacePoints({1.5f, -0.5f, 0.0f}, {1.5f, 0.5f, 1.1f}, Face::kFront);
  const size_t stray = face.size() / 50;
  for (size_t i = 0; i < stray; ++i) face.emplace_back(1.5f, 3.5f, 0.1f + 0.004f * i);
  scene.AddSegment(face);
  EXPECT_EQ(RuleHypotheses(scene.Abi()).roles, std::vector{kMovable});
}

TEST(ObjectEvidenceTest, APieceOfWallBetweenFurnitureIsWallAndAFaceBeforeItIsNot) {
  // A wall 2 m long seen over a table, and a piece of it seen between the table's legs, 1 cm
  // off its plane from the noise; a box face parallel to the wall 0.3 m in front of it.
  const auto roles = RolesOfFronts({{{3.0f, -1.0f, 0.75f}, {3.0f, 1.0f, 1.1f}},
                                    {{3.01f, -0.3f, 0.1f}, {3.01f, 0.1f, 0.5f}},
                                    {{2.7f, 0.3f, 0.1f}, {2.7f, 0.7f, 0.5f}}});
  EXPECT_EQ(roles, (std::vector{kWall, kWall, kMovable}));
}

TEST(ObjectEvidenceTest, ASegmentCentredOnTheFloorIsFloorWhateverItsNormal) {
  // An upright strip from 0.02 m under the floor (sensor noise) to 0.05 m over it: its centroid
  // 0.015 m high, its top above the floor band. The same strip raised by 0.03 m (a box's foot)
  // stays movable.
  const auto roles = RolesOfFronts(
      {{{1.5f, -0.2f, -0.02f}, {1.5f, 0.2f, 0.05f}}, {{2.0f, -0.2f, 0.01f}, {2.0f, 0.2f, 0.08f}}});
  EXPECT_EQ(roles, (std::vector{kFloor, kMovable}));
}

}  // namespace
}  // namespace affmap::plugins
