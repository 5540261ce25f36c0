#include <algorithm>
#include <climits>
#include <nlohmann/json.hpp>

#include "pipeline/view_pipeline.h"

namespace affmap {
namespace {

/// A segmentation key and the member it sets.
struct SegmentationKey {
  const char* name;
  int SegmentationConfig::*integer = nullptr;
  double SegmentationConfig::*number = nullptr;
};

constexpr SegmentationKey kSegmentationKeys[] = {
    {"grid_step_px", &SegmentationConfig::grid_step_px},
    {"smoothness_angle_deg", nullptr, &SegmentationConfig::smoothness_angle_deg},
    {"curvature_threshold", nullptr, &SegmentationConfig::curvature_threshold},
    {"neighbour_base_distance_m", nullptr, &SegmentationConfig::neighbour_base_distance_m},
    {"neighbour_distance_per_depth2", nullptr, &SegmentationConfig::neighbour_distance_per_depth2},
    {"min_segment_points", &SegmentationConfig::min_segment_points},
    {"min_residual_points", &SegmentationConfig::min_residual_points},
    {"max_residual_radius_m", nullptr, &SegmentationConfig::max_residual_radius_m},
    {"unorganised_neighbours", &SegmentationConfig::unorganised_neighbours},
};

Status ReadSegmentation(const nlohmann::json& j, SegmentationConfig& config) {
  if (!j.is_object()) return Status(ErrorCode::kInvalidValue, "segmentation must be an object");
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    const nlohmann::json& value = item.value();
    const auto* known = std::find_if(std::begin(kSegmentationKeys), std::end(kSegmentationKeys),
                                     [&](const SegmentationKey& k) { return key == k.name; });
    if (known == std::end(kSegmentationKeys)) {
      return Status(ErrorCode::kInvalidValue, "unknown segmentation key \"" + key + "\"");
    }
    const bool integer_ok = known->integer == nullptr ||
                            (value.is_number_integer() && value.get<long long>() >= INT_MIN &&
                             value.get<long long>() <= INT_MAX);
    if (!value.is_number() || !integer_ok) {
      return Status(ErrorCode::kInvalidValue, "segmentation." + key + " must be " +
                                                  (known->integer ? "an integer" : "a number"));
    }
    if (known->integer) {
      config.*(known->integer) = value.get<int>();
    } else {
      config.*(known->number) = value.get<double>();
    }
  }
  return config.Validate();
}

/// Reads a true/false key into out, or names the key.
Status ReadBool(const std::string& key, const nlohmann::json& value, bool& out) {
  if (!value.is_boolean()) return Status(ErrorCode::kInvalidValue, key + " must be true or false");
  out = value.get<bool>();
  return Status::Ok();
}

}  // namespace

nlohmann::json SegmentationRecord(const SegmentationConfig& config) {
  nlohmann::json record = nlohmann::json::object();
  for (const SegmentationKey& key : kSegmentationKeys) {
    record[key.name] =
        key.integer ? nlohmann::json(config.*(key.integer)) : nlohmann::json(config.*(key.number));
  }
  return record;
}

Result<PipelineConfig> PipelineConfigFromJson(const nlohmann::json& j) {
  PipelineConfig config;
  if (!j.is_object())
    return Status(ErrorCode::kInvalidArgument, "pipeline config must be an object");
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
      if (Status s = ReadBool(key, value, config.use_color_features); !s.ok()) return s;
    } else if (key == "context_across_views") {
      if (Status s = ReadBool(key, value, config.context_across_views); !s.ok()) return s;
    } else if (key == "threads") {
      if (!value.is_number_integer() || value.get<long long>() < 1 || value.get<long long>() > 16) {
        return Status(ErrorCode::kInvalidValue, "threads must be an integer in [1, 16]");
      }
      config.threads = value.get<int>();
    } else {
      return Status(ErrorCode::kInvalidValue, "unknown pipeline config key \"" + key + "\"");
    }
  }
  return config;
}

}  // namespace affmap
