#include "pipeline/segmentation_quality.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>
#include <utility>

namespace affmap {
namespace {

/// The points of a segment's second largest object.
size_t SecondLargest(const std::unordered_map<uint32_t, size_t>& objects) {
  size_t first = 0, second = 0;
  for (const auto& [object, points] : objects) {
    second = std::max(second, std::min(first, points));
    first = std::max(first, points);
  }
  return second;
}

size_t Total(const std::unordered_map<uint32_t, size_t>& objects) {
  size_t total = 0;
  for (const auto& [object, points] : objects) total += points;
  return total;
}

}  // namespace

SegmentObjectPoints CountSegmentObjectPoints(std::span<const int32_t> point_segment,
                                             std::span<const uint32_t> point_object,
                                             size_t num_segments) {
  SegmentObjectPoints counts;
  counts.of_segment.resize(num_segments);
  const size_t n = std::min(point_segment.size(), point_object.size());
  for (size_t i = 0; i < n; ++i) {
    const uint32_t object = point_object[i];
    if (object == 0) continue;
    ++counts.of_object[object];
    const int32_t segment = point_segment[i];
    if (segment >= 0 && static_cast<size_t>(segment) < num_segments) {
      ++counts.of_segment[segment][object];
    }
  }
  return counts;
}

std::vector<uint32_t> MajorityObjects(const SegmentObjectPoints& counts) {
  std::vector<uint32_t> majority(counts.of_segment.size(), 0);
  for (size_t s = 0; s < counts.of_segment.size(); ++s) {
    size_t best = 0;
    for (const auto& [object, points] : counts.of_segment[s]) {
      if (points > best || (points == best && object < majority[s])) {
        best = points;
        majority[s] = object;
      }
    }
  }
  return majority;
}

void SegmentationQuality::AddView(const SegmentObjectPoints& counts,
                                  std::span<const uint32_t> segment_majority,
                                  const std::function<bool(uint32_t)>& scored) {
  ++views;
  for (const auto& [object, points] : counts.of_object) {
    if (!scored(object)) continue;
    labelled_points += points;
    unsegmented_points += points;  // less its points in segments, below
    ++object_views;
  }
  std::unordered_map<uint32_t, double> best_iou;  // objects in no segment add 0
  for (size_t s = 0; s < counts.of_segment.size(); ++s) {
    const auto& objects = counts.of_segment[s];
    if (objects.empty()) continue;
    const uint32_t leader = s < segment_majority.size() ? segment_majority[s] : 0;
    const bool scored_segment = leader != 0 && scored(leader);
    const size_t total = Total(objects);
    if (scored_segment) {
      ++segments;
      if (static_cast<double>(SecondLargest(objects)) >
          kMixedSegmentShare * static_cast<double>(total)) {
        ++mixed_segments;
      }
    }
    for (const auto& [object, points] : objects) {
      if (!scored(object)) continue;
      unsegmented_points -= points;
      if (!scored_segment) {
        unscored_segment_points += points;
      } else if (object != leader) {
        foreign_points += points;
      }
      const size_t united = total + counts.of_object.at(object) - points;
      double& best = best_iou[object];
      best = std::max(best, static_cast<double>(points) / static_cast<double>(united));
    }
  }
  for (const auto& [object, iou] : best_iou) best_iou_sum += iou;
}

void SegmentationQuality::Add(const SegmentationQuality& other) {
  views += other.views;
  labelled_points += other.labelled_points;
  unsegmented_points += other.unsegmented_points;
  unscored_segment_points += other.unscored_segment_points;
  foreign_points += other.foreign_points;
  segments += other.segments;
  mixed_segments += other.mixed_segments;
  object_views += other.object_views;
  best_iou_sum += other.best_iou_sum;
}

std::string FormatSegmentationQuality(const SegmentationQuality& quality) {
  const auto percent = [&](size_t part) {
    return quality.labelled_points == 0
               ? 0.0
               : 100.0 * static_cast<double>(part) / static_cast<double>(quality.labelled_points);
  };
  const double mixed = quality.segments == 0 ? 0.0
                                             : 100.0 * static_cast<double>(quality.mixed_segments) /
                                                   static_cast<double>(quality.segments);
  const double iou = quality.object_views == 0
                         ? 0.0
                         : quality.best_iou_sum / static_cast<double>(quality.object_views);
  char line[640];
  std::snprintf(line, sizeof line,
                "Segmentation: %zu scored segments in %zu views; of the scored objects' points "
                "%.1f %% are in no segment, %.1f %% in a segment an unscored object leads and "
                "%.1f %% in a segment another object leads; %.1f %% of the scored segments "
                "mixed (a second object over %.0f %% of their labelled points); best segment per "
                "object and view: mean IoU %.2f",
                quality.segments, quality.views, percent(quality.unsegmented_points),
                percent(quality.unscored_segment_points), percent(quality.foreign_points), mixed,
                100.0 * kMixedSegmentShare, iou);
  return line;
}

}  // namespace affmap
