// Cloud: a decoded point cloud, organised (an image grid) or unorganised.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace affmap {

/// A point cloud as read from a sensor file, in the sensor's optical frame unless noted.
/// Organised clouds keep every pixel, with NaN coordinates where there was no return.
struct Cloud {
  uint32_t width = 0;   ///< points per row (all points when unorganised)
  uint32_t height = 1;  ///< rows; 1 when unorganised
  std::vector<Eigen::Vector3f> points;   ///< x y z in metres, one per point, row-major
  std::vector<uint32_t> rgb;             ///< 0x00RRGGBB per point; empty when the file has none
  std::vector<uint32_t> label;           ///< object id per point (0 = none); empty when absent
  std::vector<Eigen::Vector3f> normals;  ///< unit normals per point; empty when absent

  /// True for an image-like grid (height > 1), whose neighbours are pixel neighbours.
  bool organised() const { return height > 1; }
  /// Number of points, valid or not.
  size_t size() const { return points.size(); }
  bool has_rgb() const { return !rgb.empty(); }
  bool has_label() const { return !label.empty(); }
  bool has_normals() const { return !normals.empty(); }
};

/// True when all three coordinates are finite.
inline bool IsFinitePoint(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

/// Number of points of the cloud with finite coordinates.
size_t CountFinitePoints(const Cloud& cloud);

}  // namespace affmap
