// The header of a PCD file: parsed and checked against the limits. Internal to cloud_io.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/decode_common.h"

namespace affmap::cloud_io_internal {

/// One entry of FIELDS with its SIZE, TYPE and COUNT.
struct PcdField {
  std::string name;
  char type_letter = 'F';  ///< F, I or U
  uint32_t size_bytes = 4;
  uint32_t count = 1;
  ScalarType scalar = ScalarType::kFloat32;
  /// Bytes the field takes in each point.
  uint64_t bytes_per_point() const { return uint64_t{size_bytes} * count; }
};

/// How the point data is stored after the header.
enum class PcdDataKind { kAscii, kBinary, kBinaryCompressed };

/// A checked PCD header: the fields fit the format, POINTS agrees with WIDTH * HEIGHT, and
/// both are within max_points.
struct PcdHeader {
  std::string version;    ///< as written, "" when absent
  std::string viewpoint;  ///< as written, "" when absent
  std::vector<PcdField> fields;
  uint64_t point_size_bytes = 0;  ///< sum of the fields' bytes per point
  uint32_t width = 0;             ///< as declared
  uint32_t height = 1;            ///< as declared
  uint64_t points = 0;
  PcdDataKind data_kind = PcdDataKind::kAscii;
  std::string data_kind_name;    ///< ascii, binary or binary_compressed
  size_t data_offset_bytes = 0;  ///< where the point data starts in the input
  std::vector<std::string> warnings;
};

/// True when the first line that is neither blank nor a comment starts with a PCD keyword.
bool LooksLikePcdHeader(std::span<const uint8_t> bytes);

/// Parses and checks the header at the start of bytes.
Result<PcdHeader> ParsePcdHeader(std::span<const uint8_t> bytes, const DecodeLimits& limits);

}  // namespace affmap::cloud_io_internal
