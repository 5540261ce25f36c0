// Known answers of the segmentation figures `affmap train` and `affmap eval` print.
#include "pipeline/segmentation_quality.h"

#include <gtest/gtest.h>

#include <vector>

namespace affmap {
namespace {

// Ten points: segment 0 holds three points of object 5 and one of object 7, segment 1 two of
// object 7 and an unlabelled point, segment 2 only an unlabelled point; one point of each object
// is in no segment.
const std::vector<int32_t> kSegments = {0, 0, 0, 0, 1, 1, 1, -1, -1, 2};
const std::vector<uint32_t> kObjects = {5, 5, 5, 7, 7, 7, 0, 7, 5, 0};

TEST(SegmentationQualityTest, CountsPointsSegmentsAndBestOverlapOfOneView) {
  SegmentationQuality quality;
  quality.AddView(kSegments, kObjects);
  EXPECT_EQ(quality.views, 1u);
  EXPECT_EQ(quality.labelled_points, 8u);
  EXPECT_EQ(quality.unsegmented_points, 2u);
  EXPECT_EQ(quality.foreign_points, 1u);  // object 7's point in segment 0
  EXPECT_EQ(quality.segments, 2u);        // segment 2 holds no labelled point
  EXPECT_EQ(quality.mixed_segments, 1u);  // segment 0: 1 of 4 points is over 20 %
  EXPECT_EQ(quality.object_views, 2u);
  // Object 5: segment 0, 3 / (4 + 4 - 3). Object 7: segment 1, 2 / (2 + 4 - 2) beats 1 / 7.
  EXPECT_DOUBLE_EQ(quality.best_iou_sum, 0.6 + 0.5);
  EXPECT_EQ(FormatSegmentationQuality(quality),
            "Segmentation: 2 segments in 1 views; of the labelled points 25.0 % are in no "
            "segment and 16.7 % of the rest in a segment another object leads; 50.0 % of the "
            "segments mixed (a second object over 20 %); best segment per object and view: mean "
            "IoU 0.55");
}

TEST(SegmentationQualityTest, AddSumsViews) {
  SegmentationQuality one, two;
  one.AddView(kSegments, kObjects);
  two.AddView(kSegments, kObjects);
  two.AddView(std::vector<int32_t>{0, 0}, std::vector<uint32_t>{3, 3});
  one.Add(two);
  EXPECT_EQ(one.views, 3u);
  EXPECT_EQ(one.labelled_points, 18u);
  EXPECT_EQ(one.unsegmented_points, 4u);
  EXPECT_EQ(one.segments, 5u);
  EXPECT_EQ(one.mixed_segments, 2u);
  EXPECT_EQ(one.object_views, 5u);
  EXPECT_DOUBLE_EQ(one.best_iou_sum, 2 * 1.1 + 1.0);
}

TEST(SegmentationQualityTest, NothingLabelledGivesZeroesNotNaN) {
  SegmentationQuality quality;
  quality.AddView(std::vector<int32_t>{0, 1}, std::vector<uint32_t>{0, 0});
  EXPECT_EQ(quality.labelled_points, 0u);
  EXPECT_EQ(FormatSegmentationQuality(quality),
            "Segmentation: 0 segments in 1 views; of the labelled points 0.0 % are in no "
            "segment and 0.0 % of the rest in a segment another object leads; 0.0 % of the "
            "segments mixed (a second object over 20 %); best segment per object and view: mean "
            "IoU 0.00");
}

}  // namespace
}  // namespace affmap
