// The point data of a PCD file (ascii, binary or binary_compressed), checked against the
// header and the limits, and where each field lies in it. Internal to cloud_io.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cloud_io/pcd_header.h"
#include "cloud_io/pcd_roles.h"

namespace affmap::cloud_io_internal {

/// Where a field's values lie: the value of point i starts at base + i * stride.
struct FieldColumn {
  size_t base = 0;
  size_t stride = 0;
};

/// The point data, decoded or in place, and where each header field lies in it.
struct PointData {
  std::vector<uint8_t> owned;  ///< decoded bytes, when the data is not read in place
  std::span<const uint8_t> bytes;
  std::vector<FieldColumn> columns;  ///< one per header field
};

/// Reads the data after the header of bytes. ascii is parsed into point-major binary (fields
/// with role kSkipped are not parsed); binary is used in place; binary_compressed is
/// decompressed (field-major, without "_" padding, as PCL writes it). Refuses truncated data and
/// sizes that disagree with the header; adds warnings for data read past.
Result<PointData> ReadPcdPointData(std::span<const uint8_t> bytes, const PcdHeader& header,
                                   const std::vector<FieldRole>& roles, const DecodeLimits& limits,
                                   std::vector<std::string>& warnings);

}  // namespace affmap::cloud_io_internal
