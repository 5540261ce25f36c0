// Every file of ../shared/data/real and ../shared/data/edge-cases: read with the shape and
// valid point counts their READMEs give, or refused with the expected message.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "cloud_io/cloud_decode.h"
#include "test_util.h"

namespace affmap {
namespace {

std::filesystem::path DataFile(const std::string& relative) {
  return test::SharedDataDir() / relative;
}

/// What a file must decode to; finite counts are exact where the README gives them.
struct Expected {
  uint32_t width = 0;
  uint32_t height = 1;
  uint64_t min_finite = 0;
  uint64_t max_finite = 0;
  bool rgb = false;
  bool normals = false;
};

const std::map<std::string, Expected>& ReadableFiles() {
  static const std::map<std::string, Expected> files = {
      {"real/office1.pcd", {640, 480, 254456, 254456, true}},
      {"real/table_scene_mug_stereo_textured.pcd", {640, 480, 209280, 209280, true}},
      {"real/milk_cartoon_all_small_clorox.pcd", {640, 480, 241407, 241407, true}},
      {"real/room_scan1.pcd", {112586, 1, 112586, 112586}},
      {"real/room_scan2.pcd", {112624, 1, 112624, 112624}},
      // README: "about 245-250k each"; "about 271k each".
      {"real/room-views/capture0001.pcd", {640, 480, 240000, 255000}},
      {"real/room-views/capture0002.pcd", {640, 480, 240000, 255000}},
      {"real/room-views/capture0003.pcd", {640, 480, 240000, 255000}},
      {"real/room-views/capture0004.pcd", {640, 480, 240000, 255000}},
      {"real/room-views/capture0005.pcd", {640, 480, 240000, 255000}},
      {"real/static-sequence/frame_20121214T142255.814212.pcd", {640, 480, 266000, 276000, true}},
      {"real/static-sequence/frame_20121214T142256.068683.pcd", {640, 480, 266000, 276000, true}},
      {"real/static-sequence/frame_20121214T142256.332395.pcd", {640, 480, 266000, 276000, true}},
      {"edge-cases/bun4.pcd", {361, 1, 361, 361}},
      {"edge-cases/colored_cloud.pcd", {1000, 1, 1000, 1000, true, true}},
      {"edge-cases/flydracyl.pcd", {6731, 1, 6731, 6731}},
      {"edge-cases/octants.pcd", {8, 1, 8, 8}},
      {"edge-cases/cube.ply", {24, 1, 24, 24}},
      {"edge-cases/test_sample_ascii.ply", {7, 1, 7, 7}},
      {"edge-cases/test_sample_custom.ply", {7, 1, 7, 7}},
      {"edge-cases/test_sample_wrong_format.ply", {2, 1, 2, 2, false, true}},
  };
  return files;
}

const std::map<std::string, std::string>& RefusedFiles() {
  static const std::map<std::string, std::string> files = {
      {"edge-cases/stereo_left.pcd", "no x y z fields (FIELDS rgba)"},
  };
  return files;
}

TEST(SharedDataTest, ReadsEachFileWithItsShapeAndValidPoints) {
  AFFMAP_REQUIRE_SHARED_DATA();
  for (const auto& [name, expected] : ReadableFiles()) {
    SCOPED_TRACE(name);
    Result<CloudInfo> info = InspectCloudFile(DataFile(name));
    ASSERT_TRUE(info.ok()) << info.status().ToString();
    EXPECT_EQ(info->width, expected.width);
    EXPECT_EQ(info->height, expected.height);
    EXPECT_GE(info->finite_points, expected.min_finite);
    EXPECT_LE(info->finite_points, expected.max_finite);
    EXPECT_EQ(info->has_rgb, expected.rgb);
    EXPECT_EQ(info->has_normals, expected.normals);
    EXPECT_FALSE(info->has_label);
  }
}

TEST(SharedDataTest, RefusesFilesWithoutCoordinates) {
  AFFMAP_REQUIRE_SHARED_DATA();
  for (const auto& [name, message] : RefusedFiles()) {
    test::ExpectRefused(ReadCloudFile(DataFile(name)), ErrorCode::kInvalidArgument, message);
  }
}

TEST(SharedDataTest, EveryCloudFileInTheFoldersIsCovered) {
  AFFMAP_REQUIRE_SHARED_DATA();
  std::set<std::string> found;
  for (const char* folder : {"real", "edge-cases"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(DataFile(folder))) {
      const std::string extension = entry.path().extension().string();
      if (extension != ".pcd" && extension != ".ply") continue;
      found.insert(std::filesystem::relative(entry.path(), test::SharedDataDir()).string());
    }
  }
  for (const std::string& name : found) {
    EXPECT_TRUE(ReadableFiles().count(name) || RefusedFiles().count(name))
        << name << " is new: add what it must decode to";
  }
  EXPECT_EQ(found.size(), ReadableFiles().size() + RefusedFiles().size());
}

TEST(SharedDataTest, OfficeCloudKeepsNoReturnPixelsAndColour) {
  AFFMAP_REQUIRE_SHARED_DATA();
  Result<Cloud> cloud = ReadCloudFile(DataFile("real/office1.pcd"));
  ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
  ASSERT_EQ(cloud->size(), 640u * 480u);
  EXPECT_TRUE(cloud->organised());
  EXPECT_EQ(CountFinitePoints(*cloud), 254456u);
  size_t coloured = 0;
  for (size_t i = 0; i < cloud->size(); ++i) {
    ASSERT_LE(cloud->rgb[i], 0xffffffu);
    coloured += IsFinitePoint(cloud->points[i]) && cloud->rgb[i] != 0 ? 1 : 0;
  }
  EXPECT_GT(coloured, 250000u);
  Result<CloudInfo> info = InspectCloudFile(DataFile("real/office1.pcd"));
  ASSERT_TRUE(info.ok());
  EXPECT_NEAR(info->finite_bounds.max.z(), 5.4f, 0.1f);  // "up to 5.4 m deep"
  EXPECT_GT(info->finite_bounds.min.z(), 0.0f);
}

TEST(SharedDataTest, RgbaKeepsTheLow24Bits) {
  AFFMAP_REQUIRE_SHARED_DATA();
  Result<Cloud> cloud = ReadCloudFile(DataFile("real/table_scene_mug_stereo_textured.pcd"));
  ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
  ASSERT_TRUE(cloud->has_rgb());
  for (uint32_t rgb : cloud->rgb) ASSERT_LE(rgb, 0xffffffu);
}

TEST(SharedDataTest, ColouredColumnIsAnUnorganisedRowWithColourAndNormals) {
  AFFMAP_REQUIRE_SHARED_DATA();
  // From memory, as the server receives it.
  std::ifstream file(DataFile("edge-cases/colored_cloud.pcd"), std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                                   std::istreambuf_iterator<char>());
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  const Cloud& cloud = decoded->cloud;
  EXPECT_FALSE(cloud.organised());
  // First point, read off the file: rgb U 0xff6c6d69 keeps 0x6c6d69.
  EXPECT_NEAR(cloud.points[0].x(), -0.85505f, 1e-5f);
  EXPECT_NEAR(cloud.points[0].z(), 1.467f, 1e-5f);
  EXPECT_EQ(cloud.rgb[0], 0x6c6d69u);
  EXPECT_NEAR(cloud.normals[0].x(), 0.69662f, 1e-5f);
  EXPECT_FALSE(decoded->info.fields.back().used);  // curvature
}

TEST(SharedDataTest, FlydracylIsReadDespiteItsGluedDataLine) {
  AFFMAP_REQUIRE_SHARED_DATA();
  Result<CloudInfo> info = InspectCloudFile(DataFile("edge-cases/flydracyl.pcd"));
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info->points, 6731u);
  ASSERT_EQ(info->warnings.size(), 2u);
  EXPECT_NE(info->warnings[0].find("glued"), std::string::npos);
  EXPECT_NE(info->warnings[1].find("1 more point line(s) than POINTS 6731"), std::string::npos);
  Result<Cloud> cloud = ReadCloudFile(DataFile("edge-cases/flydracyl.pcd"));
  ASSERT_TRUE(cloud.ok());
  EXPECT_EQ(cloud->points[0], Eigen::Vector3f(-1.722589f, -0.143634f, -0.216288f));
}

TEST(SharedDataTest, SmallFilesKnownValues) {
  AFFMAP_REQUIRE_SHARED_DATA();
  Result<Cloud> octants = ReadCloudFile(DataFile("edge-cases/octants.pcd"));
  ASSERT_TRUE(octants.ok());
  EXPECT_EQ(octants->points[0], Eigen::Vector3f(-9, -9, -9));
  EXPECT_EQ(octants->points[7], Eigen::Vector3f(9, -3, -3));
  Result<Cloud> wrong_format = ReadCloudFile(DataFile("edge-cases/test_sample_wrong_format.ply"));
  ASSERT_TRUE(wrong_format.ok());
  EXPECT_EQ(wrong_format->points[1], Eigen::Vector3f(0.7236f, -0.52572f, -0.447215f));
  EXPECT_EQ(wrong_format->normals[0], Eigen::Vector3f(0.003695f, 0, -4.16078f));
  Result<CloudInfo> cube = InspectCloudFile(DataFile("edge-cases/cube.ply"));
  ASSERT_TRUE(cube.ok());
  EXPECT_EQ(cube->skipped_elements, std::vector<std::string>{"face (12)"});
  EXPECT_EQ(cube->finite_bounds.min, Eigen::Vector3f(-1, -1, -1));
  EXPECT_EQ(cube->finite_bounds.max, Eigen::Vector3f(1, 1, 1));
  Result<CloudInfo> bun = InspectCloudFile(DataFile("edge-cases/bun4.pcd"));
  ASSERT_TRUE(bun.ok());
  EXPECT_EQ(bun->version, ".5");
  EXPECT_TRUE(bun->viewpoint.empty());
}

}  // namespace
}  // namespace affmap
