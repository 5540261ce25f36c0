// The frame's parallel parts (cells, normals, pixel assignment, base transform, feature plugins
// side by side, per-object evidence) split work by rows or items: the result must be the same
// for any thread count, bit for bit.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "cloud_io/cloud_decode.h"
#include "generated_scene.h"
#include "pipeline/view_pipeline.h"
#include "sdk/parallel.h"

namespace affmap {
namespace {

namespace fs = std::filesystem;

/// Segments and describes a view with every parallel part on `threads` threads.
struct ViewResult {
  std::vector<int32_t> point_segment;
  std::vector<Eigen::Vector3f> normals_base;
  Eigen::MatrixXf features;
};

ViewResult RunView(const Cloud& cloud, const Pose& pose, const RobotProfile& profile, int threads) {
  PipelineConfig config;
  config.threads = threads;
  auto extractor = BuiltinFeatureExtractor(config);
  EXPECT_TRUE(extractor.ok()) << extractor.status().ToString();
  auto view = SegmentView(cloud, pose, profile, config, nullptr);
  EXPECT_TRUE(view.ok()) << view.status().ToString();
  auto features = ComputeFeatures(*view, cloud, *extractor, nullptr);
  EXPECT_TRUE(features.ok()) << features.status().ToString();
  return {view->segmentation.point_segment, view->normals_base, *features};
}

bool SameBits(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(Eigen::Vector3f)) == 0;
}

TEST(ThreadCountTest, OneTwoAndFiveThreadsGiveTheSameFrame) {
  const Scene scene = GeneratedScene(4343, "affmap_thread_count_test");
  ASSERT_FALSE(scene.views.empty());
  auto cloud = ReadCloudFile(scene.folder / scene.views[0].file);
  ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
  const Pose& pose = scene.views[0].T_base_sensor;

  const ViewResult one = RunView(*cloud, pose, scene.profile, 1);
  ASSERT_GT(one.features.rows(), 5);
  for (int threads : {2, 5}) {
    const ViewResult many = RunView(*cloud, pose, scene.profile, threads);
    EXPECT_EQ(many.point_segment, one.point_segment) << threads << " threads";
    EXPECT_TRUE(SameBits(many.normals_base, one.normals_base)) << threads << " threads";
    ASSERT_EQ(many.features.rows(), one.features.rows());
    EXPECT_EQ(
        std::memcmp(many.features.data(), one.features.data(), sizeof(float) * one.features.size()),
        0)
        << threads << " threads";
  }
  fs::remove_all(scene.folder.parent_path());
}

TEST(ThreadCountTest, AnExceptionOnAnyThreadReachesTheCaller) {
  for (size_t throwing : {size_t{0}, size_t{3}}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(sdk::ForEachIndex(4, 2,
                                   [&](size_t i) {
                                     ++ran;
                                     if (i == throwing) throw std::runtime_error("item failed");
                                   }),
                 std::runtime_error);
    EXPECT_GE(ran.load(), 1);
  }
  EXPECT_THROW(sdk::ForEachRowBlock(10, 3,
                                    [](int first, int) {
                                      if (first > 0) throw std::bad_alloc();
                                    }),
               std::bad_alloc);
}

}  // namespace
}  // namespace affmap
