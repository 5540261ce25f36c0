// Properties of generated layouts: determinism, counts, no interpenetration, support, framing.
#include "synth/layout.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "synth/geometry.h"
#include "synth/labelling.h"
#include "synth/placement.h"

namespace affmap::synth {
namespace {

constexpr uint64_t kSeeds = 25;

bool SameParts(const SceneObject& a, const SceneObject& b) {
  if (a.parts.size() != b.parts.size()) return false;
  for (size_t i = 0; i < a.parts.size(); ++i) {
    const Part &p = a.parts[i], &q = b.parts[i];
    if (p.type != q.type || p.centre_m != q.centre_m || p.size_m != q.size_m ||
        p.yaw_rad != q.yaw_rad || p.radius_m != q.radius_m || p.height_m != q.height_m) {
      return false;
    }
  }
  return true;
}

TEST(LayoutTest, SameSeedSameLayout) {
  const OfficeLayout a = GenerateOfficeLayout(42, 2), b = GenerateOfficeLayout(42, 2);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].object_class, b.objects[i].object_class);
    EXPECT_TRUE(SameParts(a.objects[i], b.objects[i])) << "object " << i;
  }
  EXPECT_EQ(a.rig.pan_rad, b.rig.pan_rad);
  const OfficeLayout c = GenerateOfficeLayout(43, 2);
  EXPECT_FALSE(c.objects.size() == a.objects.size() &&
               SameParts(c.objects.back(), a.objects.back()));
}

TEST(LayoutTest, CountsAndIdsFollowTheRecipe) {
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const OfficeLayout layout = GenerateOfficeLayout(seed, 2);
    std::map<std::string, int> count;
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      EXPECT_EQ(layout.objects[i].id, i + 1);
      ++count[layout.objects[i].object_class];
    }
    EXPECT_EQ(count["floor"], 1);
    EXPECT_GE(count["wall"], 1);
    EXPECT_LE(count["wall"], 3);
    EXPECT_LE(count["table"], 3);
    EXPECT_LE(count["chair"], 4);
    EXPECT_LE(count["box"], 6);
    EXPECT_LE(count["bottle"] + count["can"] + count["mug"] + count["book"], 6);
    EXPECT_EQ(layout.objects.front().object_class, "floor");
  }
}

TEST(LayoutTest, NothingInterpenetratesAndEverythingRests) {
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const OfficeLayout layout = GenerateOfficeLayout(seed, 2);
    const auto& objects = layout.objects;
    const SupportGraph graph = ComputeSupportGraph(objects, 0.02);
    for (size_t a = 0; a < objects.size(); ++a) {
      if (objects[a].is_static) continue;
      EXPECT_FALSE(graph.rests_on[a].empty()) << "seed " << seed << " object " << objects[a].id;
      for (size_t b = 0; b < objects.size(); ++b) {
        if (a == b) continue;
        EXPECT_FALSE(ObjectsOverlap(objects[a], Eigen::Vector3d::Zero(), objects[b]))
            << "seed " << seed << ": " << objects[a].id << " and " << objects[b].id;
      }
    }
  }
}

TEST(LayoutTest, MovableObjectsAreInFrontAndFramed) {
  const Intrinsics intrinsics;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const OfficeLayout layout = GenerateOfficeLayout(seed, 2, intrinsics);
    for (const SceneObject& object : layout.objects) {
      if (object.is_static) continue;
      const double x = ComputeObjectBox(object).footprint.centre_m.x();
      EXPECT_GE(x, kMinFrontM);
      EXPECT_LE(x, kMaxFrontM);
      EXPECT_TRUE(IsFramedByAView(object, layout.T_base_sensor_views, intrinsics));
    }
  }
}

TEST(LayoutTest, PartsShareTheObjectYaw) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    for (const SceneObject& object : GenerateOfficeLayout(seed, 2).objects) {
      for (const Part& part : object.parts) EXPECT_EQ(part.yaw_rad, object.parts[0].yaw_rad);
    }
  }
}

}  // namespace
}  // namespace affmap::synth
