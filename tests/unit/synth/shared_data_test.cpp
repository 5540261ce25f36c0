// Recomputing the labels of the shared synthetic-office scenes from their parts must give the
// stored labels.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "core/scene.h"
#include "synth/labelling.h"

namespace affmap::synth {
namespace {

const std::filesystem::path kOfficeDir =
    std::filesystem::path(AFFMAP_SHARED_DATA_DIR) / "synthetic-office";

TEST(SharedDataTest, RecomputedLabelsMatchStoredLabels) {
  if (!std::filesystem::exists(kOfficeDir)) {
    GTEST_SKIP() << "no shared data at " << kOfficeDir;
  }
  auto folders = FindSceneFolders({kOfficeDir});
  ASSERT_TRUE(folders.ok()) << folders.status().ToString();
  int agree = 0, total = 0;
  for (const auto& folder : *folders) {
    auto scene = LoadScene(folder);
    ASSERT_TRUE(scene.ok()) << scene.status().ToString();
    Scene recomputed = *scene;
    ComputeLabels(recomputed);
    for (size_t i = 0; i < scene->objects.size(); ++i) {
      for (int label = 0; label < kNumLabels; ++label) {
        const bool stored = scene->objects[i].labels[label];
        const bool computed = recomputed.objects[i].labels[label];
        ++total;
        if (stored == computed) {
          ++agree;
        } else {
          ADD_FAILURE() << folder.filename() << " object " << scene->objects[i].id << " ("
                        << scene->objects[i].object_class << ") " << kLabelNames[label]
                        << ": stored " << stored << ", computed " << computed;
        }
      }
    }
  }
  std::cout << "label agreement on shared scenes: " << agree << " / " << total << "\n";
  EXPECT_EQ(agree, total);
}

}  // namespace
}  // namespace affmap::synth
