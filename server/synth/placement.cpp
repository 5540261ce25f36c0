#include "synth/placement.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace affmap::synth {
namespace {

constexpr double kFramingMarginPx = 4.0;
constexpr double kMinFramingDepthM = 0.5;
constexpr double kQuarterTurn = 0.5 * std::numbers::pi;

bool ProjectsInside(const Eigen::Vector3d& point_base, const Eigen::Isometry3d& T_sensor_base,
                    const Intrinsics& k) {
  const Eigen::Vector3d p = T_sensor_base * point_base;
  if (p.z() < kMinFramingDepthM) return false;
  const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
  return u >= kFramingMarginPx && u <= k.width - 1 - kFramingMarginPx && v >= kFramingMarginPx &&
         v <= k.height - 1 - kFramingMarginPx;
}

}  // namespace

std::vector<int> LayoutState::IndicesOf(const std::string& object_class) const {
  std::vector<int> indices;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].object_class == object_class) indices.push_back(static_cast<int>(i));
  }
  return indices;
}

bool IsFramedByAView(const SceneObject& object, const std::vector<Pose>& T_base_sensor_views,
                     const Intrinsics& intrinsics) {
  const ObjectBox box = ComputeObjectBox(object);
  const Eigen::Vector2d& c = box.footprint.centre_m;
  const Eigen::Vector3d top(c.x(), c.y(), box.top_z_m), bottom(c.x(), c.y(), box.bottom_z_m);
  for (const Pose& T_base_sensor : T_base_sensor_views) {
    const Eigen::Isometry3d T_sensor_base = T_base_sensor.ToIsometry().inverse();
    if (ProjectsInside(top, T_sensor_base, intrinsics) &&
        ProjectsInside(bottom, T_sensor_base, intrinsics)) {
      return true;
    }
  }
  return false;
}

bool CollidesWithAny(const SceneObject& candidate, const std::vector<SceneObject>& objects) {
  for (const SceneObject& object : objects) {
    if (ObjectsOverlap(candidate, Eigen::Vector3d::Zero(), object)) return true;
  }
  return false;
}

bool IsAcceptable(const SceneObject& candidate, const LayoutState& state) {
  const Eigen::Vector2d centre = ComputeObjectBox(candidate).footprint.centre_m;
  if (centre.x() < kMinFrontM || centre.x() > kMaxFrontM) return false;
  if (!state.room.Contains(centre, 0.0)) return false;
  if (!IsFramedByAView(candidate, state.T_base_sensor_views, state.intrinsics)) return false;
  return !CollidesWithAny(candidate, state.objects);
}

Eigen::Vector2d RandomFloorPoint(Random& random) {
  const double x = random.Uniform(kMinFrontM, kMaxFrontM);
  const double half_width = std::min(3.5, 0.3 + 1.1 * x);
  return {x, random.Uniform(-half_width, half_width)};
}

std::optional<PlanarPose> PoseAgainstWall(Random& random, const Room& room,
                                          const Eigen::Vector2d& half_size_m, double gap_m) {
  if (room.walls.empty()) return std::nullopt;
  const WallFace& wall = room.walls[random.UniformInt(0, static_cast<int>(room.walls.size()) - 1)];
  const int quarter_turns = random.UniformInt(0, 3);
  const double yaw_in_room = quarter_turns * kQuarterTurn;
  // Extents along the room axes after the turn.
  const Eigen::Vector2d extent =
      quarter_turns % 2 == 0 ? half_size_m : Eigen::Vector2d(half_size_m.y(), half_size_m.x());
  Eigen::Vector2d room_xy;
  if (wall.side == WallSide::kFront) {
    room_xy = {wall.distance_m - gap_m - extent.x(), random.Uniform(-2.5, 2.5)};
  } else {
    const double sign = wall.side == WallSide::kLeft ? 1.0 : -1.0;
    room_xy = {random.Uniform(kMinFrontM, kMaxFrontM),
               sign * (wall.distance_m - gap_m - extent.y())};
  }
  return PlanarPose{room.ToBase(room_xy), room.yaw_rad + yaw_in_room};
}

PlanarPose PoseBeside(Random& random, const Footprint& reference,
                      const Eigen::Vector2d& half_size_m, double gap_m) {
  const int axis = random.UniformInt(0, 1);
  const double sign = random.Chance(0.5) ? 1.0 : -1.0;
  const int other = 1 - axis;
  Eigen::Vector2d local = Eigen::Vector2d::Zero();
  local[axis] = sign * (reference.half_size_m[axis] + half_size_m[axis] + gap_m);
  const double slide = 0.8 * (reference.half_size_m[other] + half_size_m[other]);
  local[other] = random.Uniform(-slide, slide);
  return {reference.centre_m + Eigen::Rotation2Dd(reference.yaw_rad) * local, reference.yaw_rad};
}

Surface TopSurfaceOf(const SceneObject& object) {
  const Part& part = object.parts.front();
  return {PartFootprint(part), PartTopZ(part)};
}

std::optional<Eigen::Vector2d> RandomPointOn(Random& random, const Surface& surface,
                                             double radius_m) {
  const Eigen::Vector2d room = surface.footprint.half_size_m.array() - radius_m;
  if (room.minCoeff() <= 0.0) return std::nullopt;
  const Eigen::Vector2d local(random.Uniform(-room.x(), room.x()),
                              random.Uniform(-room.y(), room.y()));
  return surface.footprint.centre_m + Eigen::Rotation2Dd(surface.footprint.yaw_rad) * local;
}

bool Holds(const Surface& surface, const Eigen::Vector2d& xy_m, double radius_m) {
  const Eigen::Vector2d local =
      Eigen::Rotation2Dd(-surface.footprint.yaw_rad) * (xy_m - surface.footprint.centre_m);
  return (local.cwiseAbs().array() <= surface.footprint.half_size_m.array() - radius_m).all();
}

std::optional<int> PickOne(Random& random, const std::vector<int>& items) {
  if (items.empty()) return std::nullopt;
  return items[random.UniformInt(0, static_cast<int>(items.size()) - 1)];
}

}  // namespace affmap::synth
