#include "service/read_model.h"

#include <gtest/gtest.h>

namespace affmap {
namespace {

SegmentSummary Segment(int64_t id, int64_t scan, float liftable, store::Vec3 centroid) {
  SegmentSummary s;
  s.id = id;
  s.scan_id = scan;
  s.probabilities = {0.5f, 0.5f, 0.5f, 0.5f, liftable, 0.1f};
  s.entropy = LabelEntropy(s.probabilities, EntropyForm::kBernoulli);
  s.centroid = centroid;
  s.num_points = 100;
  return s;
}

void AddThreeSegments(MapReadModel& model) {
  model.AddSegments({Segment(1, 10, 0.2f, {0, 0, 0}), Segment(2, 10, 0.9f, {1, 0, 0}),
                     Segment(3, 11, 0.6f, {2, 0, 0})});
}

TEST(ReadModel, FiltersByScanAffordanceAndBoxAndPages) {
  MapReadModel model;
  AddThreeSegments(model);
  int64_t total = 0;
  SegmentFilter by_scan;
  by_scan.scan = 10;
  EXPECT_EQ(model.Query(by_scan, &total).size(), 2u);
  EXPECT_EQ(total, 2);
  SegmentFilter liftable;
  liftable.affordance = kLiftable;
  liftable.min_probability = 0.5f;
  auto page = model.Query(liftable, &total);
  ASSERT_EQ(page.size(), 2u);
  EXPECT_EQ(page[0].id, 2);
  SegmentFilter box;
  box.bbox = std::array<float, 6>{0.5f, -1, -1, 2.5f, 1, 1};
  box.limit = 1;
  box.offset = 1;
  page = model.Query(box, &total);
  EXPECT_EQ(total, 2);
  ASSERT_EQ(page.size(), 1u);
  EXPECT_EQ(page[0].id, 3);
}

TEST(ReadModel, CandidatesRankByScoreAndObjectsTakeTheirMembers) {
  MapReadModel model;
  AddThreeSegments(model);
  CandidateQuery query;
  query.affordance = kLiftable;
  auto ranked = model.Candidates(query);
  ASSERT_TRUE(ranked.ok());
  ASSERT_EQ(ranked->size(), 3u);
  EXPECT_EQ((*ranked)[0].id, 2);
  EXPECT_GE((*ranked)[0].score, (*ranked)[1].score);
  EXPECT_FLOAT_EQ((*ranked)[0].centroid[0], 1.0f);

  ObjectSummary object;
  object.id = 2;
  object.members = {2, 3};
  object.probabilities = {0.5f, 0.5f, 0.5f, 0.5f, 0.75f, 0.1f};
  model.SetObjects({object});
  EXPECT_EQ(model.Segment(3)->object_id, 2);
  EXPECT_EQ(model.Segment(1)->object_id, 0);
  query.objects = true;
  ranked = model.Candidates(query);
  ASSERT_TRUE(ranked.ok());
  ASSERT_EQ(ranked->size(), 1u);
  EXPECT_NEAR((*ranked)[0].probability, 0.75f, 1e-6);
}

ObjectSummary ObjectOf(std::vector<int64_t> members) {
  ObjectSummary object;
  object.id = members.front();
  object.members = std::move(members);
  return object;
}

// What an upload does: the object holding the new segments replaces the one it absorbed.
TEST(ReadModel, ReplaceObjectsDropsTheAbsorbedAndMovesTheirSegments) {
  MapReadModel model;
  AddThreeSegments(model);
  model.AddSegments({Segment(5, 12, 0.5f, {3, 0, 0}), Segment(4, 12, 0.5f, {4, 0, 0})});
  std::vector<int64_t> ids;
  for (const SegmentSummary& s : model.AllSegments()) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<int64_t>{1, 2, 3, 4, 5}));  // merged in id order
  model.SetObjects({ObjectOf({1, 2}), ObjectOf({3}), ObjectOf({4})});

  const std::vector<int64_t> absorbed = {3};
  model.ReplaceObjects(absorbed, {ObjectOf({1, 2, 3, 5})});
  int64_t total = 0;
  const std::vector<ObjectSummary> objects = model.Objects(10, 0, &total);
  ASSERT_EQ(total, 2);
  EXPECT_EQ(objects[0].id, 1);
  EXPECT_EQ(objects[0].members, (std::vector<int64_t>{1, 2, 3, 5}));
  EXPECT_EQ(objects[1].id, 4);
  for (int64_t id : {1, 2, 3, 5}) EXPECT_EQ(model.Segment(id)->object_id, 1) << id;
  EXPECT_EQ(model.Segment(4)->object_id, 4);
  const std::vector<int64_t> some = {5, 9, 2};
  const std::vector<SegmentSummary> found = model.Segments(some);
  ASSERT_EQ(found.size(), 2u);  // 9 is not held
  EXPECT_EQ(found[0].id, 2);
  EXPECT_EQ(found[1].id, 5);
}

TEST(ReadModel, RemoveScanLabelsAndScores) {
  MapReadModel model;
  AddThreeSegments(model);
  model.RemoveScan(10);
  EXPECT_EQ(model.NumSegments(), 1u);
  EXPECT_FALSE(model.Segment(1).has_value());
  store::LabelRecord labels;
  labels.labels[kLiftable] = true;
  labels.by = "alice";
  const int64_t ids[] = {3};
  model.SetLabels(ids, labels);
  ASSERT_TRUE(model.Segment(3)->labels.has_value());
  EXPECT_EQ(model.Segment(3)->labels->by, "alice");
  const store::SegmentScore scores[] = {{3, {0, 0, 0, 0, 1, 0}, 0.0}};
  model.SetScores(scores);
  EXPECT_EQ(model.Segment(3)->probabilities[kLiftable], 1.0f);
}

}  // namespace
}  // namespace affmap
