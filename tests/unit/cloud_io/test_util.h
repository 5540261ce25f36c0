// Helpers for the cloud_io tests: bytes from text and numbers, and refusal checks.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace affmap::test {

/// The bytes of a text.
inline std::vector<uint8_t> Bytes(std::string_view text) {
  return std::vector<uint8_t>(text.begin(), text.end());
}

/// Appends the bytes of a text.
inline void Append(std::vector<uint8_t>& out, std::string_view text) {
  out.insert(out.end(), text.begin(), text.end());
}

/// Appends a value's bytes, little-endian (the host order of the test machines) or swapped.
template <typename T>
void AppendValue(std::vector<uint8_t>& out, T value, bool big_endian = false) {
  uint8_t raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (big_endian == (std::endian::native == std::endian::little)) {
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  }
  const size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, raw, sizeof(T));
}

/// Appends floats, little-endian.
inline void AppendFloats(std::vector<uint8_t>& out, std::initializer_list<float> values) {
  for (float value : values) AppendValue(out, value);
}

/// A PCD v0.7 header for x y z float fields, ending with the DATA line.
inline std::string XyzHeader(uint64_t width, uint64_t height, uint64_t points,
                             std::string_view data_kind) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
         "TYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " +
         std::string(data_kind) + "\n";
}

/// The shared data folder (../shared/data), or empty when this checkout has none.
inline std::filesystem::path SharedDataDir() {
  std::filesystem::path dir = AFFMAP_SHARED_DATA_DIR;
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path();
}

/// Expects a refusal with the code and a message containing needle.
template <typename R>
void ExpectRefused(const R& result, ErrorCode code, std::string_view needle) {
  ASSERT_FALSE(result.ok()) << "expected a refusal mentioning '" << needle << "'";
  EXPECT_EQ(result.status().code(), code) << result.status().ToString();
  EXPECT_NE(result.status().message().find(needle), std::string::npos)
      << "message '" << result.status().message() << "' does not mention '" << needle << "'";
}

}  // namespace affmap::test

/// Skips the test when ../shared/data is absent.
#define AFFMAP_REQUIRE_SHARED_DATA()                                 \
  if (::affmap::test::SharedDataDir().empty())                       \
  GTEST_SKIP() << "shared data not found at " AFFMAP_SHARED_DATA_DIR \
                  " (tests that read ../shared/data skip without it)"
