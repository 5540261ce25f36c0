// Helpers for the map tests: synthetic scans, and leaf-by-leaf comparison of OctoMap trees.
#pragma once

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "map/occupancy_map.h"

namespace affmap::test {

/// ../shared/data (set by CMake).
inline std::filesystem::path SharedDataDir() { return AFFMAP_SHARED_DATA_DIR; }

/// Points of a square wall at depth z_m (x and y within +-half_m), one every step_m.
inline std::vector<Eigen::Vector3f> Wall(float z_m, float half_m = 0.5f, float step_m = 0.01f) {
  std::vector<Eigen::Vector3f> points;
  const int n = static_cast<int>(std::lround(2 * half_m / step_m));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      points.emplace_back(-half_m + i * step_m, -half_m + j * step_m, z_m);
    }
  }
  return points;
}

/// A 640 x 480 pinhole view (fx = fy = 525) of a room: floor, ceiling, side walls, a back wall
/// at 6 m (beyond a 5 m range) and a ball; every 37th pixel has no return (NaN).
inline std::vector<Eigen::Vector3f> RoomView() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> points;
  points.reserve(640 * 480);
  const Eigen::Vector3f ball(0.3f, 0.4f, 2.5f);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if ((v * 640 + u) % 37 == 0) {
        points.emplace_back(nan, nan, nan);
        continue;
      }
      const Eigen::Vector3f d((u - 319.5f) / 525.f, (v - 239.5f) / 525.f, 1.f);
      float t = 6.0f;  // the back wall, z = 6
      if (d.y() > 0) t = std::min(t, 1.2f / d.y());
      if (d.y() < 0) t = std::min(t, -1.5f / d.y());
      if (d.x() > 0) t = std::min(t, 2.5f / d.x());
      if (d.x() < 0) t = std::min(t, -2.0f / d.x());
      const float a = d.squaredNorm(), b = -2 * d.dot(ball), c = ball.squaredNorm() - 0.25f;
      const float disc = b * b - 4 * a * c;
      if (disc >= 0) t = std::min(t, (-b - std::sqrt(disc)) / (2 * a));
      points.push_back(d * t);
    }
  }
  return points;
}

/// The finite points as an OctoMap cloud.
inline octomap::Pointcloud ToOctomapCloud(std::span<const Eigen::Vector3f> points) {
  octomap::Pointcloud cloud;
  for (const Eigen::Vector3f& p : points) {
    if (std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) {
      cloud.push_back(p.x(), p.y(), p.z());
    }
  }
  return cloud;
}

/// Leaves of `a` whose voxel in `b` is missing or differs (classification, or log-odds too
/// when exact is set).
inline size_t OneWayMismatches(const octomap::OcTree& a, const octomap::OcTree& b, bool exact) {
  size_t mismatches = 0;
  for (auto it = a.begin_leafs(), end = a.end_leafs(); it != end; ++it) {
    const octomap::OcTreeNode* other = b.search(it.getKey());
    if (other == nullptr || a.isNodeOccupied(*it) != b.isNodeOccupied(other) ||
        (exact && it->getLogOdds() != other->getLogOdds())) {
      ++mismatches;
    }
  }
  return mismatches;
}

/// Mismatches both ways (each tree's leaves looked up in the other).
inline size_t Mismatches(const octomap::OcTree& a, const octomap::OcTree& b, bool exact) {
  return OneWayMismatches(a, b, exact) + OneWayMismatches(b, a, exact);
}

/// The map's tree, read back from its .bt bytes (classification only: .bt keeps no
/// probabilities).
inline std::unique_ptr<octomap::OcTree> TreeOf(const OccupancyMap& map) {
  auto tree = std::make_unique<octomap::OcTree>(map.config().resolution_m);
  std::istringstream in(map.WriteBinary());
  EXPECT_TRUE(tree->readBinary(in));
  return tree;
}

/// An OccupancyMap with the default config.
inline std::unique_ptr<OccupancyMap> NewMap(OccupancyMapConfig config = {}) {
  auto map = OccupancyMap::Create(config);
  EXPECT_TRUE(map.ok()) << map.status().ToString();
  return std::move(map).value();
}

}  // namespace affmap::test
