// Manifests written into a temp folder beside a copy of the good test plugin.
#include <fstream>

#include "plugin_test_support.h"

namespace affmap {
namespace {

namespace fs = std::filesystem;
using testing_plugins::InfoFor;
using testing_plugins::TempFolder;
using testing_plugins::TestPlugin;

class ManifestTest : public ::testing::Test {
 protected:
  ManifestTest() : temp_("affmap_plugin_manifest") {}

  // Copies the good plugin to <temp>/<stem>.so, with <stem>.plugin.json when text is given.
  void AddPlugin(const std::string& stem, const char* manifest_text) {
    fs::copy_file(TestPlugin("good_features.so"), temp_.path() / (stem + ".so"));
    if (manifest_text == nullptr) return;
    std::ofstream(temp_.path() / (stem + ".plugin.json")) << manifest_text;
  }
  // Loads the temp folder and returns the error of <stem>.so ("" when it loaded).
  std::string ErrorOf(const std::string& stem) {
    host_ = PluginHost::LoadFolders({temp_.path().string()});
    const PluginInfo* info = InfoFor(*host_, stem + ".so");
    if (info == nullptr) return "(not listed)";
    if (info->loaded != info->error.empty()) return "(loaded and error disagree)";
    return info->error;
  }

  TempFolder temp_;
  std::unique_ptr<PluginHost> host_;
};

TEST_F(ManifestTest, NoManifestIsFine) {
  AddPlugin("plain", nullptr);
  EXPECT_EQ(ErrorOf("plain"), "");
  EXPECT_EQ(InfoFor(*host_, "plain.so")->manifest_json, "");
}

TEST_F(ManifestTest, AFullManifestIsRead) {
  const char* text =
      R"({"name": "good_features", "kind": "features", "version": "0.1.0", "abi": "1.0",)"
      R"( "library": "full.so", "description": "a \"quoted\" word", "extra": [1, 2]})";
  AddPlugin("full", text);
  EXPECT_EQ(ErrorOf("full"), "");
  EXPECT_EQ(InfoFor(*host_, "full.so")->manifest_json, text);
}

TEST_F(ManifestTest, APartialManifestIsEnough) {
  AddPlugin("partial", R"({"name": "good_features"})");
  EXPECT_EQ(ErrorOf("partial"), "");
}

TEST_F(ManifestTest, PlainPluginJsonIsNotThisLibrarysManifest) {
  AddPlugin("shared_folder", nullptr);
  std::ofstream(temp_.path() / "plugin.json") << "{broken";
  EXPECT_EQ(ErrorOf("shared_folder"), "");
}

TEST_F(ManifestTest, BrokenManifestsSkipThePlugin) {
  struct Case {
    const char* text;
    const char* reason;
  };
  const Case cases[] = {
      {"", "not valid JSON"},
      {"{\"name\": ", "not valid JSON"},
      {"[1, 2]", "not a JSON object"},
      {R"({"name": 5})", "field \"name\" is not a string"},
      {R"({"version": null})", "field \"version\" is not a string"},
      {R"({"kind": "renderer"})",
       "unknown kind \"renderer\" (expected \"features\" or \"classifier\")"},
      {R"({"library": "other.so"})", "it describes library \"other.so\", not \"broken.so\""},
  };
  for (const Case& broken : cases) {
    SCOPED_TRACE(broken.text);
    TempFolder folder("affmap_plugin_broken_manifest");
    fs::copy_file(TestPlugin("good_features.so"), folder.path() / "broken.so");
    fs::path manifest = folder.path() / "broken.plugin.json";
    std::ofstream(manifest) << broken.text;
    auto host = PluginHost::LoadFolders({folder.path().string()});
    ASSERT_EQ(host->plugins().size(), 1u);
    const PluginInfo& info = host->plugins()[0];
    EXPECT_FALSE(info.loaded);
    EXPECT_EQ(info.error, "broken.so: manifest " + manifest.string() + ": " + broken.reason);
    EXPECT_EQ(host->Find(AFFMAP_PLUGIN_FEATURES, "good_features"), nullptr);
  }
}

TEST_F(ManifestTest, AManifestOfAnotherPluginSkipsIt) {
  AddPlugin("wrong_name", R"({"name": "features_paper", "kind": "features"})");
  EXPECT_EQ(ErrorOf("wrong_name"),
            "wrong_name.so: manifest name \"features_paper\" differs from the plugin's "
            "\"good_features\"");
}

}  // namespace
}  // namespace affmap
