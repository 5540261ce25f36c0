// Reading PLY files (format ascii, binary_little_endian, binary_big_endian 1.0) from memory.
#pragma once

#include <cstdint>
#include <span>

#include "cloud_io/cloud_decode.h"

namespace affmap {

/// True when the bytes start with the PLY magic line "ply".
bool LooksLikePly(std::span<const uint8_t> bytes);

/// Decodes the vertex element of a PLY file as an unorganised cloud: x y z (required), nx ny nz,
/// red green blue (integers 0..255, or floats 0..1); other properties and elements (faces, ...)
/// are skipped. Fails as DecodeCloudWithInfo does.
Result<DecodedCloud> DecodePly(std::span<const uint8_t> bytes, const DecodeLimits& limits = {});

}  // namespace affmap
