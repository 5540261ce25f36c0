#include "synth/room.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numbers>

#include "synth/furniture.h"

namespace affmap::synth {
namespace {

constexpr double kMaxRoomYawRad = 15.0 * std::numbers::pi / 180.0;
constexpr double kOpenExtentM = 7.0;   // how far a wall runs where no other wall closes it
constexpr double kBehindRobotM = 2.0;  // side walls start this far behind the robot

const WallFace* FindWall(const std::vector<WallFace>& walls, WallSide side) {
  for (const WallFace& wall : walls) {
    if (wall.side == side) return &wall;
  }
  return nullptr;
}

std::vector<WallFace> DrawWalls(Random& random) {
  std::vector<WallSide> sides = {WallSide::kFront, WallSide::kLeft, WallSide::kRight};
  const int count = random.UniformInt(1, 3);
  for (int i = 0; i < 2; ++i) std::swap(sides[i], sides[random.UniformInt(i, 2)]);
  std::vector<WallFace> walls;
  for (int i = 0; i < count; ++i) {
    walls.push_back({sides[i], RoundTo(random.Uniform(2.0, 4.5), 0.001)});
  }
  return walls;
}

/// The box of one wall in the room frame: centre and size (x, y, z).
std::pair<Eigen::Vector3d, Eigen::Vector3d> WallBoxInRoom(const std::vector<WallFace>& walls,
                                                          const WallFace& wall, double thickness,
                                                          double height) {
  const WallFace* front = FindWall(walls, WallSide::kFront);
  const WallFace* left = FindWall(walls, WallSide::kLeft);
  const WallFace* right = FindWall(walls, WallSide::kRight);
  if (wall.side == WallSide::kFront) {
    const double y_high = left ? left->distance_m + thickness : kOpenExtentM;
    const double y_low = right ? -right->distance_m - thickness : -kOpenExtentM;
    return {{wall.distance_m + 0.5 * thickness, 0.5 * (y_high + y_low), 0.5 * height},
            {thickness, y_high - y_low, height}};
  }
  const double x_high = front ? front->distance_m : kOpenExtentM;
  const double sign = wall.side == WallSide::kLeft ? 1.0 : -1.0;
  return {
      {0.5 * (x_high - kBehindRobotM), sign * (wall.distance_m + 0.5 * thickness), 0.5 * height},
      {x_high + kBehindRobotM, thickness, height}};
}

SceneObject StaticBox(const std::string& object_class, const Room& room,
                      const Eigen::Vector3d& centre_room, const Eigen::Vector3d& size) {
  SceneObject object;
  object.object_class = object_class;
  Part part;
  part.type = Part::Type::kBox;
  const Eigen::Vector2d centre_base = room.ToBase(centre_room.head<2>());
  part.centre_m = Eigen::Vector3d(RoundTo(centre_base.x(), 1e-4), RoundTo(centre_base.y(), 1e-4),
                                  RoundTo(centre_room.z(), 1e-4));
  part.size_m = size.unaryExpr([](double v) { return RoundTo(v, 0.001); });
  part.yaw_rad = RoundTo(room.yaw_rad, 1e-4);
  object.parts.push_back(part);
  object.is_static = true;
  return object;
}

}  // namespace

Eigen::Vector2d Room::ToRoom(const Eigen::Vector2d& point_base_m) const {
  return Eigen::Rotation2Dd(-yaw_rad) * point_base_m;
}

Eigen::Vector2d Room::ToBase(const Eigen::Vector2d& point_room_m) const {
  return Eigen::Rotation2Dd(yaw_rad) * point_room_m;
}

bool Room::Contains(const Eigen::Vector2d& point_base_m, double margin_m) const {
  const Eigen::Vector2d p = ToRoom(point_base_m);
  for (const WallFace& wall : walls) {
    const double inside = wall.side == WallSide::kFront  ? wall.distance_m - p.x()
                          : wall.side == WallSide::kLeft ? wall.distance_m - p.y()
                                                         : wall.distance_m + p.y();
    if (inside < margin_m) return false;
  }
  return true;
}

Room MakeRoom(Random& random) {
  Room room;
  room.yaw_rad = RoundTo(random.Uniform(-kMaxRoomYawRad, kMaxRoomYawRad), 1e-4);
  room.walls = DrawWalls(random);
  room.static_objects.push_back(StaticBox("floor", room, {2.5, 0.0, -0.05}, {11.0, 16.0, 0.1}));
  const double thickness = random.Uniform(0.1, 0.2), height = random.Uniform(2.4, 2.8);
  for (const WallFace& wall : room.walls) {
    const auto [centre, size] =
        WallBoxInRoom(room.walls, wall, RoundTo(thickness, 0.001), RoundTo(height, 0.001));
    room.static_objects.push_back(StaticBox("wall", room, centre, size));
  }
  return room;
}

}  // namespace affmap::synth
