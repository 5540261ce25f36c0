// Each broken test plugin is skipped with its reason, its library closed; the good one loads.
#include <algorithm>

#include "plugin_test_support.h"

namespace affmap {
namespace {

using testing_plugins::InfoFor;
using testing_plugins::IsMapped;
using testing_plugins::TestPlugin;
using testing_plugins::TestPluginDir;

struct Case {
  const char* file;
  const char* reason;  // the whole error after "<file>: " when exact, else a part of it
  bool exact;
};

const Case kBroken[] = {
    {"abi_major_2.so", "ABI 2.0 is not supported by this host (1.0)", true},
    {"abi_minor_newer.so", "ABI 1.1 is not supported by this host (1.0)", true},
    {"no_entry.so", "missing symbol affmap_plugin_v1", true},
    {"null_descriptor.so", "affmap_plugin_v1 returned no descriptor", true},
    {"create_fails.so", "create failed: test plugin refuses to start", true},
    {"null_vtable.so", "feature plugin without a features vtable", true},
    {"null_compute.so", "features vtable has a null function", true},
    {"unknown_kind.so", "unknown plugin kind 7", true},
    {"good_features_copy.so", "a plugin named good_features is already loaded (from ", false},
    {"bad_manifest.so", "bad_manifest.plugin.json: not valid JSON", false},
    {"manifest_mismatch.so",
     "manifest name \"someone_else\" differs from the plugin's \"manifest_mismatch\"", true},
    {"manifest_wrong_kind.so",
     "manifest kind \"classifier\" differs from the plugin's \"features\"", true},
    {"not_elf.so", "cannot load: ", false},
};

class BrokenPluginsTest : public ::testing::Test {
 protected:
  void SetUp() override { host_ = PluginHost::LoadFolders({TestPluginDir()}); }
  std::unique_ptr<PluginHost> host_;
};

TEST_F(BrokenPluginsTest, EachBrokenOneIsSkippedWithItsReason) {
  for (const Case& broken : kBroken) {
    SCOPED_TRACE(broken.file);
    const PluginInfo* info = InfoFor(*host_, broken.file);
    ASSERT_NE(info, nullptr);
    EXPECT_FALSE(info->loaded);
    std::string prefix = std::string(broken.file) + ": ";
    ASSERT_EQ(info->error.rfind(prefix, 0), 0u) << info->error;
    std::string reason = info->error.substr(prefix.size());
    if (broken.exact) {
      EXPECT_EQ(reason, broken.reason);
    } else {
      EXPECT_NE(reason.find(broken.reason), std::string::npos) << reason;
    }
  }
}

TEST_F(BrokenPluginsTest, TheGoodOneLoads) {
  const PluginInfo* info = InfoFor(*host_, "good_features.so");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(info->loaded) << info->error;
  EXPECT_EQ(info->error, "");
  EXPECT_EQ(info->name, "good_features");
  EXPECT_EQ(info->kind, "features");
  EXPECT_EQ(info->version, "0.1.0");
  EXPECT_EQ(info->abi, "1.0");
  EXPECT_NE(info->manifest_json.find("\"good_features.so\""), std::string::npos);
  EXPECT_EQ(info->feature_names, (std::vector<std::string>{"test_alpha", "test_beta"}));
  size_t loaded = std::count_if(host_->plugins().begin(), host_->plugins().end(),
                                [](const PluginInfo& plugin) { return plugin.loaded; });
  EXPECT_EQ(loaded, 1u);
}

TEST_F(BrokenPluginsTest, WhatIsKnownOfSkippedOnesIsKept) {
  const PluginInfo* abi = InfoFor(*host_, "abi_major_2.so");
  ASSERT_NE(abi, nullptr);
  EXPECT_EQ(abi->abi, "2.0");
  const PluginInfo* null_vtable = InfoFor(*host_, "null_vtable.so");
  ASSERT_NE(null_vtable, nullptr);
  EXPECT_EQ(null_vtable->name, "null_vtable");
  EXPECT_EQ(null_vtable->kind, "features");
  EXPECT_EQ(null_vtable->version, "0.1.0");
  const PluginInfo* mismatch = InfoFor(*host_, "manifest_mismatch.so");
  ASSERT_NE(mismatch, nullptr);
  EXPECT_NE(mismatch->manifest_json.find("someone_else"), std::string::npos);
  const PluginInfo* bad_manifest = InfoFor(*host_, "bad_manifest.so");
  ASSERT_NE(bad_manifest, nullptr);
  EXPECT_NE(bad_manifest->manifest_json, "");
}

TEST_F(BrokenPluginsTest, OnlyLibrariesDirectlyInTheFolderInNameOrder) {
  EXPECT_EQ(InfoFor(*host_, "nested.so"), nullptr);
  EXPECT_EQ(InfoFor(*host_, "readme.txt"), nullptr);
  EXPECT_EQ(InfoFor(*host_, "good_features.plugin.json"), nullptr);
  ASSERT_EQ(host_->plugins().size(), std::size(kBroken) + 1);
  std::vector<std::string> names;
  for (const PluginInfo& info : host_->plugins()) {
    names.push_back(std::filesystem::path(info.path).filename().string());
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST_F(BrokenPluginsTest, SkippedLibrariesAreClosed) {
  EXPECT_TRUE(IsMapped(TestPlugin("good_features.so")));
  for (const Case& broken : kBroken) {
    SCOPED_TRACE(broken.file);
    EXPECT_FALSE(IsMapped(TestPlugin(broken.file)));
  }
}

TEST_F(BrokenPluginsTest, FindSeesOnlyTheGoodOne) {
  EXPECT_NE(host_->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
  EXPECT_EQ(host_->Find(AFFMAP_PLUGIN_CLASSIFIER, "good_features"), nullptr);
  EXPECT_EQ(host_->Find(AFFMAP_PLUGIN_FEATURES, "create_fails"), nullptr);
  EXPECT_EQ(host_->Find(AFFMAP_PLUGIN_FEATURES, "null_vtable"), nullptr);
  EXPECT_EQ(host_->Find(AFFMAP_PLUGIN_FEATURES, ""), nullptr);
}

}  // namespace
}  // namespace affmap
