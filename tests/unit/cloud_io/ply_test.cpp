// PLY: ascii and binary known answers, elements in any order, and malformed inputs.
#include <gtest/gtest.h>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/ply_reader.h"
#include "test_util.h"

namespace affmap {
namespace {

using test::Append;
using test::AppendValue;
using test::Bytes;
using test::ExpectRefused;

constexpr ErrorCode kMalformed = ErrorCode::kInvalidArgument;

std::string AsciiPly(int vertices, std::string_view body) {
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + std::string(body);
}

TEST(PlyTest, AsciiWithFacesFirstColourAlphaNormalsAndExtras) {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment made by hand\nobj_info nothing\n"
      "element face 2\nproperty list uchar int vertex_indices\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
      "property float nx\nproperty float ny\nproperty float nz\nproperty double quality\n"
      "end_header\n"
      "3 0 1 2\n4 0 1 2 0\n"
      "0 0 1 255 0 16 128 0 0 1 0.5\n"
      "1.5 -2 3 1 2 3 255 0 1 0 0.25\n"
      "2 2 2 0 0 0 0 1 0 0 1\n";
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(Bytes(text));
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  const Cloud& cloud = decoded->cloud;
  EXPECT_EQ(cloud.width, 3u);
  EXPECT_EQ(cloud.height, 1u);
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(1.5f, -2, 3));
  EXPECT_EQ(cloud.rgb, (std::vector<uint32_t>{0xff0010, 0x010203, 0}));
  ASSERT_TRUE(cloud.has_normals());
  EXPECT_EQ(cloud.normals[2], Eigen::Vector3f(1, 0, 0));
  EXPECT_FALSE(cloud.has_label());
  EXPECT_EQ(decoded->info.format, CloudFormat::kPly);
  EXPECT_EQ(decoded->info.skipped_elements, std::vector<std::string>{"face (2)"});
  EXPECT_FALSE(decoded->info.fields[6].used);   // alpha
  EXPECT_FALSE(decoded->info.fields[10].used);  // quality
}

TEST(PlyTest, BinaryLittleEndianWithFacesFirstAndFloatColour) {
  std::vector<uint8_t> bytes = Bytes(
      "ply\nformat binary_little_endian 1.0\nelement face 1\n"
      "property list uchar int vertex_indices\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nproperty short flags\nproperty float red\n"
      "property float green\nproperty float blue\nend_header\n");
  AppendValue<uint8_t>(bytes, 3);
  for (int32_t index : {0, 1, 0}) AppendValue(bytes, index);
  for (int v = 0; v < 2; ++v) {
    test::AppendFloats(bytes, {0.5f * v, 1.0f, -1.0f});
    AppendValue<int16_t>(bytes, -5);
    test::AppendFloats(bytes, {1.0f, 0.5f, v == 0 ? 0.0f : 2.0f});
  }
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->cloud.points[1], Eigen::Vector3f(0.5f, 1, -1));
  EXPECT_EQ(decoded->cloud.rgb, (std::vector<uint32_t>{0xff8000, 0xff80ff}));  // clamped to 1
  EXPECT_TRUE(decoded->info.warnings.empty());
}

TEST(PlyTest, BinaryBigEndianKnownAnswerWithManyTypes) {
  std::vector<uint8_t> bytes = Bytes(
      "ply\r\nformat binary_big_endian 1.0\r\nelement vertex 2\r\nproperty double x\r\n"
      "property float32 y\r\nproperty int16 z\r\nproperty uint id\r\nproperty char c\r\n"
      "property float nx\r\nproperty float ny\r\nproperty float nz\r\n"
      "property uint8 red\r\nproperty uchar green\r\nproperty uchar blue\r\n"
      "element edge 1\r\nproperty list ushort uint32 vertex_indices\r\nend_header\r\n");
  const bool big = true;
  for (int v = 0; v < 2; ++v) {
    AppendValue<double>(bytes, -1.25 * (v + 1), big);
    AppendValue<float>(bytes, 3.5f, big);
    AppendValue<int16_t>(bytes, v == 0 ? -300 : 7, big);
    AppendValue<uint32_t>(bytes, 0xdeadbeef, big);
    AppendValue<int8_t>(bytes, -1, big);
    for (float n : {0.0f, 0.0f, -1.0f}) AppendValue(bytes, n, big);
    for (uint8_t c : {uint8_t(0x12), uint8_t(0x34), uint8_t(0x56 + v)}) AppendValue(bytes, c, big);
  }
  AppendValue<uint16_t>(bytes, 2, big);
  AppendValue<uint32_t>(bytes, 0, big);
  AppendValue<uint32_t>(bytes, 1, big);
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  const Cloud& cloud = decoded->cloud;
  EXPECT_EQ(cloud.points[0], Eigen::Vector3f(-1.25f, 3.5f, -300));
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(-2.5f, 3.5f, 7));
  EXPECT_EQ(cloud.normals[1], Eigen::Vector3f(0, 0, -1));
  EXPECT_EQ(cloud.rgb, (std::vector<uint32_t>{0x123456, 0x123457}));
  EXPECT_EQ(decoded->info.encoding, "binary_big_endian");
  EXPECT_EQ(decoded->info.skipped_elements, std::vector<std::string>{"edge (1)"});
}

