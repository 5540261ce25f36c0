// Scene folders: views with sensor poses, and (when labelled) the objects and their labels.
// The format is ../shared/spec/affordance-labels.md; the robot base frame is x forward, y left,
// z up, metres.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/labels.h"
#include "core/pose.h"
#include "core/status.h"

namespace affmap {

/// The constants the labelling rules depend on; the default is the PR2 of the paper.
struct RobotProfile {
  std::string name = "PR2";
  double block_clearance_m = 0.10;
  double lift_clearance_m = 0.10;
  double lift_max_footprint_m = 0.60;
  double lift_max_height_m = 0.80;
  double grip_max_width_m = 0.08;
  double reach_min_z_m = 0.10;
  double reach_max_z_m = 1.60;
  double support_tolerance_m = 0.02;
};

/// A solid part of an object, in the base frame: a yawed box or a vertical cylinder.
struct Part {
  enum class Type { kBox, kCylinder };
  Type type = Type::kBox;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  ///< centre of the volume
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();    ///< box extents along its own axes
  double yaw_rad = 0.0;                                ///< rotation about +z
  double radius_m = 0.0;                               ///< cylinder radius
  double height_m = 0.0;                               ///< cylinder height
};

/// A scene object with its ground-truth labels.
struct SceneObject {
  uint32_t id = 0;            ///< as in the PCD label field
  std::string object_class;   ///< floor, wall, table, chair, box, bottle, can, mug, book, ...
  bool is_static = false;     ///< floor and walls
  bool evaluate = true;       ///< false: segments owned by it are not scored
  std::vector<Part> parts;
  LabelTruth labels{};
};

/// One view of a scene: a PCD file and the transform from its optical frame to the base frame.
struct SceneView {
  std::string file;
  Pose T_base_sensor;
};

/// Pinhole intrinsics of the sensor.
struct Intrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;
};

/// A scene folder's scene.json.
struct Scene {
  std::string name;
  std::filesystem::path folder;  ///< where scene.json lives; view files are relative to it
  std::vector<SceneView> views;
  std::vector<SceneObject> objects;  ///< empty for unlabelled scenes
  RobotProfile profile;
  Intrinsics intrinsics;
  Pose T_world_base;  ///< the robot base in the map frame (identity when absent)

  /// The object with this id, or nullptr.
  const SceneObject* FindObject(uint32_t id) const;
};

/// Reads folder/scene.json. Views are required; objects are optional.
Result<Scene> LoadScene(const std::filesystem::path& folder);
/// Writes folder/scene.json (the folder must exist).
Status SaveScene(const Scene& scene, const std::filesystem::path& folder);
/// Expands each path: a scene folder (has scene.json) or a folder of scene folders, sorted by name.
Result<std::vector<std::filesystem::path>> FindSceneFolders(
    const std::vector<std::filesystem::path>& roots);

/// Reads a robot profile from JSON (the spec's key names, no _m suffix); missing keys keep defaults.
Result<RobotProfile> RobotProfileFromJson(const nlohmann::json& json);
/// Writes a robot profile with the spec's key names.
nlohmann::json RobotProfileToJson(const RobotProfile& profile);

}  // namespace affmap
