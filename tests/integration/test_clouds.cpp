#include "test_clouds.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace affmap::itest {
namespace {

using Vec3 = std::array<double, 3>;

constexpr uint32_t kFloorRgb = 0x00808080;
constexpr uint32_t kWallRgb = 0x00D2C8A0;

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  uint32_t rgb = 0;
};

/// Ray-box (slab) intersection: the entry distance along d from o, or +inf.
double RayBox(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi) {
  double t_near = 0, t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < 1e-12) {
      if (o[axis] < lo[axis] || o[axis] > hi[axis]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = (lo[axis] - o[axis]) / d[axis], t1 = (hi[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far && t_near > 0 ? t_near : std::numeric_limits<double>::infinity();
}

/// The nearest surface along the base-frame ray from the sensor.
Hit CastRay(const BoxScene& scene, const Vec3& origin, const Vec3& dir) {
  Hit hit;
  if (dir[2] < 0) hit = {origin[2] / -dir[2], kFloorRgb};
  if (dir[0] > 0) {
    const double t = (scene.wall_x_m - origin[0]) / dir[0];
    if (t < hit.t) hit = {t, kWallRgb};
  }
  const double t_box = RayBox(origin, dir, scene.box_min_m, scene.box_max_m);
  if (t_box < hit.t) hit = {t_box, kBoxRgb};
  return hit;
}

float PackedRgb(uint32_t rgb) {
  float packed;
  std::memcpy(&packed, &rgb, sizeof packed);
  return packed;
}

std::string Header(const BoxScene& scene, const char* data) {
  std::ostringstream out;
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\n"
      << "SIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " << scene.width_px << "\nHEIGHT "
      << scene.height_px << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << scene.width_px * scene.height_px
      << "\nDATA " << data << "\n";
  return out.str();
}

}  // namespace

std::array<double, 4> OpticalToBaseQuaternion() { return {0.5, -0.5, 0.5, -0.5}; }

std::array<double, 3> Rotate(const std::array<double, 4>& q, const std::array<double, 3>& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double r[3][3] = {
      {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
      {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
      {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)},
  };
  return {r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
          r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
          r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2]};
}

std::string BoxScenePcd(const BoxScene& scene, PcdEncoding encoding) {
  const double cx = (scene.width_px - 1) / 2.0, cy = (scene.height_px - 1) / 2.0;
  const Vec3 origin = {0, 0, scene.sensor_height_m};
  std::vector<float> values;
  values.reserve(static_cast<size_t>(scene.width_px) * scene.height_px * 4);
  for (int v = 0; v < scene.height_px; ++v) {
    for (int u = 0; u < scene.width_px; ++u) {
      const Vec3 optical = {(u - cx) / scene.focal_px, (v - cy) / scene.focal_px, 1.0};
      const Vec3 base_dir = Rotate(OpticalToBaseQuaternion(), optical);
      const Hit hit = CastRay(scene, origin, base_dir);
      if (std::isfinite(hit.t) && hit.t < 20) {
        for (double c : optical) values.push_back(static_cast<float>(c * hit.t));
        values.push_back(PackedRgb(hit.rgb));
      } else {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        values.insert(values.end(), {nan, nan, nan, PackedRgb(0)});
      }
    }
  }
  if (encoding == PcdEncoding::kBinary) {
    std::string out = Header(scene, "binary");
    out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
    return out;
  }
  std::ostringstream out;
  out << Header(scene, "ascii");
  out.precision(9);
  for (size_t i = 0; i < values.size(); i += 4) {
    for (int k = 0; k < 3; ++k) {
      if (std::isnan(values[i + k])) {
        out << "nan ";
      } else {
        out << values[i + k] << ' ';
      }
    }
    out << values[i + 3] << '\n';
  }
  return out.str();
}

nlohmann::json BoxSceneMeta(const BoxScene& scene, const std::string& name) {
  const auto q = OpticalToBaseQuaternion();
  return {
      {"sensor_pose", {{"t", {0.0, 0.0, scene.sensor_height_m}}, {"q", {q[0], q[1], q[2], q[3]}}}},
      {"name", name},
      {"captured_at", "2026-12-12T01:02:03.456Z"}};
}

}  // namespace affmap::itest
