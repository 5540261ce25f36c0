// Hand-built scene pieces for the synth tests, in the base frame (x forward, y left, z up, m).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/scene.h"

namespace affmap::synth::testing {

/// A box part with its bottom at bottom_z.
inline Part BoxOnZ(double x, double y, double bottom_z, double sx, double sy, double sz,
                   double yaw = 0.0) {
  Part part;
  part.type = Part::Type::kBox;
  part.centre_m = Eigen::Vector3d(x, y, bottom_z + 0.5 * sz);
  part.size_m = Eigen::Vector3d(sx, sy, sz);
  part.yaw_rad = yaw;
  return part;
}

/// A vertical cylinder part with its bottom at bottom_z.
inline Part CylinderOnZ(double x, double y, double bottom_z, double radius, double height) {
  Part part;
  part.type = Part::Type::kCylinder;
  part.centre_m = Eigen::Vector3d(x, y, bottom_z + 0.5 * height);
  part.radius_m = radius;
  part.height_m = height;
  return part;
}

/// A scene object; floor and wall are static.
inline SceneObject Object(uint32_t id, const std::string& object_class, std::vector<Part> parts) {
  SceneObject object;
  object.id = id;
  object.object_class = object_class;
  object.is_static = object_class == "floor" || object_class == "wall";
  object.parts = std::move(parts);
  return object;
}

/// The floor slab, top at z = 0.
inline SceneObject Floor(uint32_t id = 1) {
  return Object(id, "floor", {BoxOnZ(2.5, 0.0, -0.1, 11.0, 16.0, 0.1)});
}

/// A table whose top (thickness 0.04) has its surface at surface_z, with 4 square 0.05 m legs.
inline SceneObject Table(uint32_t id, double x, double y, double length, double depth,
                         double surface_z = 0.74) {
  const double leg_height = surface_z - 0.04;
  std::vector<Part> parts = {BoxOnZ(x, y, leg_height, length, depth, 0.04)};
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      parts.push_back(BoxOnZ(x + sx * (0.5 * length - 0.05), y + sy * (0.5 * depth - 0.05), 0.0,
                             0.05, 0.05, leg_height));
    }
  }
  return Object(id, "table", parts);
}

/// A scene with the default PR2 profile.
inline Scene SceneOf(std::vector<SceneObject> objects) {
  Scene scene;
  scene.name = "hand_built";
  scene.objects = std::move(objects);
  return scene;
}

/// The labels of the object with this id after ComputeLabels.
inline LabelTruth LabelsOf(const Scene& scene, uint32_t id) { return scene.FindObject(id)->labels; }

}  // namespace affmap::synth::testing
