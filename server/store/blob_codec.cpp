#include "store/blob_codec.h"

#include <bit>
#include <cstring>
#include <span>

#include "cloud_io/lzf.h"

namespace affmap::store::internal {
namespace {

void PutWord(uint32_t word, char* out) {
  for (int b = 0; b < 4; ++b) out[b] = static_cast<char>((word >> (8 * b)) & 0xff);
}

uint32_t GetWord(const char* in) {
  uint32_t word = 0;
  for (int b = 0; b < 4; ++b) word |= uint32_t{static_cast<uint8_t>(in[b])} << (8 * b);
  return word;
}

template <typename T>
std::string Pack(const std::vector<T>& values) {
  static_assert(sizeof(T) == 4);
  std::string blob(values.size() * 4, '\0');
  for (size_t i = 0; i < values.size(); ++i) {
    PutWord(std::bit_cast<uint32_t>(values[i]), blob.data() + 4 * i);
  }
  return blob;
}

template <typename T>
Result<std::vector<T>> Unpack(std::string_view blob, std::string_view what) {
  if (blob.size() % 4 != 0) {
    return Status(ErrorCode::kIo, "corrupt " + std::string(what) + ": " +
                                      std::to_string(blob.size()) + " bytes, not a multiple of 4");
  }
  std::vector<T> values(blob.size() / 4);
  for (size_t i = 0; i < values.size(); ++i) {
    values[i] = std::bit_cast<T>(GetWord(blob.data() + 4 * i));
  }
  return values;
}

std::span<const uint8_t> AsBytes(std::string_view text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

}  // namespace

std::string PackInt32(const std::vector<int32_t>& values) { return Pack(values); }
std::string PackUint32(const std::vector<uint32_t>& values) { return Pack(values); }
std::string PackFloat32(const std::vector<float>& values) { return Pack(values); }

Result<std::vector<int32_t>> UnpackInt32(std::string_view blob, std::string_view what) {
  return Unpack<int32_t>(blob, what);
}
Result<std::vector<uint32_t>> UnpackUint32(std::string_view blob, std::string_view what) {
  return Unpack<uint32_t>(blob, what);
}
Result<std::vector<float>> UnpackFloat32(std::string_view blob, std::string_view what) {
  return Unpack<float>(blob, what);
}

StoredCloud CompressCloud(std::string_view raw) {
  const std::vector<uint8_t> compressed = LzfCompress(AsBytes(raw));
  if (raw.empty() || compressed.size() >= raw.size()) return {"raw", std::string(raw)};
  return {"lzf", std::string(compressed.begin(), compressed.end())};
}

Result<std::string> DecompressCloud(std::string_view codec, std::string_view stored,
                                    uint64_t raw_size) {
  if (codec == "raw") {
    if (stored.size() == raw_size) return std::string(stored);
    return Status(ErrorCode::kIo, "corrupt stored cloud: size differs from the recorded size");
  }
  if (codec != "lzf")
    return Status(ErrorCode::kIo, "unknown cloud codec '" + std::string(codec) + "'");
  Result<std::vector<uint8_t>> raw = LzfDecompress(AsBytes(stored), raw_size);
  if (!raw.ok()) return Status(ErrorCode::kIo, "corrupt stored cloud: " + raw.status().message());
  return std::string(raw->begin(), raw->end());
}

}  // namespace affmap::store::internal
