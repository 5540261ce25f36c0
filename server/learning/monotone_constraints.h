// Monotone constraints of the boosted trees by name. The classifier plugin takes them by
// position (one array per label of one sign per feature); people and the default set name the
// labels and features, and this resolves the names against a feature layout.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/status.h"

namespace affmap {

/// The physical constraints, {label: {feature: sign}}: a push grows no more likely with more
/// blocking evidence in its direction (the context plugin's sweep hits, the paper's occupancy
/// of neighbours level with the segment and above it) and no less likely with more free travel
/// or with its own rule; lifting likewise with the cells over the object, the load on it and
/// its rule.
nlohmann::json PhysicalMonotoneConstraints();

/// options with "monotone" given by name rewritten into the plugin's positional form, for the
/// features in feature_names. By name is "physical" (PhysicalMonotoneConstraints; features the
/// layout lacks are left out), "none" (the key is removed) or an object {label: {feature: sign}}
/// with signs -1 or 1. Options without "monotone", or with the positional form (an array), come
/// back unchanged. An unknown label or feature, or a bad sign, is an error naming it.
Result<nlohmann::json> ResolveMonotoneNames(const nlohmann::json& options,
                                            const std::vector<std::string>& feature_names);

/// The training options a classifier plugin gets: for the built-in boosted trees
/// (classifier_gbt) ResolveMonotoneNames of options; for every other classifier options as they
/// are (a "monotone" key is then the plugin's to take or refuse).
Result<nlohmann::json> ResolveTrainingOptions(const std::string& classifier_name,
                                              const nlohmann::json& options,
                                              const std::vector<std::string>& feature_names);

}  // namespace affmap
