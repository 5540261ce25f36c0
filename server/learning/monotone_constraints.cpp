#include "learning/monotone_constraints.h"

#include <algorithm>
#include <string_view>

#include "core/labels.h"

namespace affmap {
namespace {

using nlohmann::json;

/// The context plugin's direction word of each push label, in label order.
constexpr std::string_view kPushDirections[] = {"front", "back", "left", "right"};

/// The positional form of constraints by name; skip_missing leaves out features the layout
/// lacks instead of refusing them.
Result<json> ToPositions(const json& by_name, const std::vector<std::string>& feature_names,
                         bool skip_missing) {
  if (!by_name.is_object()) {
    return Status(ErrorCode::kInvalidValue,
                  "monotone must be \"physical\", \"none\", an object {label: {feature: sign}} "
                  "or the classifier's arrays");
  }
  json positions = json::array();
  for (int label = 0; label < kNumLabels; ++label) {
    positions.push_back(std::vector<int>(feature_names.size(), 0));
  }
  for (const auto& [label_name, features] : by_name.items()) {
    const auto label = LabelIndexOf(label_name);
    if (!label)
      return Status(ErrorCode::kInvalidValue, "monotone: unknown label '" + label_name + "'");
    if (!features.is_object()) {
      return Status(ErrorCode::kInvalidValue,
                    "monotone." + label_name + " must be an object {feature: sign}");
    }
    for (const auto& [feature, sign] : features.items()) {
      const auto found = std::find(feature_names.begin(), feature_names.end(), feature);
      if (found == feature_names.end()) {
        if (skip_missing) continue;
        return Status(ErrorCode::kInvalidValue,
                      "monotone." + label_name + ": no feature named '" + feature + "'");
      }
      // Compared as a double, so that a huge unsigned number cannot wrap round to -1.
      const double value = sign.is_number_integer() ? sign.get<double>() : 0.0;
      if (value != 1.0 && value != -1.0) {
        return Status(ErrorCode::kInvalidValue,
                      "monotone." + label_name + "." + feature + " must be 1 or -1");
      }
      positions[*label][found - feature_names.begin()] = static_cast<int>(value);
    }
  }
  return positions;
}

}  // namespace

json PhysicalMonotoneConstraints() {
  json constraints = json::object();
  for (int label = kPushableForward; label <= kPushableRight; ++label) {
    const std::string direction(kPushDirections[label]);
    json& push = constraints[std::string(kLabelNames[label])];
    for (const char* blocking :
         {"push_log_hits_", "push_log_hits_above_", "slab_log_hits_", "prism_log_hits_",
          "foreign_log_hits_", "occupancy_level_", "occupancy_above_"}) {
      push[blocking + direction] = -1;
    }
    push["push_free_" + direction] = 1;
    push["prism_free_" + direction] = 1;
    push["rule_" + std::string(kLabelNames[label])] = 1;
  }
  constraints["liftable"] = {{"lift_log_hits", -1}, {"object_load", -1}, {"rule_liftable", 1}};
  return constraints;
}

Result<json> ResolveMonotoneNames(const json& options,
                                  const std::vector<std::string>& feature_names) {
  if (!options.is_object() || !options.contains("monotone")) return options;
  const json& given = options["monotone"];
  if (given.is_array()) return options;
  json resolved = options;
  if (given == "none") {
    resolved.erase("monotone");
    return resolved;
  }
  const bool physical = given == "physical";
  auto positions =
      ToPositions(physical ? PhysicalMonotoneConstraints() : given, feature_names, physical);
  if (!positions.ok()) return positions.status();
  resolved["monotone"] = *positions;
  return resolved;
}

Result<json> ResolveTrainingOptions(const std::string& classifier_name, const json& options,
                                    const std::vector<std::string>& feature_names) {
  if (classifier_name != "classifier_gbt") return options;
  return ResolveMonotoneNames(options, feature_names);
}

}  // namespace affmap
