#include "frame_inputs.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>

namespace affmap::bench {
namespace {

/// ../shared/data as configured, unless the environment's AFFMAP_BENCH_DATA_DIR says otherwise.
std::filesystem::path DataDir() {
  const char* env = std::getenv("AFFMAP_BENCH_DATA_DIR");
  return env != nullptr && *env != '\0' ? env : AFFMAP_BENCH_DATA_DIR;
}

Result<std::vector<uint8_t>> ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status(ErrorCode::kNotFound, path.string() + " not found");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  if (in.bad()) return Status(ErrorCode::kIo, "cannot read " + path.string());
  return bytes;
}

Result<FrameInput> LoadOffice1() {
  FrameInput input;
  input.path = DataDir() / "real" / "office1.pcd";
  auto bytes = ReadBytes(input.path);
  if (!bytes.ok()) return bytes.status();
  input.bytes = std::move(bytes).value();
  input.T_base_sensor = HeadCameraPose();
  return input;
}

Result<FrameInput> LoadSynthetic() {
  const std::filesystem::path folder = DataDir() / "synthetic-office" / "scene_0001";
  auto scene = LoadScene(folder);
  if (!scene.ok()) {
    return Status(scene.status().code(), folder.string() + ": " + scene.status().message());
  }
  if (scene->views.empty() || scene->views.front().file != "view0.pcd") {
    return Status(ErrorCode::kInvalidValue, folder.string() + ": first view is not view0.pcd");
  }
  FrameInput input;
  input.path = folder / "view0.pcd";
  auto bytes = ReadBytes(input.path);
  if (!bytes.ok()) return bytes.status();
  input.bytes = std::move(bytes).value();
  input.T_base_sensor = scene->views.front().T_base_sensor;
  input.profile = scene->profile;
  return input;
}

}  // namespace

const char* InputName(InputId id) { return id == InputId::kOffice1 ? "office1" : "synthetic"; }

Pose HeadCameraPose() {
  // Optical axes (x right, y down, z forward) to base axes (x forward, y left, z up) is
  // Rz(-90) * Rx(-90); pitching down is then +30 degrees about base +y, which turns the optical
  // axis from +x towards -z: it becomes (cos 30, 0, -sin 30).
  // q (w x y z) = (0.353553, -0.612372, 0.612372, -0.353553).
  constexpr double kDeg = M_PI / 180.0;
  Pose pose;
  pose.t_m = Eigen::Vector3d(0.0, 0.0, 1.3);
  pose.q = Eigen::AngleAxisd(30.0 * kDeg, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(-90.0 * kDeg, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(-90.0 * kDeg, Eigen::Vector3d::UnitX());
  return pose;
}

const Result<FrameInput>& GetInput(InputId id) {
  static std::map<InputId, Result<FrameInput>> cache;
  auto it = cache.find(id);
  if (it == cache.end()) {
    it = cache.emplace(id, id == InputId::kOffice1 ? LoadOffice1() : LoadSynthetic()).first;
  }
  return it->second;
}

}  // namespace affmap::bench
