#include "pipeline/segmentation_quality.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>
#include <utility>

namespace affmap {
namespace {

/// Labelled points of one view: per (segment, object) pair, per segment (any object) and per
/// object (every point, in a segment or not).
struct ViewCounts {
  std::unordered_map<uint64_t, size_t> pair_points;
  std::unordered_map<int32_t, size_t> segment_points;
  std::unordered_map<uint32_t, size_t> object_points;
};

uint64_t PairKey(int32_t segment, uint32_t object) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(segment)) << 32) | object;
}

int32_t SegmentOfKey(uint64_t key) { return static_cast<int32_t>(key >> 32); }
uint32_t ObjectOfKey(uint64_t key) { return static_cast<uint32_t>(key & 0xffffffffu); }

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

/// Per segment, the points of its second largest object.
std::unordered_map<int32_t, size_t> SecondObjectPoints(const ViewCounts& counts) {
  std::unordered_map<int32_t, std::pair<size_t, size_t>> top_two;
  for (const auto& [key, points] : counts.pair_points) {
    auto& [first, second] = top_two[SegmentOfKey(key)];
    second = std::max(second, std::min(first, points));
    first = std::max(first, points);
  }
  std::unordered_map<int32_t, size_t> second;
  for (const auto& [segment, pair] : top_two) second[segment] = pair.second;
  return second;
}

/// Per object, the best IoU of a segment with it (labelled points of any object count).
std::unordered_map<uint32_t, double> BestIou(const ViewCounts& counts) {
  std::unordered_map<uint32_t, double> best;
  for (const auto& [key, points] : counts.pair_points) {
    const size_t united = counts.segment_points.at(SegmentOfKey(key)) +
                          counts.object_points.at(ObjectOfKey(key)) - points;
    double& value = best[ObjectOfKey(key)];
    value = std::max(value, static_cast<double>(points) / static_cast<double>(united));
  }
  return best;
}

}  // namespace

void SegmentationQuality::AddView(std::span<const int32_t> point_segment,
                                  std::span<const uint32_t> point_object,
                                  std::span<const uint32_t> segment_majority,
                                  const std::function<bool(uint32_t)>& scored) {
  const ViewCounts counts = CountView(point_segment, point_object);
  const auto leader_of = [&](int32_t segment) {
    const auto index = static_cast<size_t>(segment);
    return index < segment_majority.size() ? segment_majority[index] : 0u;
  };
  const auto scored_segment = [&](int32_t segment) {
    const uint32_t leader = leader_of(segment);
    return leader != 0 && scored(leader);
  };
  ++views;
  const auto best_iou = BestIou(counts);
  for (const auto& [object, points] : counts.object_points) {
    if (!scored(object)) continue;
    labelled_points += points;
    unsegmented_points += points;  // less its points in segments, below
    ++object_views;
    const auto best = best_iou.find(object);
    best_iou_sum += best == best_iou.end() ? 0.0 : best->second;
  }
  for (const auto& [key, points] : counts.pair_points) {
    if (!scored(ObjectOfKey(key))) continue;
    unsegmented_points -= points;
    if (!scored_segment(SegmentOfKey(key))) {
      unscored_segment_points += points;
    } else if (leader_of(SegmentOfKey(key)) != ObjectOfKey(key)) {
      foreign_points += points;
    }
  }
  const auto second = SecondObjectPoints(counts);
  for (const auto& [segment, points] : counts.segment_points) {
    if (!scored_segment(segment)) continue;
    ++segments;
    const double second_share =
        static_cast<double>(second.at(segment)) / static_cast<double>(points);
    if (second_share > kMixedSegmentShare) ++mixed_segments;
  }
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
