#include "core/scene.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace affmap {
namespace {

namespace fs = std::filesystem;

TEST(SceneTest, SaveThenLoadKeepsViewsObjectsAndProfile) {
  Scene scene;
  scene.name = "round_trip";
  scene.views.push_back({"view0.pcd", Pose{}});
  SceneObject box;
  box.id = 7;
  box.object_class = "box";
  box.labels[kLiftable] = true;
  Part part;
  part.centre_m = {1, 0, 0.2};
  part.size_m = {0.3, 0.3, 0.4};
  part.yaw_rad = 0.5;
  box.parts.push_back(part);
  scene.objects.push_back(box);
  scene.profile.grip_max_width_m = 0.05;

  fs::path folder = fs::temp_directory_path() / "affmap_scene_test";
  fs::create_directories(folder);
  ASSERT_TRUE(SaveScene(scene, folder).ok());
  auto loaded = LoadScene(folder);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  ASSERT_EQ(loaded->views.size(), 1u);
  ASSERT_EQ(loaded->objects.size(), 1u);
  EXPECT_EQ(loaded->objects[0].id, 7u);
  EXPECT_TRUE(loaded->objects[0].labels[kLiftable]);
  EXPECT_FALSE(loaded->objects[0].labels[kGraspable]);
  EXPECT_DOUBLE_EQ(loaded->objects[0].parts[0].yaw_rad, 0.5);
  EXPECT_DOUBLE_EQ(loaded->profile.grip_max_width_m, 0.05);
  fs::remove_all(folder);
}

TEST(SceneTest, MissingFolderIsNotFound) {
  auto loaded = LoadScene("/nonexistent/affmap");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), ErrorCode::kNotFound);
}

TEST(SceneTest, ReadsSharedSyntheticSceneWhenPresent) {
  // Reads ../shared/data/synthetic-office (present beside the checkout in CI).
  fs::path folder = fs::path(AFFMAP_SHARED_DATA_DIR) / "synthetic-office/scene_0001";
  if (!fs::exists(folder)) GTEST_SKIP() << "../shared/data not present";
  auto scene = LoadScene(folder);
  ASSERT_TRUE(scene.ok()) << scene.status().ToString();
  EXPECT_EQ(scene->views.size(), 2u);
  EXPECT_GT(scene->objects.size(), 5u);
  EXPECT_EQ(scene->objects[0].object_class, "floor");
}

}  // namespace
}  // namespace affmap
