// Known answers for each labelling rule on hand-built scenes (default PR2 profile).
#include "synth/labelling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "synth/generator.h"
#include "test_scenes.h"

namespace affmap::synth {
namespace {

using testing::BoxOnZ;
using testing::CylinderOnZ;
using testing::Floor;
using testing::LabelsOf;
using testing::Object;
using testing::SceneOf;
using testing::Table;

/// A mug (body plus handle) standing at (x, y) on a surface at height z.
SceneObject Mug(uint32_t id, double x, double y, double z) {
  return Object(
      id, "mug",
      {CylinderOnZ(x, y, z, 0.04, 0.1), BoxOnZ(x + 0.05, y, z + 0.02, 0.03, 0.012, 0.06)});
}

/// A chair facing +x whose backrest (top at 0.9 m) has its front face at backrest_front_x.
SceneObject ChairFacingPlusX(uint32_t id, double backrest_front_x) {
  const double seat_x = backrest_front_x - 0.03 + 0.22;
  std::vector<Part> parts = {BoxOnZ(seat_x, 0, 0.41, 0.44, 0.44, 0.04)};
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      parts.push_back(CylinderOnZ(seat_x + sx * 0.2, sy * 0.2, 0, 0.015, 0.41));
    }
  }
  parts.push_back(BoxOnZ(backrest_front_x - 0.015, 0, 0.45, 0.03, 0.44, 0.45));
  return Object(id, "chair", parts);
}

TEST(LabellingTest, BoxInFrontOfWallIsNotPushableTowardIt) {
  Scene scene = SceneOf({Floor(), Object(2, "wall", {BoxOnZ(2.3, 0, 0, 0.1, 6, 2.5)}),
                         Object(3, "box", {BoxOnZ(2.0, 0, 0, 0.4, 0.4, 0.4)})});  // 0.05 m gap
  ComputeLabels(scene);
  const LabelTruth box = LabelsOf(scene, 3);
  EXPECT_FALSE(box[kPushableForward]);
  EXPECT_TRUE(box[kPushableBackward]);
  EXPECT_TRUE(box[kPushableLeft]);
  EXPECT_TRUE(box[kPushableRight]);
  EXPECT_TRUE(box[kLiftable]);
  EXPECT_FALSE(box[kGraspable]) << "a 0.4 m box has no thin part";
}

TEST(LabellingTest, GapWiderThanClearanceDoesNotBlock) {
  Scene scene = SceneOf({Floor(), Object(2, "wall", {BoxOnZ(2.4, 0, 0, 0.1, 6, 2.5)}),
                         Object(3, "box", {BoxOnZ(2.0, 0, 0, 0.4, 0.4, 0.4)})});  // 0.15 m gap
  ComputeLabels(scene);
  EXPECT_TRUE(LabelsOf(scene, 3)[kPushableForward]);
}

TEST(LabellingTest, MugOnTableIsPushableEverywhere) {
  Scene scene = SceneOf({Floor(), Table(2, 1.5, 0, 1.2, 0.7), Mug(3, 1.5, 0, 0.74)});
  ComputeLabels(scene);
  const LabelTruth mug = LabelsOf(scene, 3);
  for (int label : {kPushableForward, kPushableBackward, kPushableLeft, kPushableRight, kLiftable,
                    kGraspable}) {
    EXPECT_TRUE(mug[label]) << kLabelNames[label];
  }
  const LabelTruth table = LabelsOf(scene, 2);
  EXPECT_TRUE(table[kPushableForward]) << "the mug is the table's load";
  EXPECT_FALSE(table[kLiftable]);
  EXPECT_TRUE(table[kGraspable]) << "0.05 m legs";
}

TEST(LabellingTest, TableWithBoxOnItIsNotLiftable) {
  Scene bare = SceneOf({Floor(), Table(2, 1.5, 0, 0.55, 0.55, 0.7)});
  ComputeLabels(bare);
  EXPECT_TRUE(LabelsOf(bare, 2)[kLiftable]) << "small enough when nothing rests on it";

  Scene loaded = SceneOf({Floor(), Table(2, 1.5, 0, 0.55, 0.55, 0.7),
                          Object(3, "box", {BoxOnZ(1.5, 0, 0.7, 0.2, 0.2, 0.2)})});
  ComputeLabels(loaded);
  EXPECT_FALSE(LabelsOf(loaded, 2)[kLiftable]);
  EXPECT_TRUE(LabelsOf(loaded, 3)[kLiftable]);
}

