// Rejection-sampling helpers of the layout: where an object may go and whether it fits.
// Everything is in the robot base frame (x forward, y left, z up, metres).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scene.h"
#include "synth/geometry.h"
#include "synth/random.h"
#include "synth/room.h"

namespace affmap::synth {

/// The layout being built: the room, the views that must frame each object, and the objects so
/// far (the room's static objects first).
struct LayoutState {
  Room room;
  std::vector<Pose> T_base_sensor_views;
  Intrinsics intrinsics;
  std::vector<SceneObject> objects;

  /// Indices of the objects of one class, in order of placement.
  std::vector<int> IndicesOf(const std::string& object_class) const;
};

/// A planar pose for an object's origin: position and yaw.
struct PlanarPose {
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
};

/// The top face of a box part, where things can stand.
struct Surface {
  Footprint footprint;  ///< a rectangle
  double top_z_m = 0.0;
};

/// Nearest and farthest distance in front of the robot (base x) of an object's box centre.
inline constexpr double kMinFrontM = 0.8;
inline constexpr double kMaxFrontM = 4.0;

/// True when the candidate may join the layout: its box centre is 0.8-4 m in front, inside the
/// room, framed by a view, and it overlaps no object already placed.
bool IsAcceptable(const SceneObject& candidate, const LayoutState& state);
/// True when the top and bottom centres of the object's box project inside the image of one view
/// (at least the sensor's minimum depth away).
bool IsFramedByAView(const SceneObject& object, const std::vector<Pose>& T_base_sensor_views,
                     const Intrinsics& intrinsics);
/// True when the candidate shares a positive volume with any object.
bool CollidesWithAny(const SceneObject& candidate, const std::vector<SceneObject>& objects);

/// A point on the floor roughly within the head's field of regard, 0.8-4 m ahead.
Eigen::Vector2d RandomFloorPoint(Random& random);
/// A pose that puts a box of the given half extents (own axes) against a random wall of the
/// room, turned to the wall, with the gap between them; nothing when the room has no wall.
std::optional<PlanarPose> PoseAgainstWall(Random& random, const Room& room,
                                          const Eigen::Vector2d& half_size_m, double gap_m);
/// A pose beside one side of a reference footprint (a rectangle), sharing its yaw, with a gap.
PlanarPose PoseBeside(Random& random, const Footprint& reference,
                      const Eigen::Vector2d& half_size_m, double gap_m);
/// The top face of part 0 of an object (table top, chair seat, box, book).
Surface TopSurfaceOf(const SceneObject& object);
/// A point of the surface whose disc of the given radius lies on it; nothing when it does not fit.
std::optional<Eigen::Vector2d> RandomPointOn(Random& random, const Surface& surface,
                                             double radius_m);
/// True when a disc of the given radius about xy lies on the surface.
bool Holds(const Surface& surface, const Eigen::Vector2d& xy_m, double radius_m);
/// Picks one element at random; nothing from an empty list.
std::optional<int> PickOne(Random& random, const std::vector<int>& items);

}  // namespace affmap::synth
