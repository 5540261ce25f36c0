// PCD headers of every shape the format allows: field order, types, sizes, counts, versions.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/lzf.h"
#include "test_util.h"

namespace affmap {
namespace {

using test::Append;
using test::AppendValue;
using test::Bytes;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Fields in an unusual order with mixed types, PCL "_" padding (COUNT 3) and an unknown field.
constexpr std::string_view kMixedFieldsHeader =
    "VERSION .7\nFIELDS label z _ x curvature y rgba\nSIZE 2 8 1 4 4 4 4\nTYPE U F U F F F U\n"
    "COUNT 1 1 3 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n";

void ExpectMixedFieldsCloud(const Result<DecodedCloud>& decoded) {
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  const Cloud& cloud = decoded->cloud;
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3f(-1.25f, 0.5f, 2.5f));
  EXPECT_TRUE(std::isnan(cloud.points[1].x()) && std::isnan(cloud.points[1].z()));
  EXPECT_EQ(cloud.rgb, (std::vector<uint32_t>{0x112233, 0xffffff}));  // alpha dropped
  EXPECT_EQ(cloud.label, (std::vector<uint32_t>{7, 65535}));
  EXPECT_FALSE(cloud.has_normals());
  EXPECT_EQ(decoded->info.finite_points, 1u);
  ASSERT_EQ(decoded->info.fields.size(), 7u);
  EXPECT_FALSE(decoded->info.fields[2].used);  // _
  EXPECT_FALSE(decoded->info.fields[4].used);  // curvature
  EXPECT_TRUE(decoded->info.fields[6].used);   // rgba
}

TEST(PcdFieldsTest, ReadsMixedFieldsFromBinary) {
  std::vector<uint8_t> bytes = Bytes(std::string(kMixedFieldsHeader) + "DATA binary\n");
  const uint8_t padding[3] = {9, 9, 9};
  AppendValue<uint16_t>(bytes, 7);
  AppendValue<double>(bytes, 2.5);
  bytes.insert(bytes.end(), padding, padding + 3);
  AppendValue<float>(bytes, -1.25f);
  AppendValue<float>(bytes, 0.1f);
  AppendValue<float>(bytes, 0.5f);
  AppendValue<uint32_t>(bytes, 0x80112233);
  AppendValue<uint16_t>(bytes, 65535);
  AppendValue<double>(bytes, std::nan(""));
  bytes.insert(bytes.end(), padding, padding + 3);
  for (float value : {kNaN, 0.0f, kNaN}) AppendValue<float>(bytes, value);
  AppendValue<uint32_t>(bytes, 0xffffffff);
  ExpectMixedFieldsCloud(DecodeCloudWithInfo(bytes));
}

TEST(PcdFieldsTest, ReadsMixedFieldsFromBinaryCompressedWithoutPadding) {
  // Field after field, as PCL writes it; "_" padding is not stored.
  std::vector<uint8_t> plain;
  for (uint16_t label : {7, 65535}) AppendValue<uint16_t>(plain, label);
  for (double z : {2.5, std::nan("")}) AppendValue<double>(plain, z);
  for (float x : {-1.25f, kNaN}) AppendValue<float>(plain, x);
  for (float curvature : {0.1f, 0.0f}) AppendValue<float>(plain, curvature);
  for (float y : {0.5f, kNaN}) AppendValue<float>(plain, y);
  for (uint32_t rgba : {0x80112233u, 0xffffffffu}) AppendValue<uint32_t>(plain, rgba);
  const std::vector<uint8_t> compressed = LzfCompress(plain);
  std::vector<uint8_t> bytes = Bytes(std::string(kMixedFieldsHeader) + "DATA binary_compressed\n");
  AppendValue<uint32_t>(bytes, static_cast<uint32_t>(compressed.size()));
  AppendValue<uint32_t>(bytes, static_cast<uint32_t>(plain.size()));
  bytes.insert(bytes.end(), compressed.begin(), compressed.end());
  ExpectMixedFieldsCloud(DecodeCloudWithInfo(bytes));
}

TEST(PcdFieldsTest, ReadsMixedFieldsFromAscii) {
  const std::string text = std::string(kMixedFieldsHeader) +
                           "DATA ascii\n7 2.5 9 9 9 -1.25 0.1 0.5 2148606515\n"
                           "65535 nan 0 0 0 nan 0 NaN 4294967295\n";
  ExpectMixedFieldsCloud(DecodeCloudWithInfo(Bytes(text)));
}

std::string FloatText(uint32_t bits) {
  char text[32];
  auto end = std::to_chars(text, text + 32, std::bit_cast<float>(bits)).ptr;
  return std::string(text, end);
}

TEST(PcdFieldsTest, AsciiFloatRgbMayBeBitsOrAPunnedFloat) {
  const std::string text =
      "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\n"
      "WIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3 16711680\n4 5 6 " +
      FloatText(0x0000ff00) + "\n";
  Result<Cloud> cloud = DecodeCloud(Bytes(text));
  ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
  EXPECT_EQ(cloud->rgb, (std::vector<uint32_t>{0xff0000, 0x00ff00}));
}

TEST(PcdFieldsTest, BinaryRgbAsFloatOrUnsigned) {
  for (char type : {'F', 'U'}) {
    std::vector<uint8_t> bytes =
        Bytes(std::string("VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\n") + "TYPE F F F " + type +
              "\nWIDTH 1\nPOINTS 1\nDATA binary\n");
    test::AppendFloats(bytes, {1, 2, 3});
    AppendValue<uint32_t>(bytes, 0x00abcdef);
    Result<Cloud> cloud = DecodeCloud(bytes);
    ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
    EXPECT_EQ(cloud->rgb, std::vector<uint32_t>{0xabcdef}) << type;
  }
}

TEST(PcdFieldsTest, PrefersRgbOverRgbaAndSkipsEightByteColour) {
  Result<DecodedCloud> both = DecodeCloudWithInfo(
      Bytes("FIELDS x y z rgba rgb\nSIZE 4 4 4 4 4\nTYPE F F F U U\nWIDTH 1\nDATA ascii\n"
            "1 2 3 255 65280\n"));
  ASSERT_TRUE(both.ok()) << both.status().ToString();
  EXPECT_EQ(both->cloud.rgb, std::vector<uint32_t>{65280});
  Result<DecodedCloud> wide = DecodeCloudWithInfo(
      Bytes("FIELDS x y z rgb\nSIZE 4 4 4 8\nTYPE F F F F\nWIDTH 1\nDATA ascii\n1 2 3 0.5\n"));
  ASSERT_TRUE(wide.ok()) << wide.status().ToString();
  EXPECT_FALSE(wide->cloud.has_rgb());
  ASSERT_FALSE(wide->info.warnings.empty());
  EXPECT_NE(wide->info.warnings.back().find("rgb skipped"), std::string::npos);
}

TEST(PcdFieldsTest, LabelsOfAnyIntegerTypeNegativeOnesReadAsNone) {
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(
      Bytes("FIELDS x y z label\nSIZE 4 4 4 1\nTYPE F F F I\nWIDTH 3\nDATA ascii\n"
            "0 0 1 5\n0 0 2 -1\n0 0 3 127\n"));
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->cloud.label, (std::vector<uint32_t>{5, 0, 127}));
  EXPECT_NE(decoded->info.warnings.back().find("1 labels negative"), std::string::npos);
  Result<Cloud> wide = DecodeCloud(Bytes(
      "FIELDS x y z label\nSIZE 4 4 4 8\nTYPE F F F U\nWIDTH 1\nDATA ascii\n0 0 1 4000000000\n"));
  ASSERT_TRUE(wide.ok()) << wide.status().ToString();
  EXPECT_EQ(wide->label, std::vector<uint32_t>{4000000000u});
  // Beyond uint32 (the fuzzer's find: a cast out of range is undefined behaviour).
  Result<DecodedCloud> beyond = DecodeCloudWithInfo(
      Bytes("FIELDS x y z label\nSIZE 4 4 4 8\nTYPE F F F U\nWIDTH 1\nDATA ascii\n"
            "0 0 1 13553200000000000000\n"));
  ASSERT_TRUE(beyond.ok()) << beyond.status().ToString();
  EXPECT_EQ(beyond->cloud.label, std::vector<uint32_t>{0u});
  ASSERT_FALSE(beyond->info.warnings.empty());
  EXPECT_NE(beyond->info.warnings.back().find("1 labels negative or over 4294967295 read as 0"),
            std::string::npos);
}

