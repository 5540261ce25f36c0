// Reading PCD files (VERSION .5 to .7; DATA ascii, binary, binary_compressed) from memory.
#pragma once

#include <cstdint>
#include <span>

#include "cloud_io/cloud_decode.h"

namespace affmap {

/// True when the bytes start like a PCD file: comments, then a PCD header keyword.
bool LooksLikePcd(std::span<const uint8_t> bytes);

/// Decodes a PCD file. Reads x y z (required), rgb / rgba (colour, low 24 bits), label and
/// normal_x normal_y normal_z; skips other fields and fields with COUNT > 1. A WIDTH 1 column
/// becomes an unorganised row. Fails as DecodeCloudWithInfo does.
Result<DecodedCloud> DecodePcd(std::span<const uint8_t> bytes, const DecodeLimits& limits = {});

}  // namespace affmap
