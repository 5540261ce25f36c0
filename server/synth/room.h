// The room of an office scene: a floor slab whose top is z = 0 and 1-3 walls, in a frame
// turned by the room yaw from the robot base frame (x forward, y left, z up, metres).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/scene.h"
#include "synth/random.h"

namespace affmap::synth {

/// Which side of the robot a wall closes.
enum class WallSide { kFront, kLeft, kRight };

/// A wall's inner face, in the room frame.
struct WallFace {
  WallSide side = WallSide::kFront;
  double distance_m = 3.0;  ///< from the robot to the inner face, 2-4.5 m
};

/// The room: its yaw, its walls and the static objects that make it.
struct Room {
  double yaw_rad = 0.0;  ///< room frame relative to the base frame, up to +-15 deg
  std::vector<WallFace> walls;
  std::vector<SceneObject> static_objects;  ///< floor first, then the walls (ids 0)

  /// A base-frame point in the room frame.
  Eigen::Vector2d ToRoom(const Eigen::Vector2d& point_base_m) const;
  /// A room-frame point in the base frame.
  Eigen::Vector2d ToBase(const Eigen::Vector2d& point_room_m) const;
  /// True when a base-frame point lies on the robot's side of every wall, margin_m inside.
  bool Contains(const Eigen::Vector2d& point_base_m, double margin_m) const;
};

/// Draws the room yaw, 1-3 walls 2-4.5 m away (thin tall boxes) and the floor slab.
Room MakeRoom(Random& random);

}  // namespace affmap::synth
