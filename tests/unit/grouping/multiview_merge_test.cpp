#include "grouping/multiview_merge.h"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "merge_scenes.h"

namespace affmap {
namespace {

using test::BoxFaceSegments;
using test::kBoxLabels;
using test::RandomScene;

constexpr float kEdgeM = 0.4f;
constexpr float kSpacingM = 0.02f;
const Eigen::Vector3f kBoxCenterM(1.0f, 0.0f, 0.2f);
const Eigen::Vector3f kViewOffsetM(0.01f, 0.0f, 0.0f);
/// A second box whose near face is 0.3 m from the first box's far face.
const Eigen::Vector3f kSecondBoxCenterM = kBoxCenterM + Eigen::Vector3f(kEdgeM + 0.3f, 0, 0);

std::vector<ViewSegment> Box(const Eigen::Vector3f& center_m, int64_t first_id,
                             const LabelProbabilities& labels = kBoxLabels) {
  return BoxFaceSegments(center_m, kEdgeM, kSpacingM, labels, first_id);
}

std::vector<ViewSegment> Concat(std::vector<ViewSegment> a, const std::vector<ViewSegment>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

ViewSegment PointSegment(int64_t id, const Eigen::Vector3f& point_m,
                         const LabelProbabilities& labels = kBoxLabels) {
  ViewSegment segment;
  segment.segment_id = id;
  segment.points_m = {point_m};
  segment.probabilities = labels;
  return segment;
}

std::vector<MergedObject> WithoutIds(std::vector<MergedObject> objects) {
  for (MergedObject& object : objects) object.id = 0;
  return objects;
}

std::vector<MergedObject> Incremental(const std::vector<MergeView>& views,
                                      const MergeOptions& options = {}) {
  MultiViewMerger merger(options);
  for (const MergeView& view : views)
    EXPECT_TRUE(merger.AddView(view.view_index, view.segments).ok());
  return merger.Objects();
}

std::vector<MergedObject> AllPairs(const std::vector<MergeView>& views,
                                   const MergeOptions& options = {}) {
  Result<std::vector<MergedObject>> objects = MergeAllPairs(views, options);
  EXPECT_TRUE(objects.ok()) << objects.status().ToString();
  return objects.ok() ? std::move(objects).value() : std::vector<MergedObject>{};
}

TEST(MultiViewMerge, TwoViewsOfOneBoxAreOneObject) {
  MultiViewMerger merger;
  ASSERT_TRUE(merger.AddView(0, Box(kBoxCenterM, 0)).ok());
  ASSERT_TRUE(merger.AddView(1, Box(kBoxCenterM + kViewOffsetM, 0)).ok());
  const std::vector<MergedObject> objects = merger.Objects();
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].members.size(), 12u);
  EXPECT_EQ(objects[0].members.front(), (SegmentKey{0, 0}));
  EXPECT_EQ(objects[0].num_points, 12 * 21 * 21);
  for (int l = 0; l < kNumLabels; ++l) EXPECT_FLOAT_EQ(objects[0].probabilities[l], kBoxLabels[l]);
  EXPECT_NEAR(objects[0].entropy, LabelEntropy(kBoxLabels), 1e-6);
}

TEST(MultiViewMerge, SecondBoxThirtyCentimetresAwayIsAnotherObject) {
  MultiViewMerger merger;
  ASSERT_TRUE(merger.AddView(0, Concat(Box(kBoxCenterM, 0), Box(kSecondBoxCenterM, 10))).ok());
  ASSERT_TRUE(merger
                  .AddView(1, Concat(Box(kBoxCenterM + kViewOffsetM, 0),
                                     Box(kSecondBoxCenterM + kViewOffsetM, 10)))
                  .ok());
  const std::vector<MergedObject> objects = merger.Objects();
  ASSERT_EQ(objects.size(), 2u);
  for (const MergedObject& object : objects) {
    ASSERT_EQ(object.members.size(), 12u);
    const bool first_box = object.members.front().segment_id < 10;
    for (const SegmentKey& key : object.members) EXPECT_EQ(key.segment_id < 10, first_box);
  }
}

TEST(MultiViewMerge, DissimilarLabelsInTheSamePlaceStaySeparate) {
  const LabelProbabilities unsure = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};  // 0.91 from the box
  MultiViewMerger merger;
  ASSERT_TRUE(merger.AddView(0, Box(kBoxCenterM, 0)).ok());
  ASSERT_TRUE(merger.AddView(1, Box(kBoxCenterM + kViewOffsetM, 0, unsure)).ok());
  const std::vector<MergedObject> objects = merger.Objects();
  ASSERT_EQ(objects.size(), 2u);
  for (const MergedObject& object : objects) {
    EXPECT_EQ(object.members.size(), 6u);
    for (const SegmentKey& key : object.members) {
      EXPECT_EQ(key.view_index, object.members.front().view_index);
    }
  }
}

