// What the sensor saw along the ray through a point: free space in front of the nearest return,
// the surface itself, or what lies behind it. The push evidence asks it of the space an object
// would be pushed into, where a blocker the view cannot show may stand. Base frame, metres.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "sdk/affmap_plugin.h"

namespace affmap::plugins {

/// How a point lies against the nearest return along its ray from the sensor.
enum class Sight {
  kFree,      ///< in front of the nearest return: the sensor saw through it
  kSurface,   ///< at the nearest return, within the tolerance
  kHidden,    ///< behind the nearest return
  kNoReturn,  ///< no point of the view lies in that direction (outside the view, out of range)
};

/// The nearest return per direction from the sensor origin, binned on a cube map (six faces of
/// face_cells x face_cells bins, 0.45 degrees at a face's centre for 256, finer towards its
/// edges) and looked up with the bins around (a return within a bin of the ray counts; the bins
/// around stop at a face's edge). Every finite point of the view enters it; a view joined from
/// several of a scene (whose sensors stand a few centimetres apart) is seen from its one origin.
class ViewVisibility {
 public:
  /// Bins every finite point of view, seen from view.sensor_origin_base (the base frame's
  /// origin when it is null), on up to `threads` threads (at least 1; the result does not
  /// depend on it).
  explicit ViewVisibility(const affmap_segmented_view& view, int threads = 1, int face_cells = 256);

  /// Where point_base lies along its ray: a point is at the surface when within
  /// surface_tolerance_m (at least 0; plus Kinect-like noise growing with the square of the
  /// range) of the nearest return.
  Sight SightOf(const Eigen::Vector3f& point_base, float surface_tolerance_m) const;

 private:
  /// Per face, one value per bin (row-major, face_cells x face_cells); empty for a face no
  /// point lies on.
  using Faces = std::array<std::vector<float>, 6>;

  /// The squared range (m^2) of the nearest return per bin among points [first, end) of view,
  /// INFINITY in a bin without one.
  Faces NearestPerBin(const affmap_segmented_view& view, size_t first, size_t end) const;
  /// The face and the bin within it of a direction; false for the zero vector.
  bool BinOf(const Eigen::Vector3f& ray, int& face, int& bin) const;

  Eigen::Vector3f origin_base_;
  int face_cells_;
  /// Per face, the squared range (m^2) of the nearest return in each bin and the eight around
  /// it on its face (points sparser than the bins leave some empty), INFINITY where none.
  Faces nearest_around_m2_;
};

}  // namespace affmap::plugins
