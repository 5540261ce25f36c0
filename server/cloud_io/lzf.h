// LZF, the byte-oriented compression PCD files use for DATA binary_compressed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/status.h"

namespace affmap {

/// Decompresses an LZF stream that must expand to exactly expected_size bytes.
/// Never reads or writes out of bounds; refuses (kInvalidArgument) truncated streams, back
/// references before the start of the output, and streams that expand to more or fewer bytes;
/// kTooLarge when memory runs out.
Result<std::vector<uint8_t>> LzfDecompress(std::span<const uint8_t> in, size_t expected_size);

/// Compresses bytes into an LZF stream that LzfDecompress (and PCL) can read back.
/// Empty input gives an empty stream; incompressible input grows by at most 1 byte in 32.
std::vector<uint8_t> LzfCompress(std::span<const uint8_t> in);

}  // namespace affmap
