// The boosted trees model as the plugin's "parameters" JSON object, read back with every
// index and number checked (a hostile model file must not make evaluation loop or read out of
// bounds).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "boosted_model.h"

namespace affmap::gbt {

/// {"model": "gradient_boosted_trees", ..., "labels": [{"base_score", "positives", "trees":
/// [{"feature": [...], "threshold": [...], "left": [...], "right": [...], "value": [...]}]}]}
nlohmann::json ModelToJson(const Model& model);
/// Reads ModelToJson's output; false with a message naming the offending key.
bool ModelFromJson(const nlohmann::json& parameters, Model* model, std::string* error);

}  // namespace affmap::gbt
