#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/lzf.h"
#include "cloud_io/pcd_writer.h"
#include "test_util.h"

namespace affmap {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// A 4 x 3 organised cloud with two no-return pixels, colour, labels and normals.
Cloud OrganisedTestCloud() {
  Cloud cloud;
  cloud.width = 4;
  cloud.height = 3;
  for (uint32_t i = 0; i < 12; ++i) {
    const bool no_return = i == 1 || i == 10;
    cloud.points.push_back(no_return ? Eigen::Vector3f(kNaN, kNaN, kNaN)
                                     : Eigen::Vector3f(0.1f * i - 0.3f, -1.0f / (i + 3), 1.5f + i));
    cloud.rgb.push_back(i == 11 ? 0xffffffu : 0x10203u * i);
    cloud.label.push_back(i % 4 == 0 ? 0 : 100000 + i);
    cloud.normals.push_back(Eigen::Vector3f(0.0f, 0.6f, -0.8f) * (i % 2 ? 1.0f : -1.0f));
  }
  return cloud;
}

bool SameFloat(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void ExpectSameCloud(const Cloud& expected, const Cloud& actual) {
  EXPECT_EQ(actual.width, expected.width);
  EXPECT_EQ(actual.height, expected.height);
  ASSERT_EQ(actual.size(), expected.size());
  EXPECT_EQ(actual.rgb, expected.rgb);
  EXPECT_EQ(actual.label, expected.label);
  ASSERT_EQ(actual.normals.size(), expected.normals.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_TRUE(SameFloat(actual.points[i][axis], expected.points[i][axis])) << "point " << i;
      if (expected.has_normals()) {
        EXPECT_TRUE(SameFloat(actual.normals[i][axis], expected.normals[i][axis]))
            << "normal " << i;
      }
    }
  }
}

class PcdRoundTripTest : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(PcdRoundTripTest, OrganisedCloudWithNaNPixelsColourLabelsAndNormals) {
  const Cloud cloud = OrganisedTestCloud();
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(EncodePcd(cloud, GetParam()));
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  ExpectSameCloud(cloud, decoded->cloud);
  EXPECT_EQ(decoded->info.encoding, PcdEncodingName(GetParam()));
  EXPECT_EQ(decoded->info.finite_points, 10u);
  EXPECT_TRUE(decoded->info.warnings.empty());
}

TEST_P(PcdRoundTripTest, UnorganisedXyzOnlyCloud) {
  Cloud cloud;
  for (int i = 0; i < 1000; ++i) cloud.points.emplace_back(std::sin(i * 0.1f), i * 1e-3f, -2.0f);
  cloud.width = 1000;
  Result<Cloud> decoded = DecodeCloud(EncodePcd(cloud, GetParam()));
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  ExpectSameCloud(cloud, *decoded);
  EXPECT_FALSE(decoded->has_rgb());
}

TEST_P(PcdRoundTripTest, WritesAndReadsAFile) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) /
      ("cloud_io_roundtrip_" + std::string(PcdEncodingName(GetParam())) + ".pcd");
  const Cloud cloud = OrganisedTestCloud();
  ASSERT_TRUE(WritePcdFile(path, cloud, GetParam()).ok());
  Result<Cloud> read = ReadCloudFile(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ExpectSameCloud(cloud, *read);
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PcdRoundTripTest,
                         ::testing::Values(PcdEncoding::kAscii, PcdEncoding::kBinary,
                                           PcdEncoding::kBinaryCompressed),
                         [](const auto& info) { return std::string(PcdEncodingName(info.param)); });

TEST(PcdWriterTest, HeaderNamesFieldsAsPclDoes) {
  const std::vector<uint8_t> bytes = EncodePcd(OrganisedTestCloud(), PcdEncoding::kAscii);
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_NE(text.find("\nFIELDS x y z rgb label normal_x normal_y normal_z\n"), std::string::npos);
  EXPECT_NE(text.find("\nTYPE F F F F U F F F\n"), std::string::npos);
  EXPECT_NE(text.find("\nWIDTH 4\nHEIGHT 3\n"), std::string::npos);
  EXPECT_NE(text.find("\nPOINTS 12\nDATA ascii\n"), std::string::npos);
  // ascii rgb is the integer of its bits (PCL's convention); point 1 is a no-return pixel.
  EXPECT_NE(text.find("\nnan nan nan 66051 100001 0 0.6 -0.8\n"), std::string::npos) << text;
}

TEST(PcdWriterTest, BinaryCompressedIsFieldMajorAfterTwoSizes) {
  Cloud cloud;
  cloud.points = {{1, 2, 3}, {4, 5, 6}};
  cloud.width = 2;
  const std::vector<uint8_t> bytes = EncodePcd(cloud, PcdEncoding::kBinaryCompressed);
  const std::string text(bytes.begin(), bytes.end());
  const size_t data = text.find("DATA binary_compressed\n") + 23;
  uint32_t sizes[2];
  std::memcpy(sizes, bytes.data() + data, 8);
  EXPECT_EQ(sizes[1], 24u);
  ASSERT_EQ(data + 8 + sizes[0], bytes.size());
  Result<std::vector<uint8_t>> plain =
      LzfDecompress(std::span(bytes).subspan(data + 8, sizes[0]), sizes[1]);
  ASSERT_TRUE(plain.ok());
  float values[6];
  std::memcpy(values, plain->data(), 24);
  EXPECT_EQ(std::vector<float>(values, values + 6), (std::vector<float>{1, 4, 2, 5, 3, 6}));
}

TEST(PcdWriterTest, RefusesInconsistentClouds) {
  Cloud cloud = OrganisedTestCloud();
  cloud.rgb.pop_back();
  Status status = WritePcdFile(std::filesystem::path(::testing::TempDir()) / "bad.pcd", cloud);
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(status.message().find("11 rgb values for 12 points"), std::string::npos);
  cloud = OrganisedTestCloud();
  cloud.width = 5;
  EXPECT_NE(ValidateCloudShape(cloud).message().find("width 5 x height 3"), std::string::npos);
}

TEST(PcdWriterTest, ReportsUnwritablePaths) {
  Status status = WritePcdFile("/nonexistent-dir/x.pcd", OrganisedTestCloud());
  EXPECT_EQ(status.code(), ErrorCode::kIo);
}

}  // namespace
}  // namespace affmap
