// Fuzz target: DecodeCloud on PLY bytes (ascii, binary little and big endian, lists, skipped
// elements), small limits. Seeded with PLY files; the decoder tells the format by content.
#include "cloud_checks.h"

namespace {

int FuzzPly(const uint8_t* data, size_t size) {
  affmap::fuzz::DecodeAndCheck(std::span<const uint8_t>(data, size));
  return 0;
}

}  // namespace

AFFMAP_FUZZ_TARGET("fuzz_ply", FuzzPly);
