// How closely the segments of labelled views follow the objects. Every segment takes the labels
// of its majority object (the spec), so points a segment shares with another object, and objects
// cut into many small segments, decide Table II as much as the classifier does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace affmap {

/// A segment is mixed when its second object holds more than this share of its labelled points.
inline constexpr double kMixedSegmentShare = 0.2;

/// The labelled points of one view counted per segment and object: what each segment's majority
/// object and the segmentation figures both come from.
struct SegmentObjectPoints {
  std::vector<std::unordered_map<uint32_t, size_t>>
      of_segment;                                  ///< per segment id: object -> points
  std::unordered_map<uint32_t, size_t> of_object;  ///< object -> all its points, segmented or not
};

/// Counts the points with an object (point_object != 0) per segment (point_segment in
/// [0, num_segments); others are in no segment) and per object.
SegmentObjectPoints CountSegmentObjectPoints(std::span<const int32_t> point_segment,
                                             std::span<const uint32_t> point_object,
                                             size_t num_segments);

/// Per segment, the object holding most of its points (of equals the smaller id); 0 when none.
/// A segment takes this object's labels (the spec).
std::vector<uint32_t> MajorityObjects(const SegmentObjectPoints& counts);

/// Segmentation figures summed over views. "Scored" points belong to objects Table II scores;
/// a segment is scored when its majority object is.
struct SegmentationQuality {
  size_t views = 0;                    ///< views added
  size_t labelled_points = 0;          ///< points of scored objects
  size_t unsegmented_points = 0;       ///< of those, in no segment
  size_t unscored_segment_points = 0;  ///< in a segment led by an unscored object: no row
  size_t foreign_points = 0;           ///< in a scored segment led by another object
  size_t segments = 0;                 ///< scored segments
  size_t mixed_segments = 0;           ///< of those, mixed (kMixedSegmentShare)
  size_t object_views = 0;             ///< (scored object, view) pairs with points
  double best_iou_sum = 0;             ///< over those pairs, the best segment's IoU with the object

  /// Adds one view: its counts, each segment's majority object (MajorityObjects) and which
  /// objects are scored.
  void AddView(const SegmentObjectPoints& counts, std::span<const uint32_t> segment_majority,
               const std::function<bool(uint32_t)>& scored);
  /// Adds the figures of another set of views.
  void Add(const SegmentationQuality& other);
};

/// One line for people: the shares of scored points in no segment, in unscored segments and in
/// another object's segment, the mixed segments, and the mean best IoU per object and view.
std::string FormatSegmentationQuality(const SegmentationQuality& quality);

}  // namespace affmap