TEST(PcdFieldsTest, DoubleAndIntegerCoordinates) {
  std::vector<uint8_t> bytes =
      Bytes("FIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA binary\n");
  for (double v : {0.125, -3.5, 1e3}) AppendValue<double>(bytes, v);
  Result<Cloud> doubles = DecodeCloud(bytes);
  ASSERT_TRUE(doubles.ok()) << doubles.status().ToString();
  EXPECT_EQ(doubles->points[0], Eigen::Vector3f(0.125f, -3.5f, 1000.0f));
  Result<Cloud> shorts = DecodeCloud(
      Bytes("FIELDS x y z\nSIZE 2 2 2\nTYPE I I I\nWIDTH 1\nDATA ascii\n-7 8 -32768\n"));
  ASSERT_TRUE(shorts.ok()) << shorts.status().ToString();
  EXPECT_EQ(shorts->points[0], Eigen::Vector3f(-7, 8, -32768));
}

TEST(PcdFieldsTest, NormalsNeedAllThreeAndCountAboveOneIsSkipped) {
  Result<DecodedCloud> partial = DecodeCloudWithInfo(
      Bytes("FIELDS x y z normal_x histogram\nSIZE 4 4 4 4 4\nTYPE F F F F F\nCOUNT 1 1 1 1 3\n"
            "WIDTH 1\nDATA ascii\n1 2 3 0.5 7 8 9\n"));
  ASSERT_TRUE(partial.ok()) << partial.status().ToString();
  EXPECT_FALSE(partial->cloud.has_normals());
  EXPECT_EQ(partial->cloud.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_FALSE(partial->info.fields[4].used);
  EXPECT_EQ(partial->info.fields[4].count, 3u);
}

TEST(PcdFieldsTest, ColumnBecomesAnUnorganisedRowAndGridsStayOrganised) {
  Result<DecodedCloud> column =
      DecodeCloudWithInfo(Bytes(test::XyzHeader(1, 3, 3, "ascii") + "0 0 1\n0 0 2\n0 0 3\n"));
  ASSERT_TRUE(column.ok()) << column.status().ToString();
  EXPECT_EQ(column->cloud.width, 3u);
  EXPECT_EQ(column->cloud.height, 1u);
  EXPECT_FALSE(column->cloud.organised());
  EXPECT_NE(column->info.warnings.front().find("column"), std::string::npos);
  Result<Cloud> grid =
      DecodeCloud(Bytes(test::XyzHeader(2, 2, 4, "ascii") + "0 0 1\nnan nan nan\n0 0 3\n0 0 4\n"));
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  EXPECT_EQ(grid->width, 2u);
  EXPECT_EQ(grid->height, 2u);
  EXPECT_TRUE(std::isnan(grid->points[1].y()));
}

TEST(PcdFieldsTest, OldVersionsWithoutViewpointCountOrShape) {
  Result<DecodedCloud> old = DecodeCloudWithInfo(
      Bytes("# .PCD v.5 - Point Cloud Data file format\nVERSION .5\nCOLUMNS x y z\n"
            "SIZE 4 4 4\nTYPE F F F\nPOINTS 2\nDATA ascii\n0.5 0.25 1\n+1 -2 3e-1\n"));
  ASSERT_TRUE(old.ok()) << old.status().ToString();
  EXPECT_EQ(old->info.version, ".5");
  EXPECT_EQ(old->cloud.width, 2u);
  EXPECT_EQ(old->cloud.points[1], Eigen::Vector3f(1, -2, 0.3f));
  for (const char* version : {".6", "0.6", "0.5"}) {
    EXPECT_TRUE(DecodeCloud(Bytes(std::string("VERSION ") + version +
                                  "\nFIELDS x y z\nWIDTH 1\nDATA ascii\n1 2 3\n"))
                    .ok())
        << version;
  }
}

TEST(PcdFieldsTest, CommentsBlankLinesAndCrlf) {
  Result<Cloud> cloud = DecodeCloud(
      Bytes("# comment\r\n\r\nVERSION 0.7\r\n# another\r\nFIELDS x y z\r\nSIZE 4 4 4\r\n"
            "TYPE F F F\r\nCOUNT 1 1 1\r\nWIDTH 2\r\nHEIGHT 1\r\nPOINTS 2\r\nDATA ascii\r\n"
            "1 2 3\r\n\r\n4\t5  6\r\n"));
  ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
  EXPECT_EQ(cloud->points[1], Eigen::Vector3f(4, 5, 6));
}

TEST(PcdFieldsTest, DataLineGluedToTheFirstPointAndExtraPoints) {
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(
      Bytes("VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
            "POINTS 2\nDATA ascii-1.5 0.25 2\n3 4 5\n6 7 8\n"));
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->cloud.size(), 2u);
  EXPECT_EQ(decoded->cloud.points[0], Eigen::Vector3f(-1.5f, 0.25f, 2));
  EXPECT_EQ(decoded->cloud.points[1], Eigen::Vector3f(3, 4, 5));
  ASSERT_EQ(decoded->info.warnings.size(), 2u);
  EXPECT_NE(decoded->info.warnings[0].find("glued"), std::string::npos);
  EXPECT_NE(decoded->info.warnings[1].find("1 more point line(s) than POINTS 2"),
            std::string::npos);
  Result<Cloud> spaced = DecodeCloud(Bytes("FIELDS x y z\nWIDTH 1\nDATA ascii 1 2 3\n"));
  ASSERT_TRUE(spaced.ok()) << spaced.status().ToString();
  EXPECT_EQ(spaced->points[0], Eigen::Vector3f(1, 2, 3));
}

}  // namespace
}  // namespace affmap
