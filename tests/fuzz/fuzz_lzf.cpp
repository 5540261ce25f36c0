// Fuzz target: LzfDecompress. Input: 4 bytes little-endian expected size (taken modulo 64 KiB + 1,
// so a lie costs little), then the stream. Also checks that LzfCompress of the stream bytes
// decompresses back to them.
#include <vector>

#include "cloud_io/lzf.h"
#include "fuzz_entry.h"

namespace {

constexpr size_t kMaxExpectedBytes = 1u << 16;

int FuzzLzf(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  const uint32_t declared = static_cast<uint32_t>(data[0]) | static_cast<uint32_t>(data[1]) << 8 |
                            static_cast<uint32_t>(data[2]) << 16 |
                            static_cast<uint32_t>(data[3]) << 24;
  const size_t expected = declared % (kMaxExpectedBytes + 1);
  const std::span<const uint8_t> stream(data + 4, size - 4);

  auto decoded = affmap::LzfDecompress(stream, expected);
  if (decoded.ok()) FUZZ_CHECK(decoded->size() == expected);

  const std::vector<uint8_t> packed = affmap::LzfCompress(stream);
  FUZZ_CHECK(packed.size() <= stream.size() + stream.size() / 32 + 1);
  auto unpacked = affmap::LzfDecompress(packed, stream.size());
  FUZZ_CHECK(unpacked.ok());
  FUZZ_CHECK(std::equal(unpacked->begin(), unpacked->end(), stream.begin(), stream.end()));
  return 0;
}

}  // namespace

AFFMAP_FUZZ_TARGET("fuzz_lzf", FuzzLzf);
