#include "synth/sensor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "synth/colours.h"
#include "synth/raycast.h"

namespace affmap::synth {
namespace {

constexpr double kMaxJitterPx = 1.5;  // jitter is clamped so part rectangles stay exact
constexpr int kRectMarginPx = 2;      // > kMaxJitterPx
constexpr double kNearPlaneM = 0.05;  // corners nearer than this: the part spans the image
constexpr double kAmbient = 0.3;      // shading = ambient + diffuse * max(0, n . light)
constexpr double kDiffuse = 0.7;
const Eigen::Vector3d kLightFromBase = Eigen::Vector3d(-0.4, 0.25, 1.0).normalized();

/// One scene part in the render order, with what rendering needs of it.
struct RenderPart {
  const SceneObject* object = nullptr;
  size_t part_index = 0;
  PreparedPart prepared;
  Rgb base_colour;
};

/// Pixel-space bounds of a part, inclusive.
struct PixelRect {
  int u_min = 0, u_max = -1, v_min = 0, v_max = -1;
};

/// The nearest hit per pixel: ray parameter (= optical z) and render-part index.
struct DepthBuffer {
  std::vector<double> depth_m;
  std::vector<int> part;
};

/// Per-pixel ray directions in the base frame; the optical z component of each is 1.
std::vector<Eigen::Vector3d> JitteredRaysBase(const Intrinsics& k, const Eigen::Matrix3d& R,
                                              const KinectModel& model, Random& random) {
  std::vector<Eigen::Vector3d> rays(static_cast<size_t>(k.width) * k.height);
  auto jitter = [&]() {
    return std::clamp(model.ray_jitter_px * random.Normal(), -kMaxJitterPx, kMaxJitterPx);
  };
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double du = jitter(), dv = jitter();
      const Eigen::Vector3d optical((u + du - k.cx) / k.fx, (v + dv - k.cy) / k.fy, 1.0);
      rays[static_cast<size_t>(v) * k.width + u] = R * optical;
    }
  }
  return rays;
}

std::vector<Eigen::Vector3d> BoundingCornersBase(const Part& part) {
  Eigen::Vector3d half;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (part.type == Part::Type::kBox) {
    half = 0.5 * part.size_m;
    R = Eigen::AngleAxisd(part.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    half = Eigen::Vector3d(part.radius_m, part.radius_m, 0.5 * part.height_m);
  }
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    corners.push_back(part.centre_m + R * sign.cwiseProduct(half));
  }
  return corners;
}

PixelRect PartPixelRect(const Part& part, const Eigen::Isometry3d& T_sensor_base,
                        const Intrinsics& k) {
  const PixelRect full{0, k.width - 1, 0, k.height - 1};
  double u_low = std::numeric_limits<double>::infinity(), u_high = -u_low;
  double v_low = u_low, v_high = -u_low;
  for (const Eigen::Vector3d& corner_base : BoundingCornersBase(part)) {
    const Eigen::Vector3d p = T_sensor_base * corner_base;
    if (p.z() < kNearPlaneM) return full;
    const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
    u_low = std::min(u_low, u), u_high = std::max(u_high, u);
    v_low = std::min(v_low, v), v_high = std::max(v_high, v);
  }
  PixelRect rect;
  rect.u_min = std::max(0, static_cast<int>(std::floor(u_low)) - kRectMarginPx);
  rect.u_max = std::min(k.width - 1, static_cast<int>(std::ceil(u_high)) + kRectMarginPx);
  rect.v_min = std::max(0, static_cast<int>(std::floor(v_low)) - kRectMarginPx);
  rect.v_max = std::min(k.height - 1, static_cast<int>(std::ceil(v_high)) + kRectMarginPx);
  return rect;
}

/// Casts the rays of the part's pixel rectangle, keeping hits nearer than the buffer's.
void CastPart(const RenderPart& part, int part_number, const PixelRect& rect, int width,
              const std::vector<Eigen::Vector3d>& rays_base, DepthBuffer& buffer) {
  for (int v = rect.v_min; v <= rect.v_max; ++v) {
    for (int u = rect.u_min; u <= rect.u_max; ++u) {
      const size_t pixel = static_cast<size_t>(v) * width + u;
      const double t = IntersectDistance(part.prepared, rays_base[pixel]);
      if (t > 0.0 && t < buffer.depth_m[pixel]) {
        buffer.depth_m[pixel] = t;
        buffer.part[pixel] = part_number;
      }
    }
  }
}

std::vector<RenderPart> PrepareParts(const std::vector<SceneObject>& objects,
                                     const Eigen::Vector3d& origin_base_m, uint64_t colour_seed) {
  std::vector<RenderPart> parts;
  for (const SceneObject& object : objects) {
    for (size_t i = 0; i < object.parts.size(); ++i) {
      parts.push_back({&object, i, PreparePart(object.parts[i], origin_base_m),
                       PartBaseColour(object, i, colour_seed)});
    }
  }
  return parts;
}

uint32_t ShadedColour(const RenderPart& part, const Eigen::Vector3d& ray_base) {
  const Rgb& base = part.base_colour;
  if (IsPlainClass(*part.object)) return PackShaded(base, 1.0);
  RayHit hit;
  if (!IntersectWithNormal(part.prepared, ray_base, &hit)) return PackShaded(base, kAmbient);
  return PackShaded(base, kAmbient + kDiffuse * std::max(0.0, hit.normal_base.dot(kLightFromBase)));
}

