// A view built by hand for the feature plugins' known-answer tests: segments of given points in
// the base frame, handed over as the plugin ABI's affmap_segmented_view.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sdk/affmap_plugin.h"

namespace affmap {

/// Points and segments of a hand-built view, base frame, the sensor at sensor_origin_base.
struct HandBuiltView {
  std::vector<float> xyz;
  std::vector<uint32_t> offsets{0};
  std::vector<uint32_t> points;
  float sensor_origin_base[3] = {0, 0, 0};

  /// Adds a segment of these points.
  void AddSegment(const std::vector<Eigen::Vector3f>& segment) {
    for (const auto& p : segment) {
      points.push_back(static_cast<uint32_t>(xyz.size() / 3));
      xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    }
    offsets.push_back(static_cast<uint32_t>(points.size()));
  }
  /// The ABI view; valid while this object lives and adds nothing more.
  affmap_segmented_view Abi() const {
    affmap_segmented_view view{};
    view.xyz_base = xyz.data();
    view.num_points = xyz.size() / 3;
    view.segment_offsets = offsets.data();
    view.segment_points = points.data();
    view.num_segments = offsets.size() - 1;
    view.sensor_origin_base = sensor_origin_base;
    view.robot_profile_json = "{}";
    return view;
  }
};

}  // namespace affmap
