// Folders: missing ones are reported and the rest still load; several folders in order.
#include "plugin_test_support.h"

namespace affmap {
namespace {

using testing_plugins::BuiltinPluginDir;
using testing_plugins::InfoFor;
using testing_plugins::TempFolder;
using testing_plugins::TestPlugin;
using testing_plugins::TestPluginDir;

TEST(PluginFolderTest, MissingFolderIsReportedNotFatal) {
  TempFolder temp("affmap_plugin_folder");
  std::string missing = (temp.path() / "no_such_folder").string();
  auto host = PluginHost::LoadFolders({missing, TestPluginDir()});
  ASSERT_NE(host, nullptr);
  ASSERT_FALSE(host->plugins().empty());
  const PluginInfo& first = host->plugins().front();
  EXPECT_EQ(first.path, missing);
  EXPECT_FALSE(first.loaded);
  EXPECT_EQ(first.error, "plugin folder " + missing + " does not exist");
  EXPECT_NE(host->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
}

TEST(PluginFolderTest, AFileIsNotAFolder) {
  std::string file = TestPlugin("readme.txt");
  auto host = PluginHost::LoadFolders({file});
  ASSERT_EQ(host->plugins().size(), 1u);
  EXPECT_EQ(host->plugins()[0].error, "plugin folder " + file + " is not a folder");
}

TEST(PluginFolderTest, NoFoldersAndEmptyFolders) {
  EXPECT_TRUE(PluginHost::LoadFolders({})->plugins().empty());
  TempFolder temp("affmap_plugin_empty");
  EXPECT_TRUE(PluginHost::LoadFolders({temp.path().string()})->plugins().empty());
}

TEST(PluginFolderTest, FoldersLoadInTheGivenOrder) {
  auto host = PluginHost::LoadFolders({TestPluginDir(), BuiltinPluginDir()});
  ASSERT_FALSE(host->plugins().empty());
  EXPECT_EQ(std::filesystem::path(host->plugins().front().path).parent_path(),
            std::filesystem::path(TestPluginDir()));
  EXPECT_EQ(std::filesystem::path(host->plugins().back().path).parent_path(),
            std::filesystem::path(BuiltinPluginDir()));
  EXPECT_NE(host->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
  EXPECT_NE(host->Find(AFFMAP_PLUGIN_FEATURES, "features_paper"), nullptr);
  EXPECT_NE(host->Find(AFFMAP_PLUGIN_CLASSIFIER, "classifier_logreg"), nullptr);
}

TEST(PluginFolderTest, TheSameFolderTwiceLoadsEachPluginOnce) {
  auto host = PluginHost::LoadFolders({TestPluginDir(), TestPluginDir()});
  int loaded = 0;
  int duplicates = 0;
  for (const PluginInfo& info : host->plugins()) {
    if (info.loaded) ++loaded;
    if (info.error.find(": a plugin named good_features is already loaded") != std::string::npos) {
      ++duplicates;
    }
  }
  EXPECT_EQ(loaded, 1);
  EXPECT_EQ(duplicates, 3);  // the copy, then good_features.so and the copy again
  EXPECT_NE(host->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
}

}  // namespace
}  // namespace affmap
