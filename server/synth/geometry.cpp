#include "synth/geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace affmap::synth {
namespace {

Eigen::Vector2d RotateByYaw(const Eigen::Vector2d& v, double yaw_rad) {
  return Eigen::Rotation2Dd(yaw_rad) * v;
}

Eigen::Vector2d Axis(double yaw_rad, int index) {
  return index == 0 ? Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad))
                    : Eigen::Vector2d(-std::sin(yaw_rad), std::cos(yaw_rad));
}

/// Half width of a rectangle's projection onto a unit axis.
double ProjectedHalfWidth(const Footprint& rect, const Eigen::Vector2d& axis) {
  return rect.half_size_m.x() * std::abs(Axis(rect.yaw_rad, 0).dot(axis)) +
         rect.half_size_m.y() * std::abs(Axis(rect.yaw_rad, 1).dot(axis));
}

/// Separating-axis test on the four edge normals of two rectangles.
bool RectanglesOverlap(const Footprint& a, const Footprint& b) {
  const Eigen::Vector2d delta = b.centre_m - a.centre_m;
  for (const Footprint* owner : {&a, &b}) {
    for (int index = 0; index < 2; ++index) {
      const Eigen::Vector2d axis = Axis(owner->yaw_rad, index);
      const double depth =
          ProjectedHalfWidth(a, axis) + ProjectedHalfWidth(b, axis) - std::abs(delta.dot(axis));
      if (depth <= kMinOverlapM) return false;
    }
  }
  return true;
}

/// Closest point of the rectangle to the circle centre, compared with the radius.
bool RectangleCircleOverlap(const Footprint& rect, const Footprint& circle) {
  const Eigen::Vector2d p = RotateByYaw(circle.centre_m - rect.centre_m, -rect.yaw_rad);
  const Eigen::Vector2d h = rect.half_size_m;
  const bool inside = std::abs(p.x()) < h.x() && std::abs(p.y()) < h.y();
  if (inside) {
    const double inner = std::min(h.x() - std::abs(p.x()), h.y() - std::abs(p.y()));
    return circle.radius_m + inner > kMinOverlapM;
  }
  const Eigen::Vector2d closest(std::clamp(p.x(), -h.x(), h.x()), std::clamp(p.y(), -h.y(), h.y()));
  return (p - closest).norm() < circle.radius_m - kMinOverlapM;
}

bool CirclesOverlap(const Footprint& a, const Footprint& b) {
  return (a.centre_m - b.centre_m).norm() < a.radius_m + b.radius_m - kMinOverlapM;
}

bool IntervalsOverlap(double low_a, double high_a, double low_b, double high_b) {
  return std::min(high_a, high_b) - std::max(low_a, low_b) > kMinOverlapM;
}

double PartHalfHeight(const Part& part) {
  return 0.5 * (part.type == Part::Type::kBox ? part.size_m.z() : part.height_m);
}

/// The corners of a part's footprint in a frame at origin_m rotated by yaw_rad (a cylinder as
/// its square).
std::array<Eigen::Vector2d, 4> FootprintCornersInFrame(const Part& part,
                                                       const Eigen::Vector2d& origin_m,
                                                       double yaw_rad) {
  const Eigen::Vector2d centre = RotateByYaw(part.centre_m.head<2>() - origin_m, -yaw_rad);
  Eigen::Vector2d half;
  double relative_yaw = 0.0;
  if (part.type == Part::Type::kBox) {
    half = 0.5 * part.size_m.head<2>();
    relative_yaw = part.yaw_rad - yaw_rad;
  } else {
    half = Eigen::Vector2d::Constant(part.radius_m);
  }
  std::array<Eigen::Vector2d, 4> corners;
  const double signs[4][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d local(signs[i][0] * half.x(), signs[i][1] * half.y());
    corners[i] = centre + RotateByYaw(local, relative_yaw);
  }
  return corners;
}

/// Radius of the circle around the footprint's centre that contains it.
double BoundingRadius(const Footprint& footprint) {
  return footprint.is_circle ? footprint.radius_m : footprint.half_size_m.norm();
}

}  // namespace

double PartBottomZ(const Part& part) { return part.centre_m.z() - PartHalfHeight(part); }

double PartTopZ(const Part& part) { return part.centre_m.z() + PartHalfHeight(part); }

double PartSmallestDimension(const Part& part) {
  if (part.type == Part::Type::kBox) return part.size_m.minCoeff();
  return std::min(2.0 * part.radius_m, part.height_m);
}

Footprint PartFootprint(const Part& part) {
  Footprint footprint;
  footprint.centre_m = part.centre_m.head<2>();
  footprint.yaw_rad = part.yaw_rad;
  if (part.type == Part::Type::kCylinder) {
    footprint.is_circle = true;
    footprint.radius_m = part.radius_m;
  } else {
    footprint.half_size_m = 0.5 * part.size_m.head<2>();
  }
  return footprint;
}

ObjectBox ComputeObjectBox(const SceneObject& object) {
  ObjectBox box;
  if (object.parts.empty()) return box;
  // Corners relative to the first part's centre: extents then carry no rounding of the position.
  const double yaw_rad = object.parts.front().yaw_rad;
  const Eigen::Vector2d origin_m = object.parts.front().centre_m.head<2>();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d low(kInf, kInf), high(-kInf, -kInf);
  box.bottom_z_m = kInf;
  box.top_z_m = -kInf;
  for (const Part& part : object.parts) {
    for (const Eigen::Vector2d& corner : FootprintCornersInFrame(part, origin_m, yaw_rad)) {
      low = low.cwiseMin(corner);
      high = high.cwiseMax(corner);
    }
    box.bottom_z_m = std::min(box.bottom_z_m, PartBottomZ(part));
    box.top_z_m = std::max(box.top_z_m, PartTopZ(part));
  }
  box.footprint.yaw_rad = yaw_rad;
  box.footprint.centre_m = origin_m + RotateByYaw(0.5 * (low + high), yaw_rad);
  box.footprint.half_size_m = 0.5 * (high - low);
  return box;
}

bool FootprintsOverlap(const Footprint& a, const Footprint& b) {
  if ((a.centre_m - b.centre_m).norm() >= BoundingRadius(a) + BoundingRadius(b)) return false;
  if (a.is_circle && b.is_circle) return CirclesOverlap(a, b);
  if (a.is_circle) return RectangleCircleOverlap(b, a);
  if (b.is_circle) return RectangleCircleOverlap(a, b);
  return RectanglesOverlap(a, b);
}

bool PartsOverlap(const Part& a, const Eigen::Vector3d& offset_a_m, const Part& b) {
  const double dz = offset_a_m.z();
  if (!IntervalsOverlap(PartBottomZ(a) + dz, PartTopZ(a) + dz, PartBottomZ(b), PartTopZ(b))) {
    return false;
  }
  Footprint footprint_a = PartFootprint(a);
  footprint_a.centre_m += offset_a_m.head<2>();
  return FootprintsOverlap(footprint_a, PartFootprint(b));
}

bool ObjectsOverlap(const SceneObject& a, const Eigen::Vector3d& offset_a_m, const SceneObject& b) {
  for (const Part& part_a : a.parts) {
    for (const Part& part_b : b.parts) {
      if (PartsOverlap(part_a, offset_a_m, part_b)) return true;
    }
  }
  return false;
}

}  // namespace affmap::synth
