#include "synth/sensor_rig.h"

#include <cmath>
#include <numbers>

namespace affmap::synth {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kCameraForwardOfPanAxisM = 0.1;
constexpr double kCameraRightOfPanAxisM = 0.02;

}  // namespace

HeadRig SampleHeadRig(Random& random, int views) {
  HeadRig rig;
  rig.camera_height_m = random.Uniform(1.2, 1.4);
  rig.pitch_down_rad = random.Uniform(25.0, 45.0) * kDegToRad;
  const double sector_rad = 2.0 * kMaxHeadPanRad / views;
  for (int view = 0; view < views; ++view) {
    const double within = random.Uniform(0.1, 0.9);
    rig.pan_rad.push_back(-kMaxHeadPanRad + sector_rad * (view + within));
  }
  return rig;
}

Pose HeadCameraPose(double camera_height_m, double pitch_down_rad, double pan_rad) {
  const double cp = std::cos(pitch_down_rad), sp = std::sin(pitch_down_rad);
  const double cy = std::cos(pan_rad), sy = std::sin(pan_rad);
  const Eigen::Vector3d forward_base(cp * cy, cp * sy, -sp);
  const Eigen::Vector3d right_base(sy, -cy, 0.0);
  const Eigen::Vector3d down_base = forward_base.cross(right_base);
  Eigen::Matrix3d R_base_optical;
  R_base_optical.col(0) = right_base;
  R_base_optical.col(1) = down_base;
  R_base_optical.col(2) = forward_base;
  Pose pose;
  pose.q = Eigen::Quaterniond(R_base_optical).normalized();
  const Eigen::Vector3d forward_flat(cy, sy, 0.0);
  pose.t_m = kCameraForwardOfPanAxisM * cp * forward_flat + kCameraRightOfPanAxisM * right_base;
  pose.t_m.z() = camera_height_m;
  return pose;
}

std::vector<Pose> HeadCameraPoses(const HeadRig& rig) {
  std::vector<Pose> poses;
  for (double pan_rad : rig.pan_rad) {
    poses.push_back(HeadCameraPose(rig.camera_height_m, rig.pitch_down_rad, pan_rad));
  }
  return poses;
}

}  // namespace affmap::synth