TEST(LabellingTest, BoxUnderTableTopIsNotLiftable) {
  // Table top bottom at 0.70; a 0.65 m box leaves a 5 cm gap.
  Scene scene = SceneOf(
      {Floor(), Table(2, 1.5, 0, 1.2, 0.7), Object(3, "box", {BoxOnZ(1.5, 0, 0, 0.4, 0.4, 0.65)})});
  ComputeLabels(scene);
  EXPECT_FALSE(LabelsOf(scene, 3)[kLiftable]);
  EXPECT_TRUE(LabelsOf(scene, 3)[kPushableForward]) << "legs are 0.35 m away";

  Scene roomy = SceneOf({Floor(), Table(2, 1.5, 0, 1.2, 0.7),
                         Object(3, "box", {BoxOnZ(1.5, 0, 0, 0.4, 0.4, 0.55)})});  // 0.15 m gap
  ComputeLabels(roomy);
  EXPECT_TRUE(LabelsOf(roomy, 3)[kLiftable]);
}

TEST(LabellingTest, LiftLimitsOnFootprintAndHeight) {
  Scene scene = SceneOf({Floor(), Object(2, "box", {BoxOnZ(1.5, 0, 0, 0.61, 0.3, 0.3)}),
                         Object(3, "box", {BoxOnZ(1.5, 1, 0, 0.3, 0.3, 0.81)}),
                         Object(4, "box", {BoxOnZ(1.5, -1, 0, 0.6, 0.6, 0.8)})});
  ComputeLabels(scene);
  EXPECT_FALSE(LabelsOf(scene, 2)[kLiftable]) << "footprint over 0.6 m";
  EXPECT_FALSE(LabelsOf(scene, 3)[kLiftable]) << "taller than 0.8 m";
  EXPECT_TRUE(LabelsOf(scene, 4)[kLiftable]) << "limits are inclusive";
}

TEST(LabellingTest, ThinPartIsGraspableWithinReach) {
  Scene scene = SceneOf({Floor(), Table(2, 1.5, 0, 1.2, 0.7),
                         Object(3, "book", {BoxOnZ(1.5, 0, 0.74, 0.2, 0.15, 0.03)}),
                         Object(4, "book", {BoxOnZ(2.5, 1, 0, 0.2, 0.15, 0.03)}),
                         Object(5, "box", {BoxOnZ(2.5, -1, 0, 0.3, 0.3, 0.3)})});
  ComputeLabels(scene);
  EXPECT_TRUE(LabelsOf(scene, 3)[kGraspable]);
  EXPECT_FALSE(LabelsOf(scene, 4)[kGraspable]) << "top below reach_min_z";
  EXPECT_FALSE(LabelsOf(scene, 5)[kGraspable]);
}

TEST(LabellingTest, ObjectBelowReachBandIsNotPushable) {
  Scene scene = SceneOf({Floor(), Object(2, "box", {BoxOnZ(2, 0, 0, 0.3, 0.3, 0.05)})});
  ComputeLabels(scene);
  for (int label : {kPushableForward, kPushableBackward, kPushableLeft, kPushableRight}) {
    EXPECT_FALSE(LabelsOf(scene, 2)[label]) << kLabelNames[label];
  }
}

TEST(LabellingTest, StackMovesWithItsLoadAndSupporters) {
  Scene scene = SceneOf({Floor(), Object(2, "box", {BoxOnZ(2, 0, 0, 0.4, 0.4, 0.3)}),
                         Object(3, "box", {BoxOnZ(2, 0, 0.3, 0.3, 0.3, 0.2)}),
                         Object(4, "box", {BoxOnZ(2.25, 0.5, 0, 0.1, 0.3, 0.6)})});
  ComputeLabels(scene);
  const SupportGraph graph = ComputeSupportGraph(scene.objects, 0.02);
  EXPECT_EQ(SupportersOf(graph, 2), (std::vector<int>{0, 1}));
  EXPECT_EQ(LoadOf(graph, 1), (std::vector<int>{2}));
  EXPECT_TRUE(LabelsOf(scene, 2)[kPushableForward]) << "the top box is its load";
  EXPECT_FALSE(LabelsOf(scene, 2)[kLiftable]) << "something rests on it";
  EXPECT_TRUE(LabelsOf(scene, 3)[kLiftable]);
  EXPECT_TRUE(LabelsOf(scene, 3)[kPushableBackward]) << "its supporter is ignored";
}

