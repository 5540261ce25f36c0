// Small organised PCD clouds made by the tests: a floor, a wall and a box in front of a level
// sensor, ray cast exactly (no noise), in the sensor's optical frame (x right, y down, z
// forward), with the sensor pose that maps the optical frame to the robot base frame.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>

namespace affmap::itest {

/// A box on the floor in front of a level sensor, and a wall behind it (base frame: x forward,
/// y left, z up, metres; the floor is z = 0). Surfaces lie on voxel centres of a 0.05 m grid.
struct BoxScene {
  int width_px = 160;
  int height_px = 120;
  double focal_px = 130;           ///< fx = fy; the principal point is the image centre
  double sensor_height_m = 0.775;  ///< the sensor stands at (0, 0, sensor_height_m)
  std::array<double, 3> box_min_m = {1.225, -0.3, 0.0};
  std::array<double, 3> box_max_m = {1.625, 0.3, 0.5};
  double wall_x_m = 3.025;  ///< a wall across the view at this x
};

/// How the points are written.
enum class PcdEncoding { kAscii, kBinary };

/// The scene as an organised PCD (fields x y z rgb, rgb float-packed), NaN where no surface.
std::string BoxScenePcd(const BoxScene& scene, PcdEncoding encoding);
/// The upload meta of the scene: sensor_pose {t: [0, 0, h], q: optical -> base}, name.
nlohmann::json BoxSceneMeta(const BoxScene& scene, const std::string& name);
/// The quaternion [w, x, y, z] that maps optical z to base x, optical x to base -y and optical
/// y to base -z.
std::array<double, 4> OpticalToBaseQuaternion();
/// v rotated by the unit quaternion q = [w, x, y, z].
std::array<double, 3> Rotate(const std::array<double, 4>& q, const std::array<double, 3>& v);
/// The colour of the box's points, 0x00RRGGBB.
constexpr uint32_t kBoxRgb = 0x00C83232;

}  // namespace affmap::itest
