// Random office layouts from a seed, as ../shared/data/synthetic-office/README.md describes:
// floor, 1-3 walls, 1-3 tables, 0-4 chairs, 1-6 boxes, 0-6 small objects, placed by rejection
// sampling so that nothing interpenetrates and every movable object is framed by a view.
// Base frame: x forward, y left, z up, metres; the robot stands at the origin facing +x.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pose.h"
#include "core/scene.h"
#include "synth/sensor_rig.h"

namespace affmap::synth {

/// A generated layout: the head rig of its views and its objects (labels not yet computed).
struct OfficeLayout {
  HeadRig rig;
  std::vector<Pose> T_base_sensor_views;  ///< one per view, optical frame to base frame
  /// Ids 1..N in this order: floor, walls, tables, chairs, boxes, small objects.
  std::vector<SceneObject> objects;
};

/// Draws the layout of a seed; the same seed and view count always give the same layout.
OfficeLayout GenerateOfficeLayout(uint64_t seed, int views, const Intrinsics& intrinsics = {});

}  // namespace affmap::synth
