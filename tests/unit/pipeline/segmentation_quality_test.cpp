// Known answers of the segmentation figures `affmap train` and `affmap eval` print.
#include "pipeline/segmentation_quality.h"

#include <gtest/gtest.h>

#include <vector>

namespace affmap {
namespace {

// Thirteen points. Objects 5 and 7 are scored, object 9 is not. Segment 0 holds three points of
// object 5 and one of object 7; segment 1 two of object 7 and an unlabelled point; segment 2 only
// an unlabelled point; segment 3, led by object 9, two of it and one of object 5. One point of
// object 5 and one of object 7 are in no segment.
const std::vector<int32_t> kSegments = {0, 0, 0, 0, 1, 1, 1, -1, -1, 2, 3, 3, 3};
const std::vector<uint32_t> kObjects = {5, 5, 5, 7, 7, 7, 0, 7, 5, 0, 9, 9, 5};
const std::vector<uint32_t> kMajority = {5, 7, 0, 9};

bool Scored(uint32_t id) { return id == 3 || id == 5 || id == 7; }

SegmentObjectPoints ViewCounts() { return CountSegmentObjectPoints(kSegments, kObjects, 4); }

TEST(SegmentationQualityTest, MajorityObjectIsTheLargestAndOfEqualsTheSmallerId) {
  EXPECT_EQ(MajorityObjects(ViewCounts()), kMajority);
  // Segment 0: two points each of objects 8 and 4; segment 1: none; segment 2 (id 5) past the
  // segment count counts for no segment.
  const auto tie = CountSegmentObjectPoints(std::vector<int32_t>{0, 0, 0, 0, 5},
                                            std::vector<uint32_t>{8, 4, 8, 4, 9}, 2);
  EXPECT_EQ(MajorityObjects(tie), (std::vector<uint32_t>{4, 0}));
  EXPECT_EQ(tie.of_object.at(9), 1u);
}

TEST(SegmentationQualityTest, CountsPointsSegmentsAndBestOverlapOfOneView) {
  SegmentationQuality quality;
  quality.AddView(ViewCounts(), kMajority, Scored);
  EXPECT_EQ(quality.views, 1u);
  EXPECT_EQ(quality.labelled_points, 9u);  // objects 5 and 7 only
  EXPECT_EQ(quality.unsegmented_points, 2u);
  EXPECT_EQ(quality.unscored_segment_points, 1u);  // object 5's point in segment 3
  EXPECT_EQ(quality.foreign_points, 1u);           // object 7's point in segment 0
  EXPECT_EQ(quality.segments, 2u);        // segment 2 has no labelled point, 3 is not scored
  EXPECT_EQ(quality.mixed_segments, 1u);  // segment 0: 1 of 4 points is over 20 %
  EXPECT_EQ(quality.object_views, 2u);
  // Object 5: segment 0, 3 / (4 + 5 - 3) beats 1 / 7 in segment 3. Object 7: segment 1,
  // 2 / (2 + 4 - 2) beats 1 / 7 in segment 0.
  EXPECT_DOUBLE_EQ(quality.best_iou_sum, 0.5 + 0.5);
  EXPECT_EQ(FormatSegmentationQuality(quality),
            "Segmentation: 2 scored segments in 1 views; of the scored objects' points 22.2 % "
            "are in no segment, 11.1 % in a segment an unscored object leads and 11.1 % in a "
            "segment another object leads; 50.0 % of the scored segments mixed (a second object "
            "over 20 % of their labelled points); best segment per object and view: mean IoU "
            "0.50");
}

TEST(SegmentationQualityTest, AddSumsViews) {
  SegmentationQuality one, two;
  one.AddView(ViewCounts(), kMajority, Scored);
  two.AddView(ViewCounts(), kMajority, Scored);
  two.AddView(CountSegmentObjectPoints(std::vector<int32_t>{0, 0}, std::vector<uint32_t>{3, 3}, 1),
              std::vector<uint32_t>{3}, Scored);
  one.Add(two);
  EXPECT_EQ(one.views, 3u);
  EXPECT_EQ(one.labelled_points, 20u);
  EXPECT_EQ(one.unsegmented_points, 4u);
  EXPECT_EQ(one.unscored_segment_points, 2u);
  EXPECT_EQ(one.foreign_points, 2u);
  EXPECT_EQ(one.segments, 5u);
  EXPECT_EQ(one.mixed_segments, 2u);
  EXPECT_EQ(one.object_views, 5u);
  EXPECT_DOUBLE_EQ(one.best_iou_sum, 3.0);
}

TEST(SegmentationQualityTest, NothingLabelledGivesZeroesNotNaN) {
  SegmentationQuality quality;
  quality.AddView(
      CountSegmentObjectPoints(std::vector<int32_t>{0, 1}, std::vector<uint32_t>{0, 0}, 2),
      std::vector<uint32_t>{0, 0}, Scored);
  EXPECT_EQ(quality.labelled_points, 0u);
  EXPECT_EQ(FormatSegmentationQuality(quality),
            "Segmentation: 0 scored segments in 1 views; of the scored objects' points 0.0 % "
            "are in no segment, 0.0 % in a segment an unscored object leads and 0.0 % in a "
            "segment another object leads; 0.0 % of the scored segments mixed (a second object "
            "over 20 % of their labelled points); best segment per object and view: mean IoU "
            "0.00");
}

}  // namespace
}  // namespace affmap
