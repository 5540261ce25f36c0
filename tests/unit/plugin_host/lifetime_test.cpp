// The host keeps loaded libraries open while it lives and closes them when destroyed.
#include "plugin_test_support.h"

namespace affmap {
namespace {

using testing_plugins::IsMapped;
using testing_plugins::TestPlugin;
using testing_plugins::TestPluginDir;

TEST(PluginLifetimeTest, DescriptorsWorkWhileTheHostLives) {
  auto host = PluginHost::LoadFolders({TestPluginDir()});
  const affmap_plugin_descriptor* descriptor = host->Find(AFFMAP_PLUGIN_FEATURES, "good_features");
  ASSERT_NE(descriptor, nullptr);
  char text[128] = {};
  affmap_error error{text, sizeof(text)};
  void* instance = descriptor->create("{}", &error);
  ASSERT_NE(instance, nullptr) << text;
  const uint32_t offsets[] = {0, 0, 0};
  affmap_segmented_view view{};
  view.segment_offsets = offsets;
  view.num_segments = 2;
  float out[4] = {0, 0, 0, 0};
  EXPECT_EQ(descriptor->features->compute(instance, &view, out, &error), 0);
  for (float value : out) EXPECT_EQ(value, 1.0f);
  EXPECT_STREQ(descriptor->features->feature_name(instance, 1), "test_beta");
  descriptor->destroy(instance);
}

TEST(PluginLifetimeTest, DestructorClosesTheLibraries) {
  std::string good = TestPlugin("good_features.so");
  ASSERT_FALSE(IsMapped(good));
  auto host = PluginHost::LoadFolders({TestPluginDir()});
  ASSERT_NE(host->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
  EXPECT_TRUE(IsMapped(good));
  host.reset();
  EXPECT_FALSE(IsMapped(good));
}

TEST(PluginLifetimeTest, TwoHostsAtOnceAndInTurn) {
  std::string good = TestPlugin("good_features.so");
  auto first = PluginHost::LoadFolders({TestPluginDir()});
  auto second = PluginHost::LoadFolders({TestPluginDir()});
  EXPECT_NE(first->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
  EXPECT_NE(second->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
  first.reset();
  EXPECT_TRUE(IsMapped(good));
  EXPECT_NE(second->Find(AFFMAP_PLUGIN_FEATURES, "good_features")->features, nullptr);
  second.reset();
  EXPECT_FALSE(IsMapped(good));
  auto third = PluginHost::LoadFolders({TestPluginDir()});
  EXPECT_NE(third->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
}

}  // namespace
}  // namespace affmap
