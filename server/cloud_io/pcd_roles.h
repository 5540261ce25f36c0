// Which PCD fields feed which channel of the cloud. Internal to cloud_io.
#pragma once

#include <string>
#include <vector>

#include "cloud_io/pcd_header.h"

namespace affmap::cloud_io_internal {

/// What a field becomes in the cloud.
enum class FieldRole { kSkipped, kX, kY, kZ, kRgb, kRgba, kLabel, kNormalX, kNormalY, kNormalZ };

/// One role per header field: x y z (required, COUNT 1), rgb (else rgba; 4 bytes), label
/// (integer types), normals (all three or none); anything else is skipped, with a warning when
/// a known field cannot be read. Refuses headers without x y z or with a known field twice.
Result<std::vector<FieldRole>> AssignPcdFieldRoles(const PcdHeader& header,
                                                   std::vector<std::string>& warnings);

}  // namespace affmap::cloud_io_internal