TEST(PlyTest, WrongVertexCounts) {
  ExpectRefused(DecodeCloud(Bytes(AsciiPly(4, "0.25 0.5 1.75\n1 0 1\n2 0 1\n"))), kMalformed,
                "truncated PLY data in element vertex item 3 of 4");
  ExpectRefused(DecodeCloud(Bytes(AsciiPly(9, "0 0 1\n"))), kMalformed,
                "truncated PLY data: 6 bytes cannot hold 9 items of element vertex");
  ExpectRefused(DecodeCloud(Bytes(AsciiPly(2, "0 0 1\n1 0 1\n2 0 1\n"))), kMalformed,
                "more values than the header declares");
  std::vector<uint8_t> binary = Bytes(
      "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n");
  test::AppendFloats(binary, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  ExpectRefused(DecodeCloud(binary), kMalformed, "cannot hold 10 items of element vertex");
}

TEST(PlyTest, TruncatedBinary) {
  std::vector<uint8_t> bytes = Bytes(
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n");
  test::AppendFloats(bytes, {1, 2, 3, 4, 5, 6});
  AppendValue<uint8_t>(bytes, 3);
  AppendValue<int32_t>(bytes, 0);
  ExpectRefused(DecodeCloud(bytes), kMalformed, "truncated PLY data in element face item 0 of 1");
  bytes.resize(bytes.size() - 9);
  ExpectRefused(DecodeCloud(bytes), kMalformed, "truncated PLY data");
  // A list claiming four billion items must fail fast, not loop or allocate.
  std::vector<uint8_t> huge_list = Bytes(
      "ply\nformat binary_little_endian 1.0\nelement face 1\n"
      "property list uint int vertex_indices\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n");
  AppendValue<uint32_t>(huge_list, 0xffffffff);
  test::AppendFloats(huge_list, {1, 2, 3});
  ExpectRefused(DecodeCloud(huge_list), kMalformed, "truncated PLY data in element face");
}

TEST(PlyTest, UnknownPropertyTypeAndBadHeaders) {
  std::string text = AsciiPly(1, "1 2 3\n");
  text.replace(text.find("float y"), 7, "half y");
  ExpectRefused(DecodeCloud(Bytes(text)), kMalformed, "unknown PLY property type 'half'");
  ExpectRefused(DecodeCloud(Bytes("ply\nformat ascii 1.0\nproperty float x\nend_header\n")),
                kMalformed, "property line before any element");
  ExpectRefused(DecodeCloud(Bytes("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n")),
                kMalformed, "no end_header");
  ExpectRefused(DecodeCloud(Bytes("ply\nelement vertex 1\nproperty float x\nend_header\n1\n")),
                kMalformed, "no format line");
  ExpectRefused(DecodeCloud(Bytes("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                  "property float y\nend_header\n1 2\n")),
                kMalformed, "no x y z properties");
  ExpectRefused(DecodeCloud(Bytes("ply\nformat ascii 1.0\nelement face 0\nend_header\n")),
                kMalformed, "no vertex element");
  ExpectRefused(DecodeCloud(Bytes("ply\nformat ascii 1.0\nbogus line\nend_header\n")), kMalformed,
                "unknown PLY header line starting 'bogus'");
}

TEST(PlyTest, UnsupportedFormats) {
  std::string middle = AsciiPly(1, "1 2 3\n");
  middle.replace(middle.find("ascii"), 5, "binary_middle_endian");
  ExpectRefused(DecodeCloud(Bytes(middle)), ErrorCode::kUnsupported,
                "unknown PLY format 'binary_middle_endian'");
  std::string version = AsciiPly(1, "1 2 3\n");
  version.replace(version.find("1.0"), 3, "2.0");
  ExpectRefused(DecodeCloud(Bytes(version)), ErrorCode::kUnsupported, "PLY version '2.0'");
}

TEST(PlyTest, TooManyVertices) {
  ExpectRefused(DecodeCloud(Bytes(AsciiPly(5000000, "1 2 3\n"))), ErrorCode::kTooLarge,
                "PLY vertex count 5000000 exceeds max_points");
}

TEST(PlyTest, BadNumbersInfAndPartialNaN) {
  ExpectRefused(DecodeCloud(Bytes(AsciiPly(2, "1 2 3\n1 x1 3\n"))), kMalformed,
                "bad number 'x1' in element vertex item 1 of 2");
  ExpectRefused(DecodeCloud(Bytes(AsciiPly(2, "1 2 3\n1 inf 3\n"))), kMalformed,
                "point 1 has an infinite coordinate");
  auto partly_nan = DecodeCloudWithInfo(Bytes(AsciiPly(2, "nan 2 3\n1 2 3\n")));
  ASSERT_TRUE(partly_nan.ok()) << partly_nan.status().ToString();
  EXPECT_EQ(partly_nan->info.finite_points, 1u);
  std::string text =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n1 2 3\n-1\n";
  ExpectRefused(DecodeCloud(Bytes(text)), kMalformed, "bad number '-1' in element face item 0");
}

TEST(PlyTest, ExtraPropertiesOfAnyTypeAreSkipped) {
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(
      Bytes("ply\nformat ascii 1.0\nelement vertex 1\nproperty int8 a\nproperty float x\n"
            "property list uint8 float32 b\nproperty float y\nproperty uint16 c\nproperty float z\n"
            "end_header\n-3 1 2 0.5 0.5 2 65535 3\n"));
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->cloud.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_FALSE(decoded->cloud.has_rgb());
  EXPECT_EQ(decoded->info.fields[2].type, "list float32");
}

}  // namespace
}  // namespace affmap
