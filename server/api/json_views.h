// The API's JSON for the service's records (docs/server-api.md).
#pragma once

#include <nlohmann/json.hpp>

#include "service/affmap_service.h"

namespace affmap::api {

/// {"pushable_forward": p, ...} in label order.
nlohmann::json ProbabilitiesJson(const LabelProbabilities& probabilities);
/// The six labels plus "by" and "at".
nlohmann::json LabelsJson(const store::LabelRecord& labels);
nlohmann::json MapJson(const MapInfo& map);
nlohmann::json ScanJson(const store::ScanRecord& scan);
nlohmann::json SegmentJson(const SegmentSummary& segment);
nlohmann::json ObjectJson(const ObjectSummary& object);
/// A model (no model file); active marks the one in use.
nlohmann::json ModelJson(const store::ModelRecord& model, bool active);
nlohmann::json JobJson(const store::JobRecord& job);
nlohmann::json UploadJson(const UploadResult& upload);
/// A list page: {"<key>": items, "total", "limit", "offset"}.
nlohmann::json PageJson(const char* key, nlohmann::json items, int64_t total, int limit, int offset);

}  // namespace affmap::api
