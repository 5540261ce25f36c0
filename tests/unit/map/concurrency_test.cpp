// Queries, exports and inserts from several threads at once. Run under ThreadSanitizer to
// catch races (-fsanitize=thread); here it checks that the end result is the sequential one.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "map_test_util.h"

namespace affmap {
namespace {

using State = OccupancyAnswer::State;

/// Scene 0 is a room view (enough end voxels to be ray cast on 2 threads), the others walls
/// 40 m apart: the scans touch disjoint space, so the end result does not depend on the order
/// in which they are applied.
struct Scene {
  Eigen::Vector3f origin;
  std::vector<Eigen::Vector3f> points;
};

Scene SceneNumber(int i) {
  Scene scene;
  scene.origin = Eigen::Vector3f(40.0f * i, 0, 0);
  scene.points = i == 0 ? test::RoomView() : test::Wall(2.02f + 0.3f * i, 0.6f, 0.01f);
  for (Eigen::Vector3f& p : scene.points) p += scene.origin;
  return scene;
}

TEST(Concurrency, QueriesDuringInsertsAndTheSameEndResult) {
  constexpr int kWriters = 2;
  constexpr int kScansPerWriter = 4;
  auto map = test::NewMap();
  std::atomic<bool> writing{true};
  std::atomic<size_t> queries{0};
  std::vector<std::jthread> readers;
  for (int r = 0; r < 2; ++r) {
    readers.emplace_back([&, r] {
      while (writing.load()) {
        for (int i = 0; i < kWriters; ++i) {
          const Eigen::Vector3f origin(40.0f * i, 0, 0);
          EXPECT_NE(map->Query(origin + Eigen::Vector3f(0, 0, 1)).state, State::kOccupied);
        }
        if (r == 0) {
          EXPECT_FALSE(map->WriteBinary().empty());
        } else {
          map->OccupiedVoxels(1000);
          map->NumLeaves();
          map->NumNodes();
        }
        queries.fetch_add(1);
      }
    });
  }
  {
    std::vector<std::jthread> writers;
    for (int w = 0; w < kWriters; ++w) {
      writers.emplace_back([&, w] {
        const Scene scene = SceneNumber(w);
        for (int s = 0; s < kScansPerWriter; ++s) {
          auto used = map->InsertScan(scene.points, scene.origin);
          EXPECT_TRUE(used.ok());
        }
      });
    }
  }
  writing.store(false);
  readers.clear();
  EXPECT_GT(queries.load(), 0u);

  auto sequential = test::NewMap();
  for (int w = 0; w < kWriters; ++w) {
    const Scene scene = SceneNumber(w);
    for (int s = 0; s < kScansPerWriter; ++s) {
      ASSERT_TRUE(sequential->InsertScan(scene.points, scene.origin).ok());
    }
  }
  EXPECT_EQ(map->WriteBinary(), sequential->WriteBinary());
  EXPECT_EQ(map->NumLeaves(), sequential->NumLeaves());
  for (int w = 0; w < kWriters; ++w) {
    const Scene scene = SceneNumber(w);
    for (const Eigen::Vector3f& p : {scene.points[1], scene.points[778], scene.origin}) {
      const OccupancyAnswer a = map->Query(p), b = sequential->Query(p);
      EXPECT_EQ(a.state, b.state);
      EXPECT_EQ(a.probability, b.probability);
    }
  }
}

TEST(Concurrency, ClearDuringInserts) {
  auto map = test::NewMap();
  const Scene scene = SceneNumber(1);
  {
    std::jthread writer([&] {
      for (int s = 0; s < 5; ++s) EXPECT_TRUE(map->InsertScan(scene.points, scene.origin).ok());
    });
    for (int c = 0; c < 5; ++c) map->Clear();
  }
  ASSERT_TRUE(map->InsertScan(scene.points, scene.origin).ok());
  EXPECT_EQ(map->Query(scene.points[0]).state, State::kOccupied);
}

}  // namespace
}  // namespace affmap
