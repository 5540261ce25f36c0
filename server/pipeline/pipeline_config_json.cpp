#include <nlohmann/json.hpp>

#include "pipeline/view_pipeline.h"

namespace affmap {
namespace {

template <typename T>
Status ReadNumber(const nlohmann::json& j, const char* key, T& field) {
  if (!j.contains(key)) return Status::Ok();
  if (!j.at(key).is_number()) {
    return Status(ErrorCode::kInvalidValue, std::string("segmentation.") + key + " must be a number");
  }
  field = j.at(key).get<T>();
  return Status::Ok();
}

Status ReadSegmentation(const nlohmann::json& j, SegmentationConfig& config) {
  static const char* const kKnown[] = {"grid_step_px", "smoothness_angle_deg", "curvature_threshold",
                                       "neighbour_base_distance_m", "neighbour_distance_per_depth2",
                                       "min_segment_points", "min_residual_points",
                                       "unorganised_neighbours"};
  for (const auto& [key, value] : j.items()) {
    if (std::find(std::begin(kKnown), std::end(kKnown), key) == std::end(kKnown)) {
      return Status(ErrorCode::kInvalidValue, "unknown segmentation key \"" + key + "\"");
    }
  }
  Status s;
  if (!(s = ReadNumber(j, "grid_step_px", config.grid_step_px)).ok()) return s;
  if (!(s = ReadNumber(j, "smoothness_angle_deg", config.smoothness_angle_deg)).ok()) return s;
  if (!(s = ReadNumber(j, "curvature_threshold", config.curvature_threshold)).ok()) return s;
  if (!(s = ReadNumber(j, "neighbour_base_distance_m", config.neighbour_base_distance_m)).ok()) return s;
  if (!(s = ReadNumber(j, "neighbour_distance_per_depth2", config.neighbour_distance_per_depth2)).ok()) return s;
  if (!(s = ReadNumber(j, "min_segment_points", config.min_segment_points)).ok()) return s;
  if (!(s = ReadNumber(j, "min_residual_points", config.min_residual_points)).ok()) return s;
  if (!(s = ReadNumber(j, "unorganised_neighbours", config.unorganised_neighbours)).ok()) return s;
  return config.Validate();
}

}  // namespace

Result<PipelineConfig> PipelineConfigFromJson(const nlohmann::json& j) {
  PipelineConfig config;
  if (!j.is_object()) return Status(ErrorCode::kInvalidArgument, "pipeline config must be an object");
  for (const auto& [key, value] : j.items()) {
    if (key == "segmentation") {
      if (Status s = ReadSegmentation(value, config.segmentation); !s.ok()) return s;
    } else if (key == "features_paper") {
      config.paper_features_json = value.dump();
    } else if (key == "features_color") {
      config.color_features_json = value.dump();
    } else if (key == "features_context") {
      config.context_features_json = value.dump();
    } else if (key == "use_color_features") {
      config.use_color_features = value.get<bool>();
    } else {
      return Status(ErrorCode::kInvalidValue, "unknown pipeline config key \"" + key + "\"");
    }
  }
  return config;
}

}  // namespace affmap
