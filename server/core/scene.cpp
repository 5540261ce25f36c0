#include "core/scene.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

namespace affmap {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct ProfileField {
  const char* key;
  double RobotProfile::*member;
};

constexpr ProfileField kProfileFields[] = {
    {"block_clearance", &RobotProfile::block_clearance_m},
    {"lift_clearance", &RobotProfile::lift_clearance_m},
    {"lift_max_footprint", &RobotProfile::lift_max_footprint_m},
    {"lift_max_height", &RobotProfile::lift_max_height_m},
    {"grip_max_width", &RobotProfile::grip_max_width_m},
    {"reach_min_z", &RobotProfile::reach_min_z_m},
    {"reach_max_z", &RobotProfile::reach_max_z_m},
    {"support_tolerance", &RobotProfile::support_tolerance_m},
};

Eigen::Vector3d Vector3FromJson(const json& array) {
  return {array.at(0).get<double>(), array.at(1).get<double>(), array.at(2).get<double>()};
}

json Vector3ToJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Part PartFromJson(const json& j) {
  Part part;
  part.centre_m = Vector3FromJson(j.at("centre"));
  part.yaw_rad = j.value("yaw", 0.0);
  if (j.at("type").get<std::string>() == "cylinder") {
    part.type = Part::Type::kCylinder;
    part.radius_m = j.at("radius").get<double>();
    part.height_m = j.at("height").get<double>();
  } else {
    part.size_m = Vector3FromJson(j.at("size"));
  }
  return part;
}

json PartToJson(const Part& part) {
  if (part.type == Part::Type::kCylinder) {
    return {{"type", "cylinder"}, {"centre", Vector3ToJson(part.centre_m)},
            {"radius", part.radius_m}, {"height", part.height_m}, {"yaw", part.yaw_rad}};
  }
  return {{"type", "box"}, {"centre", Vector3ToJson(part.centre_m)},
          {"size", Vector3ToJson(part.size_m)}, {"yaw", part.yaw_rad}};
}

SceneObject ObjectFromJson(const json& j) {
  SceneObject object;
  object.id = j.at("id").get<uint32_t>();
  object.object_class = j.value("class", std::string("unknown"));
  object.is_static = j.value("static", false);
  object.evaluate = j.value("evaluate", true);
  for (const auto& part : j.value("parts", json::array())) object.parts.push_back(PartFromJson(part));
  const json labels = j.value("labels", json::object());
  for (int i = 0; i < kNumLabels; ++i) {
    object.labels[i] = labels.value(std::string(kLabelNames[i]), false);
  }
  return object;
}

json ObjectToJson(const SceneObject& object) {
  json labels = json::object();
  for (int i = 0; i < kNumLabels; ++i) labels[std::string(kLabelNames[i])] = object.labels[i];
  json parts = json::array();
  for (const auto& part : object.parts) parts.push_back(PartToJson(part));
  json out = {{"id", object.id}, {"class", object.object_class}, {"static", object.is_static},
              {"parts", parts}, {"labels", labels}};
  if (!object.evaluate) out["evaluate"] = false;
  return out;
}

Result<Scene> SceneFromJson(const json& j, const fs::path& folder) {
  Scene scene;
  scene.folder = folder;
  scene.name = j.value("scene", j.value("name", folder.filename().string()));
  if (!j.contains("views") || !j.at("views").is_array() || j.at("views").empty()) {
    return Status(ErrorCode::kInvalidArgument, "scene.json has no views");
  }
  for (const auto& view_json : j.at("views")) {
    SceneView view;
    view.file = view_json.at("file").get<std::string>();
    auto pose = PoseFromJson(view_json.at("sensor_pose"));
    if (!pose.ok()) return Status(pose.status().code(), view.file + ": " + pose.status().message());
    view.T_base_sensor = *pose;
    scene.views.push_back(view);
  }
  if (j.contains("robot_base_pose")) {
    auto pose = PoseFromJson(j.at("robot_base_pose"));
    if (!pose.ok()) return pose.status();
    scene.T_world_base = *pose;
  }
  if (j.contains("robot_profile")) {
    auto profile = RobotProfileFromJson(j.at("robot_profile"));
    if (!profile.ok()) return profile.status();
    scene.profile = *profile;
  }
  if (j.contains("sensor")) {
    const json& s = j.at("sensor");
    scene.intrinsics.width = s.value("width", 640);
    scene.intrinsics.height = s.value("height", 480);
    scene.intrinsics.fx = s.value("fx", 525.0);
    scene.intrinsics.fy = s.value("fy", 525.0);
    scene.intrinsics.cx = s.value("cx", 319.5);
    scene.intrinsics.cy = s.value("cy", 239.5);
  }
  for (const auto& object : j.value("objects", json::array())) {
    scene.objects.push_back(ObjectFromJson(object));
  }
  return scene;
}

}  // namespace

