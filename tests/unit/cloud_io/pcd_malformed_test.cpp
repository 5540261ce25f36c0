// Malformed and over-limit PCD inputs, built from bytes: each is refused with a message naming
// the problem.
#include <cmath>
#include <gtest/gtest.h>

#include <limits>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/lzf.h"
#include "cloud_io/pcd_writer.h"
#include "test_util.h"

namespace affmap {
namespace {

using test::AppendFloats;
using test::AppendValue;
using test::Bytes;
using test::ExpectRefused;
using test::XyzHeader;

constexpr ErrorCode kMalformed = ErrorCode::kInvalidArgument;

/// A valid binary_compressed file of n points, x = i, y = 2i, z = 1.
std::vector<uint8_t> CompressedFile(uint32_t n, uint32_t* data_offset = nullptr) {
  Cloud cloud;
  for (uint32_t i = 0; i < n; ++i) cloud.points.emplace_back(i, 2.0f * i, 1.0f);
  cloud.width = n;
  std::vector<uint8_t> bytes = EncodePcd(cloud, PcdEncoding::kBinaryCompressed);
  if (data_offset) {
    const std::string text(bytes.begin(), bytes.end());
    *data_offset = static_cast<uint32_t>(text.find("binary_compressed\n") + 18);
  }
  return bytes;
}

/// A binary_compressed file with the given size words and payload.
std::vector<uint8_t> CompressedWith(uint32_t points, uint32_t compressed_size,
                                    uint32_t uncompressed_size,
                                    const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> bytes = Bytes(XyzHeader(points, 1, points, "binary_compressed"));
  AppendValue(bytes, compressed_size);
  AppendValue(bytes, uncompressed_size);
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  return bytes;
}

TEST(PcdMalformedTest, EmptyAndWhitespaceInput) {
  ExpectRefused(DecodeCloud({}), kMalformed, "empty input");
  ExpectRefused(DecodeCloud(Bytes(" \n\t\n")), kMalformed, "empty input");
}

TEST(PcdMalformedTest, HeaderWithoutDataLine) {
  const std::string header = XyzHeader(3, 1, 3, "ascii");
  ExpectRefused(DecodeCloud(Bytes(header.substr(0, header.find("DATA")))), kMalformed,
                "no DATA line");
}

TEST(PcdMalformedTest, HeaderOnlyWithNoData) {
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(3, 1, 3, "binary"))), kMalformed,
                "truncated binary data: 3 points need 36 bytes, found 0");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(3, 1, 3, "ascii"))), kMalformed, "truncated ascii");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(3, 1, 3, "binary_compressed"))), kMalformed,
                "size words are missing");
}

TEST(PcdMalformedTest, TruncatedBinary) {
  std::vector<uint8_t> bytes = Bytes(XyzHeader(3, 1, 3, "binary"));
  AppendFloats(bytes, {1, 2, 3, 4, 5, 6, 7, 8});
  ExpectRefused(DecodeCloud(bytes), kMalformed, "need 36 bytes, found 32");
}

TEST(PcdMalformedTest, TruncatedBinaryCompressed) {
  uint32_t data_offset = 0;
  std::vector<uint8_t> bytes = CompressedFile(500, &data_offset);
  ASSERT_TRUE(DecodeCloud(bytes).ok());
  bytes.resize(bytes.size() - 10);
  ExpectRefused(DecodeCloud(bytes), kMalformed, "compressed size");
  bytes.resize(data_offset + 5);
  ExpectRefused(DecodeCloud(bytes), kMalformed, "size words are missing");
}

TEST(PcdMalformedTest, AsciiWithFewerPointsThanPromised) {
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(4, 1, 4, "ascii") + "10.5 20.5 30.5\n4 5 6\n7 8 9\n")),
                kMalformed, "POINTS says 4 but the data holds 3");
  // Too few bytes to hold the points at all: refused before allocating.
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(1000000, 1, 1000000, "ascii") + "1 2 3\n")), kMalformed,
                "cannot hold POINTS 1000000");
}

TEST(PcdMalformedTest, PointsDisagreeingWithWidthTimesHeight) {
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(3, 1, 5, "ascii") + "1 2 3\n")), kMalformed,
                "POINTS 5 disagrees with WIDTH 3 x HEIGHT 1 = 3");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(2, 3, 5, "binary"))), kMalformed,
                "POINTS 5 disagrees with WIDTH 2 x HEIGHT 3 = 6");
}

TEST(PcdMalformedTest, LyingWidthAndHeightPromiseMoreThanTheData) {
  std::vector<uint8_t> bytes = Bytes(XyzHeader(10, 10, 100, "binary"));
  AppendFloats(bytes, {1, 2, 3});
  ExpectRefused(DecodeCloud(bytes), kMalformed, "100 points need 1200 bytes, found 12");
  std::vector<uint8_t> compressed = CompressedFile(4);
  const std::string text(compressed.begin(), compressed.end());
  std::string lying = text;
  lying.replace(lying.find("WIDTH 4"), 7, "WIDTH 9");
  lying.replace(lying.find("POINTS 4"), 8, "POINTS 9");
  ExpectRefused(DecodeCloud(Bytes(lying)), kMalformed, "disagrees with the fields");
}

