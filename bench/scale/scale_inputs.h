// The frames of bench_scale: one synthetic office view rendered at several resolutions with
// the same sensor pose and field of view, encoded as binary PCD bytes held in memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scene.h"
#include "core/status.h"

namespace affmap::bench {

/// A resolution of the scale curve.
struct FrameSize {
  const char* name;  ///< "qvga", "vga", "2vga_wide", "2vga"
  int width;
  int height;
};

/// QVGA 320 x 240, VGA 640 x 480, 1280 x 480 (twice the VGA points: the middle rows of the
/// 1280 x 960 view) and 1280 x 960 (twice VGA each way, four times its points).
inline constexpr FrameSize kFrameSizes[] = {
    {"qvga", 320, 240}, {"vga", 640, 480}, {"2vga_wide", 1280, 480}, {"2vga", 1280, 960}};

/// One rendered frame.
struct ScaleFrame {
  std::vector<uint8_t> bytes;  ///< binary PCD, organised width x height
  Pose T_base_sensor;
  RobotProfile profile;
  int width = 0, height = 0;
  int64_t finite_points = 0;
};

/// Scene 1 of the office generator (one view), rendered by the simulated Kinect at `size`:
/// the focal length scales with the width so that every size sees the same scene (fx = fy =
/// 525 at 640 wide). 1280 x 480 keeps the middle 480 rows of the 1280 x 960 render. Rendered
/// on first use and kept.
const Result<ScaleFrame>& GetScaleFrame(const FrameSize& size);

}  // namespace affmap::bench
