// Checks of what a successful cloud decode promises (cloud_decode.h), and that the PCD writer
// reads back what it was given; shared by the PCD and PLY targets.
#pragma once

#include <cstring>
#include <span>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/pcd_writer.h"
#include "fuzz_entry.h"

namespace affmap::fuzz {

/// Small bounds, so that a lying header cannot make one input take seconds or gigabytes.
inline DecodeLimits SmallLimits() {
  DecodeLimits limits;
  limits.max_points = 1u << 17;
  limits.max_bytes = 8u << 20;
  limits.max_header_bytes = 8 * 1024;
  return limits;
}

/// True when both vectors hold the same bits (NaN payloads included).
template <typename T>
bool SameBits(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  return a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// A decoded cloud written as binary and binary_compressed PCD must read back bit for bit.
inline void CheckPcdRoundTrip(const Cloud& cloud, const DecodeLimits& limits) {
  for (PcdEncoding encoding : {PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
    const std::vector<uint8_t> bytes = EncodePcd(cloud, encoding);
    Result<Cloud> again = DecodeCloud(bytes, limits);
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again->width == cloud.width && again->height == cloud.height);
    FUZZ_CHECK(SameBits(again->points, cloud.points));
    FUZZ_CHECK(again->rgb == cloud.rgb && again->label == cloud.label);
    FUZZ_CHECK(SameBits(again->normals, cloud.normals));
  }
}

/// Decodes the bytes with the small limits and checks the result's shape against its info.
inline void DecodeAndCheck(std::span<const uint8_t> bytes) {
  const DecodeLimits limits = SmallLimits();
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(bytes, limits);
  if (!decoded.ok()) {
    FUZZ_CHECK(!decoded.status().message().empty());
    return;
  }
  const Cloud& cloud = decoded->cloud;
  const CloudInfo& info = decoded->info;
  const size_t n = cloud.points.size();
  FUZZ_CHECK(n <= limits.max_points);
  FUZZ_CHECK(static_cast<uint64_t>(cloud.width) * cloud.height == n);
  FUZZ_CHECK(cloud.rgb.empty() || cloud.rgb.size() == n);
  FUZZ_CHECK(cloud.label.empty() || cloud.label.size() == n);
  FUZZ_CHECK(cloud.normals.empty() || cloud.normals.size() == n);
  FUZZ_CHECK(info.points == n);
  FUZZ_CHECK(info.width == cloud.width && info.height == cloud.height);
  FUZZ_CHECK(info.finite_points == CountFinitePoints(cloud));
  FUZZ_CHECK(info.finite_points > 0);
  FUZZ_CHECK(info.has_rgb == cloud.has_rgb() && info.has_label == cloud.has_label());
  FUZZ_CHECK(info.has_normals == cloud.has_normals());
  FUZZ_CHECK(!FormatCloudInfo(info).empty());
  FUZZ_CHECK(ValidateCloudShape(cloud).ok());
  CheckPcdRoundTrip(cloud, limits);
}

}  // namespace affmap::fuzz