const SceneObject* Scene::FindObject(uint32_t id) const {
  for (const auto& object : objects) {
    if (object.id == id) return &object;
  }
  return nullptr;
}

Result<RobotProfile> RobotProfileFromJson(const json& j) {
  if (!j.is_object()) return Status(ErrorCode::kInvalidArgument, "robot_profile must be an object");
  RobotProfile profile;
  profile.name = j.value("name", profile.name);
  for (const auto& field : kProfileFields) {
    if (!j.contains(field.key)) continue;
    const json& value = j.at(field.key);
    if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0) {
      return Status(ErrorCode::kInvalidValue,
                    std::string("robot_profile.") + field.key + " must be a non-negative number");
    }
    profile.*field.member = value.get<double>();
  }
  return profile;
}

json RobotProfileToJson(const RobotProfile& profile) {
  json out = {{"name", profile.name}};
  for (const auto& field : kProfileFields) out[field.key] = profile.*field.member;
  return out;
}

Result<Scene> LoadScene(const fs::path& folder) {
  const fs::path file = folder / "scene.json";
  std::ifstream in(file);
  if (!in) return Status(ErrorCode::kNotFound, "cannot open " + file.string());
  try {
    json j = json::parse(in);
    return SceneFromJson(j, folder);
  } catch (const std::exception& error) {
    return Status(ErrorCode::kInvalidArgument, file.string() + ": " + error.what());
  }
}

Status SaveScene(const Scene& scene, const fs::path& folder) {
  json views = json::array();
  for (const auto& view : scene.views) {
    views.push_back({{"file", view.file}, {"sensor_pose", PoseToJson(view.T_base_sensor)}});
  }
  json objects = json::array();
  for (const auto& object : scene.objects) objects.push_back(ObjectToJson(object));
  const Intrinsics& k = scene.intrinsics;
  json out = {
      {"scene", scene.name},
      {"frame", "robot base: x forward, y left, z up, metres; yaw about +z, radians; "
                "cylinders are vertical, centre at mid-height"},
      {"robot_base_pose", PoseToJson(scene.T_world_base)},
      {"sensor", {{"model", "kinect_v1"}, {"width", k.width}, {"height", k.height},
                  {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}}},
      {"views", views},
      {"robot_profile", RobotProfileToJson(scene.profile)},
      {"objects", objects}};
  std::ofstream file(folder / "scene.json");
  if (!file) return Status(ErrorCode::kIo, "cannot write " + (folder / "scene.json").string());
  file << out.dump(1) << "\n";
  return file ? Status::Ok() : Status(ErrorCode::kIo, "write failed: " + folder.string());
}

Result<std::vector<fs::path>> FindSceneFolders(const std::vector<fs::path>& roots) {
  std::vector<fs::path> folders;
  for (const auto& root : roots) {
    if (fs::exists(root / "scene.json")) {
      folders.push_back(root);
      continue;
    }
    if (!fs::is_directory(root)) {
      return Status(ErrorCode::kNotFound, root.string() + " is neither a scene folder nor a folder of scenes");
    }
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(root)) {
      if (entry.is_directory() && fs::exists(entry.path() / "scene.json")) found.push_back(entry.path());
    }
    if (found.empty()) return Status(ErrorCode::kNotFound, "no scene folders in " + root.string());
    std::sort(found.begin(), found.end());
    folders.insert(folders.end(), found.begin(), found.end());
  }
  return folders;
}

}  // namespace affmap
