// How arrays and uploaded clouds are laid out in BLOB columns: little-endian 32-bit values, and
// the cloud LZF-compressed unless that does not make it smaller.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace affmap::store::internal {

/// int32 values as little-endian bytes.
std::string PackInt32(const std::vector<int32_t>& values);
/// uint32 values as little-endian bytes.
std::string PackUint32(const std::vector<uint32_t>& values);
/// float32 values as little-endian IEEE-754 bytes.
std::string PackFloat32(const std::vector<float>& values);

/// The inverses; kIo when the blob's size is not a multiple of 4 (`what` names it).
Result<std::vector<int32_t>> UnpackInt32(std::string_view blob, std::string_view what);
Result<std::vector<uint32_t>> UnpackUint32(std::string_view blob, std::string_view what);
Result<std::vector<float>> UnpackFloat32(std::string_view blob, std::string_view what);

/// A cloud as stored: codec "lzf" or "raw" and the stored bytes.
struct StoredCloud {
  std::string codec;
  std::string bytes;
};

/// Compresses an uploaded cloud with LZF, keeping it raw when that would not be smaller.
StoredCloud CompressCloud(std::string_view raw);
/// Restores the uploaded bytes; kIo when the stored bytes do not decode to raw_size bytes.
Result<std::string> DecompressCloud(std::string_view codec, std::string_view stored,
                                    uint64_t raw_size);

}  // namespace affmap::store::internal