TEST(LabellingTest, RestingNeedsFootprintOverlap) {
  const SceneObject table = Table(2, 1.5, 0, 1.0, 0.6);
  const SceneObject beside = Object(3, "box", {BoxOnZ(2.3, 0, 0.74, 0.2, 0.2, 0.2)});
  const SceneObject on = Object(4, "box", {BoxOnZ(1.9, 0, 0.75, 0.2, 0.2, 0.2)});  // 1 cm up
  EXPECT_FALSE(RestsOn(beside, table, 0.02));
  EXPECT_TRUE(RestsOn(on, table, 0.02));
  EXPECT_FALSE(RestsOn(on, table, 0.005));
  EXPECT_TRUE(RestsOn(Object(5, "box", {BoxOnZ(5, 5, 0.015, 0.2, 0.2, 0.2)}), Floor(), 0.02));
}

TEST(LabellingTest, ChairTuckedCloseToTableIsNotPushableTowardIt) {
  // The table top's near edge is at x = 1.2, its underside at z = 0.70.
  for (double gap : {0.05, 0.15}) {
    Scene scene = SceneOf({Floor(), Table(2, 1.8, 0, 1.2, 0.7), ChairFacingPlusX(3, 1.2 - gap)});
    ComputeLabels(scene);
    EXPECT_EQ(LabelsOf(scene, 3)[kPushableForward], gap > 0.1) << "backrest gap " << gap;
    EXPECT_TRUE(LabelsOf(scene, 3)[kPushableBackward]);
    EXPECT_FALSE(LabelsOf(scene, 3)[kLiftable]) << "0.9 m tall, seat under the table top";
  }
}

TEST(LabellingTest, StaticObjectsGetNoLabels) {
  Scene scene = SceneOf({Floor(), Object(2, "wall", {BoxOnZ(3, 0, 0, 0.04, 6, 0.07)})});
  ComputeLabels(scene);
  for (const SceneObject& object : scene.objects) {
    for (bool label : object.labels) EXPECT_FALSE(label) << object.object_class;
  }
}

TEST(LabellingTest, PushBlockersNameEveryObjectInTheWayButTheLoadAndTheFloor) {
  // A box with a box of its footprint on it (sunk 0.01 m into it, so that the two overlap unless
  // one ignores the other), a wall 0.05 m ahead and a post 0.08 m to its left.
  Scene scene = SceneOf({Floor(), Object(2, "wall", {BoxOnZ(2.3, 0, 0, 0.1, 6, 2.5)}),
                         Object(3, "box", {BoxOnZ(2.0, 0, 0, 0.4, 0.4, 0.4)}),
                         Object(4, "box", {BoxOnZ(2.0, 0, 0.39, 0.4, 0.4, 0.2)}),
                         Object(5, "box", {BoxOnZ(2.0, 0.33, 0, 0.1, 0.1, 0.3)})});
  const SupportGraph graph = ComputeSupportGraph(scene.objects, 0.02);
  const auto blockers_of = [&](int index, int label) {
    return FindPushBlockers(scene.objects, index, graph, PushDirection(label), scene.profile);
  };
  EXPECT_EQ(blockers_of(2, kPushableForward).objects, (std::vector<int>{1}));
  EXPECT_EQ(blockers_of(2, kPushableLeft).objects, (std::vector<int>{4}));
  // Touching faces are no overlap: the first sampled travel that meets is the gap plus 0.01 m.
  EXPECT_NEAR(blockers_of(2, kPushableForward).contact_m, 0.06, 1e-9);
  EXPECT_NEAR(blockers_of(2, kPushableLeft).contact_m, 0.09, 1e-9);
  EXPECT_TRUE(std::isinf(blockers_of(2, kPushableRight).contact_m)) << "nothing met";
  EXPECT_TRUE(blockers_of(2, kPushableBackward).objects.empty()) << "its load moves with it";
  EXPECT_TRUE(blockers_of(2, kPushableRight).objects.empty());
  EXPECT_FALSE(blockers_of(2, kPushableRight).out_of_reach);
  EXPECT_EQ(blockers_of(3, kPushableForward).objects, (std::vector<int>{1}));
  EXPECT_TRUE(blockers_of(3, kPushableRight).objects.empty()) << "its supporter is ignored";
  EXPECT_TRUE(blockers_of(1, kPushableBackward).not_movable) << "a wall is never pushed";
  EXPECT_FALSE(blockers_of(2, kPushableForward).not_movable);

  Scene low = SceneOf({Floor(), Object(2, "box", {BoxOnZ(2, 0, 0, 0.3, 0.3, 0.05)})});
  const SupportGraph low_graph = ComputeSupportGraph(low.objects, 0.02);
  const PushBlockers flat =
      FindPushBlockers(low.objects, 1, low_graph, PushDirection(kPushableForward), low.profile);
  EXPECT_TRUE(flat.out_of_reach) << "0.05 m tall: below reach_min_z";
  EXPECT_TRUE(flat.objects.empty());
}

