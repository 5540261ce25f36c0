// Training options of the boosted trees plugin and their JSON form.
#pragma once

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "boosted_model.h"

namespace affmap::gbt {

/// Applies the keys of a JSON object to base; unknown keys and bad values are errors.
bool ParseBoostOptions(const nlohmann::json& object, const BoostOptions& base, BoostOptions* out,
                       std::string* error);
/// False with a message when options.monotone does not list num_labels labels of cols features
/// each (an empty list, no constraints, always fits).
bool CheckMonotoneShape(const BoostOptions& options, size_t cols, size_t num_labels,
                        std::string* error);
/// The options as JSON, recorded in the model parameters (ParseBoostOptions reads it back).
nlohmann::json BoostOptionsToJson(const BoostOptions& options);

}  // namespace affmap::gbt