/// Pixels whose measured depth jumps against a 4-neighbour (or a neighbour without depth).
std::vector<bool> DepthEdgeMask(const std::vector<double>& depth_m, int width, int height) {
  std::vector<bool> edge(depth_m.size(), false);
  auto jumps = [&](size_t a, size_t b) {
    if (std::isnan(depth_m[b])) return true;
    const double z = std::min(depth_m[a], depth_m[b]);
    return std::abs(depth_m[a] - depth_m[b]) > 0.03 + 0.02 * z * z;
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const size_t i = static_cast<size_t>(v) * width + u;
      if (std::isnan(depth_m[i])) continue;
      edge[i] = (u > 0 && jumps(i, i - 1)) || (u + 1 < width && jumps(i, i + 1)) ||
                (v > 0 && jumps(i, i - width)) || (v + 1 < height && jumps(i, i + width));
    }
  }
  return edge;
}

void DropEdgePixels(std::vector<double>& depth_m, int width, int height, double fraction,
                    Random& random) {
  const std::vector<bool> edge = DepthEdgeMask(depth_m, width, height);
  const auto edge_count = std::count(edge.begin(), edge.end(), true);
  if (edge_count == 0) return;
  const double p = std::min(1.0, fraction * depth_m.size() / static_cast<double>(edge_count));
  for (size_t i = 0; i < depth_m.size(); ++i) {
    if (edge[i] && random.Chance(p)) depth_m[i] = std::numeric_limits<double>::quiet_NaN();
  }
}

Cloud AssembleCloud(const Intrinsics& k, const std::vector<double>& measured_m,
                    const std::vector<uint32_t>& rgb, const std::vector<uint32_t>& label) {
  Cloud cloud;
  cloud.width = k.width;
  cloud.height = k.height;
  cloud.points.resize(measured_m.size());
  cloud.rgb = rgb;
  cloud.label = label;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const size_t i = static_cast<size_t>(v) * k.width + u;
      const double z = measured_m[i];
      if (std::isnan(z)) {
        cloud.points[i] = Eigen::Vector3f(nan, nan, nan);
        cloud.label[i] = 0;
        continue;
      }
      cloud.points[i] =
          Eigen::Vector3f(static_cast<float>((u - k.cx) * z / k.fx),
                          static_cast<float>((v - k.cy) * z / k.fy), static_cast<float>(z));
    }
  }
  return cloud;
}

}  // namespace

double AxialNoiseSigmaM(double depth_m) {
  const double offset = depth_m - 0.4;
  return 0.0012 + 0.0019 * offset * offset;
}

double SimulateKinectDepthM(double true_depth_m, const KinectModel& model, Random& random) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double noisy_m = true_depth_m + AxialNoiseSigmaM(true_depth_m) * random.Normal();
  if (noisy_m <= 0.0) return nan;
  const double focal_baseline = model.disparity_focal_px * model.baseline_m;
  const double disparity_px = focal_baseline / noisy_m;
  const double quantised_px =
      std::round(disparity_px / model.disparity_step_px) * model.disparity_step_px;
  if (quantised_px <= 0.0) return nan;
  const double depth_m = std::round(focal_baseline / quantised_px * 1000.0) / 1000.0;
  if (depth_m < model.min_depth_m || depth_m > model.max_depth_m) return nan;
  return depth_m;
}

Cloud RenderView(const std::vector<SceneObject>& objects, const Pose& T_base_sensor,
                 const Intrinsics& intrinsics, uint64_t colour_seed, uint64_t noise_seed,
                 const KinectModel& model) {
  Random random(noise_seed);
  const Eigen::Isometry3d T_base_sensor_iso = T_base_sensor.ToIsometry();
  const Eigen::Isometry3d T_sensor_base = T_base_sensor_iso.inverse();
  const auto rays_base = JitteredRaysBase(intrinsics, T_base_sensor_iso.linear(), model, random);
  const std::vector<RenderPart> parts = PrepareParts(objects, T_base_sensor.t_m, colour_seed);

  const size_t pixels = rays_base.size();
  DepthBuffer buffer{std::vector<double>(pixels, std::numeric_limits<double>::infinity()),
                     std::vector<int>(pixels, -1)};
  for (size_t p = 0; p < parts.size(); ++p) {
    const Part& part = parts[p].object->parts[parts[p].part_index];
    CastPart(parts[p], static_cast<int>(p), PartPixelRect(part, T_sensor_base, intrinsics),
             intrinsics.width, rays_base, buffer);
  }

  std::vector<double> measured_m(pixels, std::numeric_limits<double>::quiet_NaN());
  std::vector<uint32_t> rgb(pixels, 0), label(pixels, 0);
  for (size_t i = 0; i < pixels; ++i) {
    if (buffer.part[i] < 0) continue;
    const RenderPart& part = parts[buffer.part[i]];
    measured_m[i] = SimulateKinectDepthM(buffer.depth_m[i], model, random);
    rgb[i] = ShadedColour(part, rays_base[i]);
    label[i] = part.object->id;
  }
  DropEdgePixels(measured_m, intrinsics.width, intrinsics.height, model.edge_dropout_fraction,
                 random);
  return AssembleCloud(intrinsics, measured_m, rgb, label);
}

}  // namespace affmap::synth
