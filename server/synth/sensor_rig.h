// The head-mounted Kinect v1 of the PR2: where the camera is for a head pan, in the robot base
// frame (x forward, y left, z up, metres).
#pragma once

#include <numbers>
#include <vector>

#include "core/pose.h"
#include "synth/random.h"

namespace affmap::synth {

/// Pan range of the head, either side of straight ahead.
inline constexpr double kMaxHeadPanRad = 35.0 * std::numbers::pi / 180.0;

/// The head's posture for a scene: camera height and pitch stay fixed, each view pans the head.
struct HeadRig {
  double camera_height_m = 1.3;  ///< optical centre above the floor
  double pitch_down_rad = 0.6;   ///< tilt of the optical axis below the horizontal
  std::vector<double> pan_rad;   ///< one head pan per view, left positive
};

/// Draws a rig: height 1.2-1.4 m, pitch 25-45 deg, and `views` pans in [-35, 35] deg, one in
/// each of `views` equal sectors so that no two views share a pan.
HeadRig SampleHeadRig(Random& random, int views);

/// T_base_sensor of the camera for one pan: maps optical-frame points (z forward, x right,
/// y down) to the base frame. The optical centre sits 0.1 m in front of the pan axis (along the
/// tilted axis) and 0.02 m to its right.
Pose HeadCameraPose(double camera_height_m, double pitch_down_rad, double pan_rad);

/// The sensor poses of every view of the rig.
std::vector<Pose> HeadCameraPoses(const HeadRig& rig);

}  // namespace affmap::synth
