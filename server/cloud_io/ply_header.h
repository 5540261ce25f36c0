// The header of a PLY file: format, elements and their properties. Internal to cloud_io.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/decode_common.h"

namespace affmap::cloud_io_internal {

/// One property of an element: a scalar, or a list (a count, then that many values).
struct PlyProperty {
  std::string name;
  std::string type_name;  ///< as written ("float", "uint8", ...); the item type for lists
  ScalarType type = ScalarType::kFloat32;
  bool is_list = false;
  ScalarType count_type = ScalarType::kUint8;  ///< lists only
};

/// An element (vertex, face, ...) with its item count and properties.
struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

/// How the body is stored.
enum class PlyEncoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

/// A checked PLY header.
struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::kAscii;
  std::string encoding_name;  ///< ascii, binary_little_endian or binary_big_endian
  std::string version;        ///< "1.0"
  std::vector<PlyElement> elements;
  size_t data_offset_bytes = 0;  ///< where the body starts in the input
};

/// True when the bytes start with the PLY magic line.
bool LooksLikePlyHeader(std::span<const uint8_t> bytes);

/// Parses and checks the header at the start of bytes; the vertex count must be within
/// limits.max_points.
Result<PlyHeader> ParsePlyHeader(std::span<const uint8_t> bytes, const DecodeLimits& limits);

}  // namespace affmap::cloud_io_internal
