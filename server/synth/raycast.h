// Ray casting against scene parts: slab test for yawed boxes, quadratic plus caps for vertical
// cylinders. Rays and parts are in the robot base frame.
#pragma once

#include <Eigen/Core>

#include "core/scene.h"

namespace affmap::synth {

/// A part made ready for many rays from one origin: the origin in the part's own frame.
struct PreparedPart {
  Part::Type type = Part::Type::kBox;
  Eigen::Vector3d origin_part_m = Eigen::Vector3d::Zero();  ///< ray origin, part frame
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Zero();    ///< box half extents
  double radius_m = 0.0;                                    ///< cylinder radius
  double half_height_m = 0.0;                               ///< cylinder half height
  double cos_yaw = 1.0, sin_yaw = 0.0;
};

/// A ray's first entry into a part.
struct RayHit {
  double t = 0.0;                                          ///< distance in ray units
  Eigen::Vector3d normal_base = Eigen::Vector3d::UnitZ();  ///< outward unit normal, base frame
};

/// Prepares a part for rays starting at origin_base_m.
PreparedPart PreparePart(const Part& part, const Eigen::Vector3d& origin_base_m);

/// The parameter t > 0 at which origin + t * direction_base first enters the part, or a negative
/// value when it misses (or starts inside). Fast path: no normal.
double IntersectDistance(const PreparedPart& part, const Eigen::Vector3d& direction_base);

/// Like IntersectDistance, with the outward normal at the hit; false when the ray misses.
bool IntersectWithNormal(const PreparedPart& part, const Eigen::Vector3d& direction_base,
                         RayHit* hit);

}  // namespace affmap::synth
