// Fuzz target: the upload's meta part as the server reads it: nlohmann parse without
// exceptions, validation against scan_meta.schema.json, then PoseFromJson of sensor_pose and
// base_pose (tried even when validation fails: neither may crash on any JSON).
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/pose.h"
#include "fuzz_entry.h"
#include "schema/json_schema.h"

namespace {

void CheckPose(const nlohmann::json& meta, const char* key, bool schema_ok) {
  if (!meta.is_object() || !meta.contains(key)) return;
  affmap::Result<affmap::Pose> pose = affmap::PoseFromJson(meta[key]);
  if (!pose.ok()) {
    // The schema checks shape (object, t of 3 and q of 4 numbers); only the norm is left.
    FUZZ_CHECK(!schema_ok || pose.status().code() == affmap::ErrorCode::kInvalidValue);
    return;
  }
  FUZZ_CHECK(pose->t_m.allFinite());
  FUZZ_CHECK(std::abs(pose->q.norm() - 1.0) < 1e-9);
}

int FuzzScanMeta(const uint8_t* data, size_t size) {
  const auto* text = reinterpret_cast<const char*>(data);
  nlohmann::json meta = nlohmann::json::parse(text, text + size, nullptr, false);
  if (meta.is_discarded()) return 0;
  const affmap::Status valid =
      affmap::SchemaSet::Embedded().Validate("scan_meta.schema.json", meta, "meta");
  FUZZ_CHECK(valid.ok() || valid.code() == affmap::ErrorCode::kInvalidArgument);
  FUZZ_CHECK(!valid.ok() || meta.is_object());
  CheckPose(meta, "sensor_pose", valid.ok());
  CheckPose(meta, "base_pose", valid.ok());
  return 0;
}

}  // namespace

AFFMAP_FUZZ_TARGET("fuzz_scan_meta", FuzzScanMeta);
