// How closely the segments of labelled views follow the objects. Every segment takes the labels
// of its majority object (the spec), so points a segment shares with another object, and objects
// cut into many small segments, decide Table II as much as the classifier does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace affmap {

/// Segmentation figures summed over views; points are labelled points of scored objects.
struct SegmentationQuality {
  size_t views = 0;
  size_t labelled_points = 0;     ///< points of scored objects
  size_t unsegmented_points = 0;  ///< of those, in no segment
  size_t foreign_points = 0;      ///< in a segment whose majority object is another one
  size_t segments = 0;            ///< segments holding labelled points
  size_t mixed_segments = 0;      ///< segments whose second object holds over 20 % of their points
  size_t object_views = 0;        ///< (object, view) pairs with labelled points
  double best_iou_sum = 0;        ///< over those pairs, the best segment's IoU with the object

  /// Adds one view: per point its segment (-1: none) and its scored object (0: none).
  void AddView(std::span<const int32_t> point_segment, std::span<const uint32_t> point_object);
  /// Adds the figures of another set of views.
  void Add(const SegmentationQuality& other);
};

/// One line for people: shares of points in no segment and in a foreign segment, the mixed
/// segments, and the mean best IoU per object and view.
std::string FormatSegmentationQuality(const SegmentationQuality& quality);

}  // namespace affmap
