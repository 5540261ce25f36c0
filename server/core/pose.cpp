#include "core/pose.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace affmap {
namespace {

Result<std::vector<double>> ReadFiniteArray(const nlohmann::json& json, const char* key,
                                            size_t length) {
  if (!json.contains(key)) {
    return Status(ErrorCode::kInvalidArgument, std::string("pose has no \"") + key + "\"");
  }
  const auto& array = json.at(key);
  if (!array.is_array() || array.size() != length) {
    return Status(ErrorCode::kInvalidArgument, std::string("pose \"") + key + "\" must be an array of " +
                                                   std::to_string(length) + " numbers");
  }
  std::vector<double> values;
  for (const auto& item : array) {
    if (!item.is_number()) {
      return Status(ErrorCode::kInvalidArgument, std::string("pose \"") + key + "\" holds a non-number");
    }
    double value = item.get<double>();
    if (!std::isfinite(value)) {
      return Status(ErrorCode::kInvalidValue, std::string("pose \"") + key + "\" is not finite");
    }
    values.push_back(value);
  }
  return values;
}

}  // namespace

Eigen::Isometry3d Pose::ToIsometry() const {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = q.toRotationMatrix();
  transform.translation() = t_m;
  return transform;
}

Pose Pose::Compose(const Pose& other) const {
  Pose result;
  result.q = (q * other.q).normalized();
  result.t_m = q * other.t_m + t_m;
  return result;
}

Result<Pose> PoseFromJson(const nlohmann::json& json) {
  if (!json.is_object()) return Status(ErrorCode::kInvalidArgument, "pose must be a JSON object");
  auto t = ReadFiniteArray(json, "t", 3);
  if (!t.ok()) return t.status();
  auto q = ReadFiniteArray(json, "q", 4);
  if (!q.ok()) return q.status();
  Eigen::Quaterniond quaternion((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
  double norm = quaternion.norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    return Status(ErrorCode::kInvalidValue,
                  "pose quaternion is not a unit quaternion (norm " + std::to_string(norm) + ")");
  }
  Pose pose;
  pose.t_m = Eigen::Vector3d((*t)[0], (*t)[1], (*t)[2]);
  pose.q = quaternion.normalized();
  return pose;
}

nlohmann::json PoseToJson(const Pose& pose) {
  return {{"t", {pose.t_m.x(), pose.t_m.y(), pose.t_m.z()}},
          {"q", {pose.q.w(), pose.q.x(), pose.q.y(), pose.q.z()}}};
}

}  // namespace affmap