TEST(MultiViewMerge, ThresholdsAreInclusive) {
  LabelProbabilities near_label = kBoxLabels;
  near_label[kGraspable] = 0.89f;  // 0.69 from 0.2
  LabelProbabilities far_label = kBoxLabels;
  far_label[kPushableForward] = 0.19f;  // 0.71 from 0.9, and 0.99 from near_label
  const Eigen::Vector3f origin(0.3f, 0.3f, 0.3f);
  const Eigen::Vector3f close = origin + Eigen::Vector3f(0.049f, 0, 0);
  const Eigen::Vector3f apart = origin + Eigen::Vector3f(0, 0.051f, 0);
  const std::vector<MergeView> views = {
      {0, {PointSegment(1, origin)}},
      {1, {PointSegment(1, close), PointSegment(2, apart)}},
      {2, {PointSegment(1, origin, near_label), PointSegment(2, origin, far_label)}}};
  const std::vector<MergedObject> objects = Incremental(views);
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0].members, (std::vector<SegmentKey>{{0, 1}, {1, 1}, {2, 1}}));
  EXPECT_EQ(objects[1].members, (std::vector<SegmentKey>{{1, 2}}));
  EXPECT_EQ(objects[2].members, (std::vector<SegmentKey>{{2, 2}}));
  EXPECT_EQ(AllPairs(views), objects);
}

TEST(MultiViewMerge, SegmentsOfOneViewAreComparedWithEachOther) {
  MultiViewMerger merger;
  ASSERT_TRUE(merger
                  .AddView(0, {PointSegment(1, Eigen::Vector3f(0, 0, 0)),
                               PointSegment(2, Eigen::Vector3f(0.03f, 0, 0))})
                  .ok());
  EXPECT_EQ(merger.Objects().size(), 1u);
}

TEST(MultiViewMerge, MeansAreWeightedByPointCount) {
  LabelProbabilities zero{};
  LabelProbabilities one;
  one.fill(1.0f);
  ViewSegment light = PointSegment(1, Eigen::Vector3f(0, 0, 0), zero);
  ViewSegment heavy = PointSegment(2, Eigen::Vector3f(0.01f, 0, 0), one);
  heavy.point_count = 3;
  MergeOptions options;
  options.similarity = 3.0f;
  MultiViewMerger merger(options);
  ASSERT_TRUE(merger.AddView(0, {light, heavy}).ok());
  const std::vector<MergedObject> objects = merger.Objects();
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].num_points, 4);
  EXPECT_FLOAT_EQ(objects[0].probabilities[0], 0.75f);
  EXPECT_NEAR(objects[0].entropy, 6 * -(0.75 * std::log(0.75) + 0.25 * std::log(0.25)), 1e-6);
}

TEST(MultiViewMerge, ObjectIdsAreStableAcrossAddView) {
  const Eigen::Vector3f a(0, 0, 0);
  const Eigen::Vector3f b(1, 0, 0);
  MultiViewMerger merger;
  ASSERT_TRUE(merger.AddView(0, {PointSegment(5, a), PointSegment(7, b)}).ok());
  std::vector<MergedObject> objects = merger.Objects();
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].id, 0);
  EXPECT_EQ(objects[1].id, 1);
  ASSERT_TRUE(merger.AddView(1, {PointSegment(0, b + Eigen::Vector3f(0.02f, 0, 0))}).ok());
  objects = merger.Objects();
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[1].id, 1);  // (0,7) is still the smallest key of b's object
  EXPECT_EQ(objects[1].members.size(), 2u);
  // A chain of points from a to b joins the two objects under a's id.
  std::vector<ViewSegment> chain;
  for (int i = 1; i < 25; ++i) chain.push_back(PointSegment(i, Eigen::Vector3f(0.04f * i, 0, 0)));
  ASSERT_TRUE(merger.AddView(2, chain).ok());
  objects = merger.Objects();
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].id, 0);
}

