// Whole scenes: determinism, labels that survive scene.json, and render -> write -> read.
#include "synth/generator.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <sstream>

#include "cloud_io/cloud_decode.h"
#include "synth/labelling.h"

namespace affmap::synth {
namespace {
namespace fs = std::filesystem;

/// A fresh temporary folder, removed at the end of the test.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(fs::temp_directory_path() /
              (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
               "_" + std::to_string(reinterpret_cast<uintptr_t>(this)))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

bool SameBits(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::memcmp(a.data(), b.data(), sizeof(float) * 3) == 0;
}

TEST(GeneratorTest, SceneNames) {
  EXPECT_EQ(SceneNameForSeed(7), "scene_0007");
  EXPECT_EQ(SceneNameForSeed(12345), "scene_12345");
}

TEST(GeneratorTest, RefusesBadViewCounts) {
  EXPECT_FALSE(GenerateScene(1, 0, RobotProfile{}).ok());
  EXPECT_FALSE(GenerateScene(1, kMaxViews + 1, RobotProfile{}).ok());
  std::ostringstream progress;
  SynthOptions options;
  options.out_dir = "unused";
  options.first_seed = 3;
  options.last_seed = 2;
  EXPECT_EQ(GenerateScenes(options, progress).code(), ErrorCode::kInvalidArgument);
}

TEST(GeneratorTest, SameSeedSameClouds) {
  auto a = GenerateScene(5, 2, RobotProfile{}), b = GenerateScene(5, 2, RobotProfile{});
  ASSERT_TRUE(a.ok() && b.ok());
  auto clouds_a = RenderViews(*a), clouds_b = RenderViews(*b);
  ASSERT_TRUE(clouds_a.ok() && clouds_b.ok());
  ASSERT_EQ(clouds_a->size(), 2u);
  for (size_t view = 0; view < 2; ++view) {
    const Cloud &ca = (*clouds_a)[view], &cb = (*clouds_b)[view];
    ASSERT_EQ(ca.size(), cb.size());
    EXPECT_EQ(ca.rgb, cb.rgb);
    EXPECT_EQ(ca.label, cb.label);
    for (size_t i = 0; i < ca.size(); ++i) ASSERT_TRUE(SameBits(ca.points[i], cb.points[i])) << i;
  }
  EXPECT_NE((*clouds_a)[0].label, (*clouds_a)[1].label) << "two pans see different pixels";
}

TEST(GeneratorTest, LabelsSurviveSceneJson) {
  TempFolder folder("affmap_synth_json");
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    auto scene = GenerateScene(seed, 2, RobotProfile{});
    ASSERT_TRUE(scene.ok());
    ASSERT_TRUE(SaveScene(*scene, folder.path()).ok());
    auto loaded = LoadScene(folder.path());
    ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
    ASSERT_EQ(loaded->objects.size(), scene->objects.size());
    Scene recomputed = *loaded;
    ComputeLabels(recomputed);
    for (size_t i = 0; i < scene->objects.size(); ++i) {
      EXPECT_EQ(loaded->objects[i].labels, scene->objects[i].labels);
      EXPECT_EQ(recomputed.objects[i].labels, scene->objects[i].labels) << "seed " << seed;
    }
  }
}

TEST(GeneratorTest, RenderWriteReadRoundTrip) {
  TempFolder out("affmap_synth_round_trip");
  SynthOptions options;
  options.out_dir = out.path();
  options.first_seed = options.last_seed = 2;
  std::ostringstream progress;
  ASSERT_TRUE(GenerateScenes(options, progress).ok());
  EXPECT_NE(progress.str().find("scene_0002"), std::string::npos);

  const fs::path folder = out.path() / "scene_0002";
  auto scene = LoadScene(folder);
  ASSERT_TRUE(scene.ok()) << scene.status().ToString();
  ASSERT_EQ(scene->views.size(), 2u);
  auto expected = RenderViews(*GenerateScene(2, 2, RobotProfile{}));
  ASSERT_TRUE(expected.ok());
  for (size_t view = 0; view < scene->views.size(); ++view) {
    auto cloud = ReadCloudFile(folder / scene->views[view].file);
    ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
    const Cloud& want = (*expected)[view];
    ASSERT_EQ(cloud->width, 640u);
    ASSERT_EQ(cloud->height, 480u);
    EXPECT_EQ(cloud->label, want.label);
    EXPECT_EQ(cloud->rgb, want.rgb);
    for (size_t i = 0; i < want.size(); ++i) {
      ASSERT_TRUE(SameBits(cloud->points[i], want.points[i])) << "view " << view << " point " << i;
    }
  }
}

TEST(GeneratorTest, ViewsCountAndProfileAreHonoured) {
  RobotProfile tall;
  tall.name = "tall";
  tall.lift_max_height_m = 2.0;
  tall.lift_max_footprint_m = 2.0;
  auto scene = GenerateScene(4, 3, tall);
  ASSERT_TRUE(scene.ok());
  EXPECT_EQ(scene->views.size(), 3u);
  EXPECT_EQ(scene->views[2].file, "view2.pcd");
  EXPECT_EQ(scene->profile.name, "tall");
}

}  // namespace
}  // namespace affmap::synth