TEST(PcdMalformedTest, HugeGridIsTooLargeBeforeAnyAllocation) {
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(100000, 100000, 10000000000, "binary"))),
                ErrorCode::kTooLarge, "exceeds max_points");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(100000, 100000, 100, "binary"))), ErrorCode::kTooLarge,
                "WIDTH 100000 x HEIGHT 100000 exceeds max_points (4000000)");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(4294967295, 4294967295, 1, "binary"))),
                ErrorCode::kTooLarge, "exceeds max_points");
  std::string overflowing = XyzHeader(1, 1, 1, "ascii") + "1 2 3\n";
  overflowing.replace(overflowing.find("POINTS 1"), 8, "POINTS 99999999999999999999");
  ExpectRefused(DecodeCloud(Bytes(overflowing)), kMalformed, "bad POINTS");
}

TEST(PcdMalformedTest, PointsBeyondAConfiguredLimit) {
  DecodeLimits limits;
  limits.max_points = 10;
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(11, 1, 11, "binary")), limits), ErrorCode::kTooLarge,
                "WIDTH 11 exceeds max_points (10)");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nPOINTS 11\nDATA binary\n"), limits),
                ErrorCode::kTooLarge, "POINTS 11 exceeds max_points (10)");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(5, 3, 1, "binary")), limits), ErrorCode::kTooLarge,
                "WIDTH 5 x HEIGHT 3 exceeds max_points (10)");
}

TEST(PcdMalformedTest, PointDataBeyondMaxBytes) {
  DecodeLimits limits;
  limits.max_bytes = 1000;
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(100, 1, 100, "binary")), limits), ErrorCode::kTooLarge,
                "exceeds max_bytes (1000)");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(100, 1, 100, "binary_compressed")), limits),
                ErrorCode::kTooLarge, "exceeds max_bytes (1000)");
  ExpectRefused(
      DecodeCloud(Bytes(XyzHeader(100, 1, 100, "binary") + std::string(1200, 'x')), limits),
      ErrorCode::kTooLarge, "input of");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z h\nCOUNT 1 1 1 4000000000\nWIDTH 1\nDATA ascii\n")),
                ErrorCode::kTooLarge, "point size");
}

TEST(PcdMalformedTest, CompressedSizeLargerThanTheData) {
  ExpectRefused(DecodeCloud(CompressedWith(2, 1000, 24, std::vector<uint8_t>(20, 0))), kMalformed,
                "compressed size 1000 is larger than the 20 bytes present");
}

TEST(PcdMalformedTest, UncompressedSizeDisagreeingWithTheFields) {
  std::vector<uint8_t> plain;
  AppendFloats(plain, {1, 2, 3, 4, 5, 6});
  const std::vector<uint8_t> compressed = LzfCompress(plain);
  const auto size = static_cast<uint32_t>(compressed.size());
  ASSERT_TRUE(DecodeCloud(CompressedWith(2, size, 24, compressed)).ok());
  ExpectRefused(DecodeCloud(CompressedWith(2, size, 28, compressed)), kMalformed,
                "uncompressed size 28 disagrees with the fields (POINTS x point size = 24 bytes)");
  ExpectRefused(DecodeCloud(CompressedWith(3, size, 36, compressed)), kMalformed,
                "expands to 24 bytes, expected 36");
}

TEST(PcdMalformedTest, CorruptLzfBackReference) {
  // A literal run of 4 bytes, then a reference 100 bytes back.
  std::vector<uint8_t> stream = {0x03, 0, 0, 0x80, 0x3f, 0x20, 99};
  ExpectRefused(DecodeCloud(CompressedWith(2, static_cast<uint32_t>(stream.size()), 24, stream)),
                kMalformed, "back reference before the start");
}

TEST(PcdMalformedTest, MissingXyz) {
  ExpectRefused(DecodeCloud(Bytes("VERSION 0.7\nFIELDS rgba\nSIZE 4\nTYPE U\nCOUNT 1\nWIDTH 1\n"
                                  "HEIGHT 1\nPOINTS 1\nDATA ascii\n5\n")),
                kMalformed, "no x y z fields (FIELDS rgba)");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y\nWIDTH 1\nDATA ascii\n1 2\n")), kMalformed,
                "no x y z fields");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nCOUNT 2 1 1\nWIDTH 1\nDATA ascii\n1 2 3 4\n")),
                kMalformed, "x has COUNT 2");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z x\nWIDTH 1\nDATA ascii\n1 2 3 4\n")), kMalformed,
                "x appears twice");
}

