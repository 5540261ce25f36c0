// Solid geometry of scene parts in the robot base frame (x forward, y left, z up, metres):
// footprints seen from above, object bounding boxes, and positive-volume overlap tests.
#pragma once

#include <Eigen/Core>

#include "core/scene.h"

namespace affmap::synth {

/// An intersection counts only when it is deeper than this on every axis.
inline constexpr double kMinOverlapM = 1e-6;

/// A shape in the xy plane of the base frame: a yawed rectangle or a circle.
struct Footprint {
  bool is_circle = false;
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size_m = Eigen::Vector2d::Zero();  ///< rectangle half extents, own axes
  double yaw_rad = 0.0;                                   ///< rectangle rotation about +z
  double radius_m = 0.0;                                  ///< circle radius
};

/// An object's oriented bounding box: aligned with the yaw of its first part (all parts of an
/// object share one yaw).
struct ObjectBox {
  Footprint footprint;  ///< the box seen from above (a rectangle)
  double bottom_z_m = 0.0;
  double top_z_m = 0.0;

  /// Vertical extent of the box.
  double height_m() const { return top_z_m - bottom_z_m; }
};

/// Lowest z of a part.
double PartBottomZ(const Part& part);
/// Highest z of a part.
double PartTopZ(const Part& part);
/// The smallest of a part's dimensions (box width, depth or height; cylinder diameter or height).
double PartSmallestDimension(const Part& part);
/// A part seen from above.
Footprint PartFootprint(const Part& part);
/// The oriented bounding box of an object's parts (all zero for an object without parts).
ObjectBox ComputeObjectBox(const SceneObject& object);

/// True when two footprints intersect deeper than kMinOverlapM.
bool FootprintsOverlap(const Footprint& a, const Footprint& b);
/// True when part a, translated by offset_a_m, and part b share a positive volume.
bool PartsOverlap(const Part& a, const Eigen::Vector3d& offset_a_m, const Part& b);
/// True when any part of a, translated by offset_a_m, overlaps any part of b.
bool ObjectsOverlap(const SceneObject& a, const Eigen::Vector3d& offset_a_m, const SceneObject& b);

}  // namespace affmap::synth
