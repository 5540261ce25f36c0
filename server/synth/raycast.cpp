#include "synth/raycast.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace affmap::synth {
namespace {

constexpr double kMinDistance = 1e-9;
constexpr double kMiss = -1.0;

Eigen::Vector3d ToPartFrame(const PreparedPart& part, const Eigen::Vector3d& v) {
  return {part.cos_yaw * v.x() + part.sin_yaw * v.y(), -part.sin_yaw * v.x() + part.cos_yaw * v.y(),
          v.z()};
}

Eigen::Vector3d ToBaseFrame(const PreparedPart& part, const Eigen::Vector3d& v) {
  return {part.cos_yaw * v.x() - part.sin_yaw * v.y(), part.sin_yaw * v.x() + part.cos_yaw * v.y(),
          v.z()};
}

/// Slab test in the box frame; entry_axis receives the axis of the entry face.
double IntersectBox(const PreparedPart& part, const Eigen::Vector3d& direction, int* entry_axis) {
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const double o = part.origin_part_m[axis], d = direction[axis], h = part.half_size_m[axis];
    if (std::abs(d) < 1e-15) {
      if (std::abs(o) > h) return kMiss;
      continue;
    }
    double t0 = (-h - o) / d, t1 = (h - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      *entry_axis = axis;
    }
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return kMiss;
  }
  return t_near > kMinDistance ? t_near : kMiss;
}

/// Side and cap test in the cylinder frame; on_side tells which surface was entered.
double IntersectCylinder(const PreparedPart& part, const Eigen::Vector3d& direction,
                         bool* on_side) {
  const Eigen::Vector3d& o = part.origin_part_m;
  const double r = part.radius_m, h = part.half_height_m;
  if (std::abs(o.z()) > h && std::abs(direction.z()) > 1e-15) {
    const double cap_z = o.z() > 0 ? h : -h;
    const double t = (cap_z - o.z()) / direction.z();
    const double x = o.x() + t * direction.x(), y = o.y() + t * direction.y();
    if (t > kMinDistance && x * x + y * y <= r * r) {
      *on_side = false;
      return t;
    }
  }
  const double a = direction.x() * direction.x() + direction.y() * direction.y();
  const double b = 2.0 * (o.x() * direction.x() + o.y() * direction.y());
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  const double discriminant = b * b - 4.0 * a * c;
  if (a < 1e-18 || discriminant < 0.0 || c <= 0.0) return kMiss;
  const double t = (-b - std::sqrt(discriminant)) / (2.0 * a);
  if (t <= kMinDistance || std::abs(o.z() + t * direction.z()) > h) return kMiss;
  *on_side = true;
  return t;
}

}  // namespace

PreparedPart PreparePart(const Part& part, const Eigen::Vector3d& origin_base_m) {
  PreparedPart prepared;
  prepared.type = part.type;
  prepared.cos_yaw = std::cos(part.yaw_rad);
  prepared.sin_yaw = std::sin(part.yaw_rad);
  if (part.type == Part::Type::kCylinder) {
    prepared.cos_yaw = 1.0;  // vertical cylinders: the yaw has no effect
    prepared.sin_yaw = 0.0;
    prepared.radius_m = part.radius_m;
    prepared.half_height_m = 0.5 * part.height_m;
  } else {
    prepared.half_size_m = 0.5 * part.size_m;
  }
  prepared.origin_part_m = ToPartFrame(prepared, origin_base_m - part.centre_m);
  return prepared;
}

double IntersectDistance(const PreparedPart& part, const Eigen::Vector3d& direction_base) {
  const Eigen::Vector3d direction = ToPartFrame(part, direction_base);
  if (part.type == Part::Type::kBox) {
    int axis = 0;
    return IntersectBox(part, direction, &axis);
  }
  bool on_side = false;
  return IntersectCylinder(part, direction, &on_side);
}

bool IntersectWithNormal(const PreparedPart& part, const Eigen::Vector3d& direction_base,
                         RayHit* hit) {
  const Eigen::Vector3d direction = ToPartFrame(part, direction_base);
  Eigen::Vector3d normal_part = Eigen::Vector3d::Zero();
  double t = kMiss;
  if (part.type == Part::Type::kBox) {
    int axis = 0;
    t = IntersectBox(part, direction, &axis);
    normal_part[axis] = direction[axis] > 0 ? -1.0 : 1.0;
  } else {
    bool on_side = false;
    t = IntersectCylinder(part, direction, &on_side);
    const Eigen::Vector3d point = part.origin_part_m + t * direction;
    normal_part = on_side ? Eigen::Vector3d(point.x(), point.y(), 0.0).normalized()
                          : Eigen::Vector3d(0.0, 0.0, point.z() > 0 ? 1.0 : -1.0);
  }
  if (t <= 0.0) return false;
  hit->t = t;
  hit->normal_base = ToBaseFrame(part, normal_part);
  return true;
}

}  // namespace affmap::synth
