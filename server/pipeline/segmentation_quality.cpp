#include "pipeline/segmentation_quality.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>
#include <vector>

namespace affmap {
namespace {

constexpr double kMixedShare = 0.2;

/// Points per (segment, object) pair of one view, and the totals per segment and per object.
struct ViewCounts {
  std::unordered_map<uint64_t, size_t> pair_points;
  std::unordered_map<int32_t, size_t> segment_points;
  std::unordered_map<uint32_t, size_t> object_points;
};

uint64_t PairKey(int32_t segment, uint32_t object) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(segment)) << 32) | object;
}

ViewCounts CountView(std::span<const int32_t> point_segment,
                     std::span<const uint32_t> point_object) {
  ViewCounts counts;
  const size_t n = std::min(point_segment.size(), point_object.size());
  for (size_t i = 0; i < n; ++i) {
    const uint32_t object = point_object[i];
    if (object == 0) continue;
    ++counts.object_points[object];
    const int32_t segment = point_segment[i];
    if (segment < 0) continue;
    ++counts.segment_points[segment];
    ++counts.pair_points[PairKey(segment, object)];
  }
  return counts;
}

}  // namespace

void SegmentationQuality::AddView(std::span<const int32_t> point_segment,
                                  std::span<const uint32_t> point_object) {
  const ViewCounts counts = CountView(point_segment, point_object);
  ++views;
  // Per segment, the points of its largest and second largest object.
  std::unordered_map<int32_t, std::pair<size_t, size_t>> top_two;
  std::unordered_map<uint32_t, double> best_iou;
  for (const auto& [key, points] : counts.pair_points) {
    const auto segment = static_cast<int32_t>(key >> 32);
    const auto object = static_cast<uint32_t>(key & 0xffffffffu);
    auto& [first, second] = top_two[segment];
    if (points > first) {
      second = first;
      first = points;
    } else if (points > second) {
      second = points;
    }
    const double iou =
        static_cast<double>(points) / static_cast<double>(counts.segment_points.at(segment) +
                                                          counts.object_points.at(object) - points);
    best_iou[object] = std::max(best_iou[object], iou);
  }
  for (const auto& [object, points] : counts.object_points) {
    labelled_points += points;
    unsegmented_points += points;  // the segmented ones are taken off below
    ++object_views;
    best_iou_sum += best_iou[object];
  }
  for (const auto& [segment, points] : counts.segment_points) {
    const auto [first, second] = top_two.at(segment);
    ++segments;
    unsegmented_points -= points;
    foreign_points += points - first;
    if (static_cast<double>(second) > kMixedShare * static_cast<double>(points)) ++mixed_segments;
  }
}

void SegmentationQuality::Add(const SegmentationQuality& other) {
  views += other.views;
  labelled_points += other.labelled_points;
  unsegmented_points += other.unsegmented_points;
  foreign_points += other.foreign_points;
  segments += other.segments;
  mixed_segments += other.mixed_segments;
  object_views += other.object_views;
  best_iou_sum += other.best_iou_sum;
}

std::string FormatSegmentationQuality(const SegmentationQuality& q) {
  const auto percent = [](size_t part, size_t whole) {
    return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
  };
  const size_t segmented = q.labelled_points - q.unsegmented_points;
  char line[512];
  std::snprintf(line, sizeof line,
                "Segmentation: %zu segments in %zu views; of the labelled points %.1f %% are in "
                "no segment and %.1f %% of the rest in a segment another object leads; %.1f %% "
                "of the segments mixed (a second object over 20 %%); best segment per object "
                "and view: mean IoU %.2f",
                q.segments, q.views, percent(q.unsegmented_points, q.labelled_points),
                percent(q.foreign_points, segmented), percent(q.mixed_segments, q.segments),
                q.object_views == 0 ? 0.0 : q.best_iou_sum / static_cast<double>(q.object_views));
  return line;
}

}  // namespace affmap
