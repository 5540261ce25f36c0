// Fuzz target: DecodeCloud on PCD bytes (headers, ascii, binary, binary_compressed), small limits.
#include "cloud_checks.h"

namespace {

int FuzzPcd(const uint8_t* data, size_t size) {
  affmap::fuzz::DecodeAndCheck(std::span<const uint8_t>(data, size));
  return 0;
}

}  // namespace

AFFMAP_FUZZ_TARGET("fuzz_pcd", FuzzPcd);