TEST(LabellingTest, TheContactIsTheTravelToTheNearestOfSeveralBlockers) {
  // Three posts ahead of a box (x up to 2.2 m): 0.05, 0.03 and 0.08 m away, in that order.
  Scene scene = SceneOf({Floor(), Object(2, "box", {BoxOnZ(2.0, 0, 0, 0.4, 0.4, 0.4)}),
                         Object(3, "post", {BoxOnZ(2.30, 0.15, 0, 0.1, 0.1, 0.3)}),
                         Object(4, "post", {BoxOnZ(2.28, 0, 0, 0.1, 0.1, 0.3)}),
                         Object(5, "post", {BoxOnZ(2.33, -0.15, 0, 0.1, 0.1, 0.3)})});
  const PushBlockers why =
      FindPushBlockers(scene.objects, 1, ComputeSupportGraph(scene.objects, 0.02),
                       PushDirection(kPushableForward), scene.profile);
  EXPECT_EQ(why.objects, (std::vector<int>{2, 3, 4}));
  EXPECT_NEAR(why.contact_m, 0.04, 1e-9) << "the nearest post, neither the first nor the last";
}

TEST(LabellingTest, APushIsFreeExactlyWhenNothingBlocksItOnGeneratedScenes) {
  int blocked = 0, free = 0;
  for (uint64_t seed : {3, 4}) {
    auto scene = GenerateScene(seed, 1, RobotProfile{});
    ASSERT_TRUE(scene.ok()) << scene.status().ToString();
    const SupportGraph graph = ComputeSupportGraph(scene->objects, 0.02);
    for (size_t i = 0; i < scene->objects.size(); ++i) {
      for (int label = kPushableForward; label <= kPushableRight; ++label) {
        const PushBlockers why = FindPushBlockers(scene->objects, static_cast<int>(i), graph,
                                                  PushDirection(label), scene->profile);
        const bool none = why.objects.empty() && !why.out_of_reach && !why.not_movable;
        if (why.objects.empty()) {
          EXPECT_TRUE(std::isinf(why.contact_m));
        } else {
          EXPECT_GT(why.contact_m, 0.0);
          EXPECT_LE(why.contact_m, scene->profile.block_clearance_m + 1e-9);
        }
        EXPECT_EQ(scene->objects[i].labels[label], none)
            << "seed " << seed << " object " << scene->objects[i].id << " " << kLabelNames[label];
        (none ? free : blocked)++;
      }
    }
  }
  EXPECT_GT(blocked, 0);
  EXPECT_GT(free, 0);
}

TEST(LabellingTest, PushDirectionsFollowTheBaseFrame) {
  EXPECT_EQ(PushDirection(kPushableForward), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(PushDirection(kPushableBackward), Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(PushDirection(kPushableLeft), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(PushDirection(kPushableRight), Eigen::Vector3d(0, -1, 0));
  EXPECT_THROW(PushDirection(kLiftable), std::invalid_argument);
}

}  // namespace
}  // namespace affmap::synth
