// Rigid transforms between frames, as written in scene files and upload metadata.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

#include "core/status.h"

namespace affmap {

/// A rigid transform T_to_from: p_to = q * p_from + t. Translation in metres,
/// rotation as a unit quaternion (stored w x y z in files).
struct Pose {
  Eigen::Vector3d t_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();

  /// The transform as an isometry.
  Eigen::Isometry3d ToIsometry() const;
  /// This transform followed by nothing else: returns this * other (other applied first).
  Pose Compose(const Pose& other) const;
};

/// Reads {"t": [x,y,z], "q": [w,x,y,z]}. Refuses NaN/Inf, wrong lengths and quaternions whose
/// norm differs from 1 by more than 1e-3 (kInvalidValue); normalises the rest.
Result<Pose> PoseFromJson(const nlohmann::json& json);
/// Writes {"t": [...], "q": [w,x,y,z]}.
nlohmann::json PoseToJson(const Pose& pose);

}  // namespace affmap