TEST(MultiViewMerge, RemoveViewUndoesItsLinks) {
  std::vector<ViewSegment> chain;
  for (int i = 1; i < 25; ++i) chain.push_back(PointSegment(i, Eigen::Vector3f(0.04f * i, 0, 0)));
  const std::vector<MergeView> views = {
      {0, {PointSegment(5, Eigen::Vector3f(0, 0, 0)), PointSegment(7, Eigen::Vector3f(1, 0, 0))}},
      {1, {PointSegment(0, Eigen::Vector3f(1.02f, 0, 0))}}};
  MultiViewMerger merger;
  for (const MergeView& view : views)
    ASSERT_TRUE(merger.AddView(view.view_index, view.segments).ok());
  ASSERT_TRUE(merger.AddView(2, chain).ok());
  ASSERT_EQ(merger.Objects().size(), 1u);
  ASSERT_TRUE(merger.RemoveView(2).ok());
  EXPECT_EQ(merger.Objects(), AllPairs(views));  // the removed view was last: same serials
  EXPECT_EQ(merger.Views(), (std::vector<int>{0, 1}));
  EXPECT_EQ(merger.NumSegments(), 3u);
  EXPECT_EQ(merger.RemoveView(2).code(), ErrorCode::kNotFound);
}

TEST(MultiViewMerge, RejectsBadViewsWithoutChangingState) {
  MultiViewMerger merger;
  ASSERT_TRUE(merger.AddView(0, {PointSegment(1, Eigen::Vector3f(0, 0, 0))}).ok());
  EXPECT_EQ(merger.AddView(0, {}).code(), ErrorCode::kConflict);
  const ViewSegment ok = PointSegment(1, Eigen::Vector3f(0.01f, 0, 0));
  EXPECT_EQ(merger.AddView(1, {ok, ok}).code(), ErrorCode::kInvalidArgument);
  ViewSegment empty = ok;
  empty.points_m.clear();
  EXPECT_EQ(merger.AddView(1, {ok, empty}).code(), ErrorCode::kInvalidArgument);
  ViewSegment nan_point = PointSegment(2, Eigen::Vector3f(std::nanf(""), 0, 0));
  EXPECT_EQ(merger.AddView(1, {ok, nan_point}).code(), ErrorCode::kInvalidValue);
  ViewSegment negative = PointSegment(2, Eigen::Vector3f(0, 0, 0));
  negative.point_count = -1;
  EXPECT_EQ(merger.AddView(1, {negative}).code(), ErrorCode::kInvalidValue);
  EXPECT_EQ(merger.NumSegments(), 1u);
  EXPECT_EQ(merger.Views(), std::vector<int>{0});
  MergeOptions bad;
  bad.proximity_m = 0;
  EXPECT_EQ(MultiViewMerger(bad).AddView(0, {ok}).code(), ErrorCode::kInvalidValue);
  EXPECT_EQ(MergeAllPairs({}, bad).status().code(), ErrorCode::kInvalidValue);
}

TEST(MultiViewMerge, IncrementalEqualsAllPairsOnRandomScenes) {
  for (uint64_t seed = 1; seed <= 2; ++seed) {
    const std::vector<MergeView> views = RandomScene(6, 50, seed);
    for (const float proximity_m : {0.05f, 0.12f}) {
      MergeOptions options;
      options.proximity_m = proximity_m;
      const std::vector<MergedObject> expected = AllPairs(views, options);
      EXPECT_EQ(Incremental(views, options), expected) << "seed " << seed;
      // Not trivially: some objects merge segments, some stay single.
      EXPECT_LT(expected.size(), 300u);
      EXPECT_GT(expected.size(), 30u);
    }
  }
}

