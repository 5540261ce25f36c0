// Format detection, files, limits, and the `affmap info` description.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/pcd_writer.h"
#include "test_util.h"

namespace affmap {
namespace {

using test::Bytes;
using test::ExpectRefused;

std::filesystem::path WriteTempFile(const std::string& name, const std::vector<uint8_t>& bytes) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return path;
}

Cloud SmallOrganisedCloud() {
  Cloud cloud;
  cloud.width = 2;
  cloud.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.points = {{-1, 0, 2}, {nan, nan, nan}, {1, 0.5f, 3}, {0, -0.5f, 2.5f}};
  cloud.rgb = {1, 2, 3, 4};
  return cloud;
}

TEST(DecodeTest, DefaultLimits) {
  const DecodeLimits limits;
  EXPECT_EQ(limits.max_points, 4'000'000u);
  EXPECT_EQ(limits.max_bytes, 256ull << 20);
  EXPECT_EQ(limits.max_header_bytes, 64u * 1024);
}

TEST(DecodeTest, DetectsTheFormatByContentNotName) {
  const std::filesystem::path ply_named_pcd =
      WriteTempFile("really_a_ply.pcd", Bytes("ply\nformat ascii 1.0\nelement vertex 1\n"
                                              "property float x\nproperty float y\n"
                                              "property float z\nend_header\n1 2 3\n"));
  Result<CloudInfo> info = InspectCloudFile(ply_named_pcd);
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info->format, CloudFormat::kPly);
  const std::filesystem::path pcd_named_ply =
      WriteTempFile("really_a_pcd.ply", EncodePcd(SmallOrganisedCloud(), PcdEncoding::kBinary));
  info = InspectCloudFile(pcd_named_ply);
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info->format, CloudFormat::kPcd);
}

TEST(DecodeTest, InspectDescribesShapeFieldsAndBounds) {
  Result<CloudInfo> info = InspectCloud(EncodePcd(SmallOrganisedCloud(), PcdEncoding::kAscii));
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info->version, "0.7");
  EXPECT_EQ(info->encoding, "ascii");
  EXPECT_EQ(info->width, 2u);
  EXPECT_EQ(info->height, 2u);
  EXPECT_EQ(info->points, 4u);
  EXPECT_EQ(info->finite_points, 3u);
  EXPECT_EQ(info->finite_bounds.min, Eigen::Vector3f(-1, -0.5f, 2));
  EXPECT_EQ(info->finite_bounds.max, Eigen::Vector3f(1, 0.5f, 3));
  EXPECT_TRUE(info->has_rgb);
  EXPECT_FALSE(info->has_label);
  ASSERT_EQ(info->fields.size(), 4u);
  EXPECT_EQ(info->fields[3].name, "rgb");
  EXPECT_EQ(info->fields[3].type, "F");
  EXPECT_EQ(info->fields[3].size_bytes, 4u);
  EXPECT_EQ(info->fields[3].count, 1u);
}

TEST(DecodeTest, DescribeGivesReadableTextOrARefusalLine) {
  const std::string text = DescribeCloud(EncodePcd(SmallOrganisedCloud(), PcdEncoding::kBinary));
  EXPECT_NE(text.find("format: PCD 0.7, binary\n"), std::string::npos) << text;
  EXPECT_NE(text.find("fields read: x (F 4), y (F 4), z (F 4), rgb (F 4)\n"), std::string::npos);
  EXPECT_NE(text.find("points: 4 (2 x 2, organised), finite: 3 (75.0%)\n"), std::string::npos);
  EXPECT_NE(text.find("x [-1.000, 1.000] y [-0.500, 0.500] z [2.000, 3.000]"), std::string::npos);
  EXPECT_NE(text.find("channels: rgb\n"), std::string::npos);
  const std::string refused = DescribeCloud(Bytes("FIELDS rgba\nWIDTH 1\nDATA ascii\n1\n"));
  EXPECT_EQ(refused.rfind("refused: ", 0), 0u) << refused;
  EXPECT_NE(refused.find("no x y z fields"), std::string::npos);
  EXPECT_EQ(DescribeCloudFile("/nonexistent/cloud.pcd").rfind("refused: not_found", 0), 0u);
}

TEST(DecodeTest, ReadCloudFileErrors) {
  ExpectRefused(ReadCloudFile("/nonexistent/cloud.pcd"), ErrorCode::kNotFound, "no such file");
  ExpectRefused(ReadCloudFile(::testing::TempDir()), ErrorCode::kIo, "not a regular file");
  const std::filesystem::path bad = WriteTempFile("bad_cloud.pcd", Bytes("FIELDS x y\n"));
  ExpectRefused(ReadCloudFile(bad), ErrorCode::kInvalidArgument, "bad_cloud.pcd: ");
}

TEST(DecodeTest, RefusesOversizedFilesBeforeReadingThem) {
  const std::filesystem::path path =
      WriteTempFile("big_cloud.pcd", EncodePcd(SmallOrganisedCloud(), PcdEncoding::kAscii));
  DecodeLimits limits;
  limits.max_bytes = 64;
  ExpectRefused(ReadCloudFile(path, limits), ErrorCode::kTooLarge, "over max_bytes (64)");
  // A file that is all holes: refused by its size, however little of it could be read.
  const std::filesystem::path sparse = std::filesystem::path(::testing::TempDir()) / "sparse.pcd";
  { std::ofstream touch(sparse); }
  std::filesystem::resize_file(sparse, (256ull << 20) + 1);
  ExpectRefused(ReadCloudFile(sparse), ErrorCode::kTooLarge, "over max_bytes");
  std::filesystem::remove(sparse);
}

}  // namespace
}  // namespace affmap