TEST(PcdMalformedTest, InfiniteRefusedPartlyNaNReadAsNoReturn) {
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(3, 1, 3, "ascii") + "1 2 3\n1 inf 3\n1 2 3\n")),
                kMalformed, "point 1 has an infinite coordinate");
  auto partly_nan =
      DecodeCloudWithInfo(Bytes(XyzHeader(3, 1, 3, "ascii") + "1 2 3\n1 2 3\nnan nan 3\n"));
  ASSERT_TRUE(partly_nan.ok()) << partly_nan.status().ToString();
  EXPECT_EQ(partly_nan->info.finite_points, 2u);  // read as no return, with a warning
  EXPECT_TRUE(std::isnan(partly_nan->cloud.points[2].z()));
  ASSERT_EQ(partly_nan->info.warnings.size(), 1u);
  EXPECT_NE(partly_nan->info.warnings[0].find("NaN in some but not all"), std::string::npos);
  std::vector<uint8_t> bytes = Bytes(XyzHeader(2, 1, 2, "binary"));
  AppendFloats(bytes, {1, 2, 3, -std::numeric_limits<float>::infinity(), 0, 0});
  ExpectRefused(DecodeCloud(bytes), kMalformed, "point 1 has an infinite coordinate");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(1, 1, 1, "ascii") + "1e39 0 0\n")), kMalformed,
                "bad number '1e39'");
}

TEST(PcdMalformedTest, NoFinitePoint) {
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(2, 1, 2, "ascii") + "nan nan nan\nnan nan nan\n")),
                kMalformed, "no finite point");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(0, 1, 0, "binary"))), kMalformed, "no finite point");
}

TEST(PcdMalformedTest, BadAsciiNumbers) {
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(2, 1, 2, "ascii") + "1 2 3\n1 abc 3\n")), kMalformed,
                "point 1: bad number 'abc' for field y");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(1, 1, 1, "ascii") + "1 2 3.5.1\n")), kMalformed,
                "bad number '3.5.1'");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(2, 1, 2, "ascii") + "1.5 2.5 3.5\n1 2\n")), kMalformed,
                "point 1: expected 3 values, found 2");
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(1, 1, 1, "ascii") + "1 2 3 4\n")), kMalformed,
                "expected 3 values, found more");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z label\nSIZE 4 4 4 1\nTYPE F F F U\nWIDTH 1\n"
                                  "DATA ascii\n1 2 3 256\n")),
                kMalformed, "bad number '256' for field label (TYPE U SIZE 1)");
}

TEST(PcdMalformedTest, TamperedFieldLines) {
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nSIZE 4 4\nWIDTH 1\nDATA ascii\n1 2 3\n")),
                kMalformed, "SIZE lists 2 values for 3 FIELDS");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nTYPE F F Q\nWIDTH 1\nDATA ascii\n1 2 3\n")),
                kMalformed, "TYPE Q with SIZE 4 is not a PCD type");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nSIZE 4 4 2\nWIDTH 1\nDATA ascii\n1 2 3\n")),
                kMalformed, "field z: TYPE F with SIZE 2");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nCOUNT 1 0 1\nWIDTH 1\nDATA ascii\n1 2 3\n")),
                kMalformed, "field y: bad COUNT '0'");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nWIDTH -1\nDATA ascii\n1 2 3\n")), kMalformed,
                "bad WIDTH");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nWIDTH 1\nWIDTH 1\nDATA ascii\n1 2 3\n")),
                kMalformed, "two WIDTH lines");
  ExpectRefused(DecodeCloud(Bytes("FIELDS x y z\nHEIGHT 1\nDATA ascii\n1 2 3\n")), kMalformed,
                "HEIGHT but no WIDTH");
  ExpectRefused(DecodeCloud(Bytes("VERSION 0.7\nDATA ascii\n1 2 3\n")), kMalformed, "no FIELDS");
}

TEST(PcdMalformedTest, UnsupportedVariants) {
  ExpectRefused(DecodeCloud(Bytes(XyzHeader(1, 1, 1, "binary_lzma") + "xxxx")),
                ErrorCode::kUnsupported, "unknown PCD DATA kind 'binary_lzma'");
  ExpectRefused(DecodeCloud(Bytes("VERSION 0.9\nFIELDS x y z\nWIDTH 1\nDATA ascii\n1 2 3\n")),
                ErrorCode::kUnsupported, "PCD VERSION '0.9'");
  ExpectRefused(DecodeCloud(Bytes("OFF\n3 1 0\n")), ErrorCode::kUnsupported,
                "not a PCD or PLY file");
}

TEST(PcdMalformedTest, HeaderLongerThanTheLimit) {
  std::string header = "VERSION 0.7\n";
  while (header.size() < 70 * 1024) header += "# a long comment line to pad the header out\n";
  header += "FIELDS x y z\nWIDTH 1\nDATA ascii\n1 2 3\n";
  ExpectRefused(DecodeCloud(Bytes(header)), ErrorCode::kTooLarge, "max_header_bytes (65536)");
  DecodeLimits generous;
  generous.max_header_bytes = 128 * 1024;
  EXPECT_TRUE(DecodeCloud(Bytes(header), generous).ok());
}

}  // namespace
}  // namespace affmap
