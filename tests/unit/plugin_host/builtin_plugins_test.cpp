// The four plugins the build makes load, with their manifests and feature names.
#include <nlohmann/json.hpp>

#include "plugin_test_support.h"

namespace affmap {
namespace {

using testing_plugins::BuiltinPluginDir;
using testing_plugins::InfoFor;

struct Expected {
  const char* name;
  const char* kind;
  affmap_plugin_kind kind_value;
};

const Expected kBuiltins[] = {
    {"features_paper", "features", AFFMAP_PLUGIN_FEATURES},
    {"features_color", "features", AFFMAP_PLUGIN_FEATURES},
    {"features_context", "features", AFFMAP_PLUGIN_FEATURES},
    {"classifier_logreg", "classifier", AFFMAP_PLUGIN_CLASSIFIER},
};

TEST(BuiltinPluginsTest, AllFourLoadWithManifests) {
  auto host = PluginHost::LoadFolders({BuiltinPluginDir()});
  ASSERT_NE(host, nullptr);
  for (const Expected& expected : kBuiltins) {
    SCOPED_TRACE(expected.name);
    const PluginInfo* info = InfoFor(*host, std::string(expected.name) + ".so");
    ASSERT_NE(info, nullptr) << "no " << expected.name << ".so in " << BuiltinPluginDir();
    EXPECT_TRUE(info->loaded) << info->error;
    EXPECT_EQ(info->error, "");
    EXPECT_EQ(info->name, expected.name);
    EXPECT_EQ(info->kind, expected.kind);
    EXPECT_EQ(info->abi, "1.0");
    EXPECT_FALSE(info->version.empty());

    nlohmann::json manifest = nlohmann::json::parse(info->manifest_json, nullptr, false);
    ASSERT_TRUE(manifest.is_object()) << "manifest: '" << info->manifest_json << "'";
    EXPECT_EQ(manifest.value("name", ""), expected.name);
    EXPECT_EQ(manifest.value("kind", ""), expected.kind);
    EXPECT_EQ(manifest.value("version", ""), info->version);
    EXPECT_EQ(manifest.value("abi", ""), "1.0");
    EXPECT_EQ(manifest.value("library", ""), std::string(expected.name) + ".so");
    EXPECT_FALSE(manifest.value("description", "").empty());

    const affmap_plugin_descriptor* descriptor = host->Find(expected.kind_value, expected.name);
    ASSERT_NE(descriptor, nullptr);
    EXPECT_STREQ(descriptor->name, expected.name);
    if (expected.kind_value == AFFMAP_PLUGIN_FEATURES) {
      EXPECT_GT(info->feature_names.size(), 0u);
      for (const std::string& name : info->feature_names) EXPECT_FALSE(name.empty());
    } else {
      EXPECT_TRUE(info->feature_names.empty());
      EXPECT_NE(descriptor->classifier, nullptr);
    }
  }
}

TEST(BuiltinPluginsTest, FindChecksTheKind) {
  auto host = PluginHost::LoadFolders({BuiltinPluginDir()});
  EXPECT_EQ(host->Find(AFFMAP_PLUGIN_CLASSIFIER, "features_paper"), nullptr);
  EXPECT_EQ(host->Find(AFFMAP_PLUGIN_FEATURES, "classifier_logreg"), nullptr);
  EXPECT_EQ(host->Find(AFFMAP_PLUGIN_FEATURES, "no_such_plugin"), nullptr);
  EXPECT_NE(host->Find(AFFMAP_PLUGIN_CLASSIFIER, "classifier_logreg"), nullptr);
}

TEST(BuiltinPluginsTest, FeatureNamesMatchANewInstance) {
  auto host = PluginHost::LoadFolders({BuiltinPluginDir()});
  const PluginInfo* info = InfoFor(*host, "features_paper.so");
  ASSERT_NE(info, nullptr);
  const affmap_plugin_descriptor* descriptor = host->Find(AFFMAP_PLUGIN_FEATURES, "features_paper");
  ASSERT_NE(descriptor, nullptr);
  char text[256] = {};
  affmap_error error{text, sizeof(text)};
  void* instance = descriptor->create("{}", &error);
  ASSERT_NE(instance, nullptr) << text;
  ASSERT_EQ(descriptor->features->num_features(instance), info->feature_names.size());
  for (size_t i = 0; i < info->feature_names.size(); ++i) {
    EXPECT_EQ(info->feature_names[i], descriptor->features->feature_name(instance, i));
  }
  descriptor->destroy(instance);
}

}  // namespace
}  // namespace affmap
