#include <gtest/gtest.h>

#include "store_test_util.h"

namespace affmap::store {
namespace {

using test::StoreTest;

void ExpectSameSummary(const SegmentRecord& got, const SegmentRecord& want) {
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.scan_id, want.scan_id);
  EXPECT_EQ(got.map, want.map);
  EXPECT_EQ(got.index_in_scan, want.index_in_scan);
  EXPECT_EQ(got.probabilities, want.probabilities);
  EXPECT_DOUBLE_EQ(got.entropy, want.entropy);
  EXPECT_EQ(got.centroid, want.centroid);
  EXPECT_EQ(got.bbox_min, want.bbox_min);
  EXPECT_EQ(got.bbox_max, want.bbox_max);
  EXPECT_EQ(got.num_points, want.num_points);
}

TEST_F(StoreTest, ListSegmentsIsTheReadModelWithoutBlobs) {
  std::vector<SegmentRecord> inserted;
  test::InsertSample(*store_, "lab", 3, &inserted);
  test::InsertSample(*store_, "other", 2);
  Result<std::vector<SegmentRecord>> listed = store_->ListSegments("lab");
  ASSERT_TRUE(listed.ok()) << listed.status().ToString();
  ASSERT_EQ(listed->size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    ExpectSameSummary((*listed)[i], inserted[i]);
    EXPECT_TRUE((*listed)[i].point_indices.empty());
    EXPECT_TRUE((*listed)[i].features.empty());
    EXPECT_FALSE((*listed)[i].labels.has_value());
    EXPECT_FALSE((*listed)[i].object_id.has_value());
  }
  EXPECT_EQ(store_->ListSegments("nowhere").status().code(), ErrorCode::kNotFound);
}

TEST_F(StoreTest, GetSegmentHasPointIndicesAndFeatures) {
  std::vector<SegmentRecord> inserted;
  test::InsertSample(*store_, "lab", 2, &inserted);
  Result<SegmentRecord> got = store_->GetSegment("lab", inserted[1].id);
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  ExpectSameSummary(got.value(), inserted[1]);
  EXPECT_EQ(got->point_indices, inserted[1].point_indices);
  EXPECT_EQ(got->features, inserted[1].features);
  Result<SegmentRecord> wrong_map = store_->GetSegment("other", inserted[1].id);
  EXPECT_EQ(wrong_map.status().code(), ErrorCode::kNotFound);
  EXPECT_EQ(wrong_map.status().message(),
            "segment " + std::to_string(inserted[1].id) + " not found in map 'other'");
}

TEST_F(StoreTest, ActivateRescoredSkipsDeletedSegmentsAndRecordsTheModel) {
  std::vector<SegmentRecord> inserted;
  const int64_t scan_id = test::InsertSample(*store_, "lab", 2, &inserted);
  const int64_t deleted_scan_id = test::InsertSample(*store_, "lab", 1);
  ASSERT_TRUE(store_->DeleteScan("lab", deleted_scan_id).ok());
  ModelRecord model;
  model.name = "rescorer";
  model.source = "trained";
  model.model_json = "{}";
  Result<int64_t> model_id = store_->InsertModel(model);
  ASSERT_TRUE(model_id.ok()) << model_id.status().ToString();
  const LabelProbabilities p = {0.9f, 0.8f, 0.7f, 0.6f, 0.5f, 0.4f};
  Rescore rescore;
  rescore.model_id = *model_id;
  rescore.scores = {{inserted[0].id, p, 0.125}, {999999, p, 1.0}};
  rescore.scan_ids = {scan_id, deleted_scan_id};
  Result<size_t> written = store_->ActivateRescored(rescore);
  ASSERT_TRUE(written.ok()) << written.status().ToString();
  EXPECT_EQ(*written, 1u);
  EXPECT_EQ(store_->ActiveModelId().value(), *model_id);
  Result<SegmentRecord> got = store_->GetSegment("lab", inserted[0].id);
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(got->probabilities, p);
  EXPECT_DOUBLE_EQ(got->entropy, 0.125);
  got = store_->GetSegment("lab", inserted[1].id);
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(got->probabilities, inserted[1].probabilities);  // not in the rescore
  Result<ScanRecord> scan = store_->GetScan("lab", scan_id);
  ASSERT_TRUE(scan.ok());
  EXPECT_EQ(scan->model_id, *model_id);

  // A model that is not stored: nothing of the rescore is kept.
  const LabelProbabilities q = {0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f};
  rescore.model_id = *model_id + 100;
  rescore.scores = {{inserted[1].id, q, 1.0}};
  EXPECT_EQ(store_->ActivateRescored(rescore).status().code(), ErrorCode::kNotFound);
  got = store_->GetSegment("lab", inserted[1].id);
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(got->probabilities, inserted[1].probabilities);  // rolled back
  EXPECT_EQ(store_->GetScan("lab", scan_id)->model_id, *model_id);
  EXPECT_EQ(store_->ActiveModelId().value(), *model_id);
}

TEST_F(StoreTest, SegmentFeaturesCoverEveryMapAfterAnId) {
  std::vector<SegmentRecord> lab, other;
  test::InsertSample(*store_, "lab", 2, &lab);
  test::InsertSample(*store_, "other", 1, &other);
  Result<std::vector<SegmentRecord>> all = store_->SegmentFeatures();
  ASSERT_TRUE(all.ok()) << all.status().ToString();
  ASSERT_EQ(all->size(), 3u);
  EXPECT_EQ((*all)[0].id, lab[0].id);
  EXPECT_EQ((*all)[2].map, "other");
  EXPECT_EQ((*all)[2].scan_id, other[0].scan_id);
  EXPECT_EQ((*all)[2].features, other[0].features);
  Result<std::vector<SegmentRecord>> newer = store_->SegmentFeatures(lab[0].id);
  ASSERT_TRUE(newer.ok()) << newer.status().ToString();
  ASSERT_EQ(newer->size(), 2u);
  EXPECT_EQ((*newer)[0].id, lab[1].id);
  EXPECT_EQ((*newer)[1].id, other[0].id);
}

TEST_F(StoreTest, LabelsArePutReplacedAndListed) {
  std::vector<SegmentRecord> lab, other;
  test::InsertSample(*store_, "lab", 3, &lab);
  test::InsertSample(*store_, "other", 2, &other);
  LabelRecord liftable;
  liftable.labels[kLiftable] = true;
  liftable.by = "alice";
  liftable.at = "2026-01-01T00:00:00.000Z";
  ASSERT_TRUE(store_->PutLabels("lab", {lab[0].id, lab[2].id}, liftable).ok());
  LabelRecord graspable;
  graspable.labels[kGraspable] = true;  // "by" and "at" default
  ASSERT_TRUE(store_->PutLabels("lab", {lab[2].id}, graspable).ok());
  ASSERT_TRUE(store_->PutLabels("other", {other[1].id}, liftable).ok());

  Result<SegmentRecord> got = store_->GetSegment("lab", lab[0].id);
  ASSERT_TRUE(got.ok());
  ASSERT_TRUE(got->labels.has_value());
  EXPECT_EQ(got->labels->labels, liftable.labels);
  EXPECT_EQ(got->labels->by, "alice");
  EXPECT_EQ(got->labels->at, liftable.at);
  got = store_->GetSegment("lab", lab[2].id);
  ASSERT_TRUE(got.ok() && got->labels.has_value());
  EXPECT_EQ(got->labels->labels, graspable.labels);
  EXPECT_EQ(got->labels->by, "anonymous");
  EXPECT_FALSE(got->labels->at.empty());

  Result<std::vector<SegmentRecord>> labelled = store_->LabelledSegments({"lab"});
  ASSERT_TRUE(labelled.ok()) << labelled.status().ToString();
  ASSERT_EQ(labelled->size(), 2u);
  EXPECT_EQ((*labelled)[0].id, lab[0].id);
  EXPECT_EQ((*labelled)[0].features, lab[0].features);
  EXPECT_TRUE((*labelled)[0].labels.has_value());
  labelled = store_->LabelledSegments({});
  ASSERT_TRUE(labelled.ok());
  EXPECT_EQ(labelled->size(), 3u);
  EXPECT_EQ(store_->LabelledSegments({"nowhere"}).status().code(), ErrorCode::kNotFound);
}

TEST_F(StoreTest, PutLabelsRefusesSegmentsOfAnotherMapAndWritesNone) {
  std::vector<SegmentRecord> lab, other;
  test::InsertSample(*store_, "lab", 1, &lab);
  test::InsertSample(*store_, "other", 1, &other);
  LabelRecord labels;
  labels.labels[kPushableLeft] = true;
  const Status status = store_->PutLabels("lab", {lab[0].id, other[0].id}, labels);
  EXPECT_EQ(status.code(), ErrorCode::kNotFound);
  Result<std::vector<SegmentRecord>> labelled = store_->LabelledSegments({});
  ASSERT_TRUE(labelled.ok());
  EXPECT_TRUE(labelled->empty());
}

}  // namespace
}  // namespace affmap::store