// What the server does per upload: the objects of the new view replace the objects they
// absorbed (those sharing a member with them); the rest stay as they were.
TEST(MultiViewMerge, ObjectsOfEachNewViewKeepARunningSetEqualToObjects) {
  const std::vector<MergeView> views = RandomScene(6, 50, 3);
  MultiViewMerger merger;
  std::map<SegmentKey, int64_t> object_of_member;
  std::map<int64_t, MergedObject> running;
  size_t absorbed = 0;
  for (const MergeView& view : views) {
    ASSERT_TRUE(merger.AddView(view.view_index, view.segments).ok());
    for (const MergedObject& object : merger.ObjectsOfView(view.view_index)) {
      for (const SegmentKey& member : object.members) {
        auto before = object_of_member.find(member);
        if (before != object_of_member.end() && before->second != object.id) {
          absorbed += running.erase(before->second);
        }
        object_of_member[member] = object.id;
      }
      running[object.id] = object;
    }
    std::vector<MergedObject> kept;
    for (const auto& [id, object] : running) kept.push_back(object);
    std::sort(kept.begin(), kept.end(), [](const MergedObject& a, const MergedObject& b) {
      return a.members.front() < b.members.front();
    });
    EXPECT_EQ(kept, merger.Objects()) << "after view " << view.view_index;
  }
  EXPECT_GT(absorbed, 0u);  // some view joined objects that were apart
}

TEST(MultiViewMerge, RemoveViewEqualsAllPairsOfTheRest) {
  std::vector<MergeView> views = RandomScene(5, 60, 11);
  MultiViewMerger merger;
  for (const MergeView& view : views)
    ASSERT_TRUE(merger.AddView(view.view_index, view.segments).ok());
  for (const int removed : {2, 0}) {
    ASSERT_TRUE(merger.RemoveView(views[removed].view_index).ok());
    views.erase(views.begin() + removed);
    EXPECT_EQ(WithoutIds(merger.Objects()), WithoutIds(AllPairs(views)));
  }
}

TEST(MultiViewMerge, FarApartSegmentsNeedNoPointTests) {
  MultiViewMerger merger;
  for (int v = 0; v < 300; ++v) {
    std::vector<ViewSegment> segments;
    for (int i = 0; i < 20; ++i) {
      segments.push_back(PointSegment(i, Eigen::Vector3f(1.0f * v, 0.5f * i, 0)));
      segments.back().points_m.push_back(Eigen::Vector3f(1.0f * v + 0.2f, 0.5f * i, 0.2f));
    }
    ASSERT_TRUE(merger.AddView(v, std::move(segments)).ok());
  }
  EXPECT_EQ(merger.Objects().size(), 6000u);
  EXPECT_EQ(merger.PointPairChecks(), 0);
}

TEST(MultiViewMerge, DissimilarNeighboursNeedNoPointTests) {
  const LabelProbabilities unsure = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
  MultiViewMerger merger;
  ASSERT_TRUE(merger.AddView(0, Box(kBoxCenterM, 0)).ok());
  const int64_t checks_for_one_box = merger.PointPairChecks();
  ASSERT_TRUE(merger.AddView(1, Box(kBoxCenterM, 0, unsure)).ok());
  // The new faces test only each other, as the first box's faces did; never the first box.
  EXPECT_EQ(merger.PointPairChecks(), 2 * checks_for_one_box);
}

TEST(MultiViewMerge, JsonExport) {
  MultiViewMerger merger;
  ASSERT_TRUE(merger.AddView(3, {PointSegment(8, Eigen::Vector3f(0, 0, 0))}).ok());
  const nlohmann::json json = MergedObjectsToJson(merger.Objects());
  ASSERT_EQ(json.size(), 1u);
  EXPECT_EQ(json[0]["members"], nlohmann::json::parse("[[3, 8]]"));
  EXPECT_EQ(json[0]["num_points"], 1);
  EXPECT_NEAR(json[0]["probabilities"]["graspable"].get<double>(), 0.2, 1e-6);
}

}  // namespace
}  // namespace affmap
