// The broken test plugins (tests/plugins) are listed as skipped with a reason, and the server
// serves on with the built-in ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "http_util.h"
#include "suite_server.h"
#include "test_clouds.h"

namespace affmap::itest {
namespace {

namespace fs = std::filesystem;

TEST(PluginsTest, BrokenPluginsAreSkippedAndTheServerServes) {
  if (auto missing = MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  const std::string broken = TestPluginDir();
  if (!fs::exists(fs::path(broken) / "abi_major_2.so")) {
    GTEST_SKIP() << "test plugins not built at " << broken << " (target affmap_test_plugins)";
  }
  ServerProcess process;
  ServerOptions options;
  options.plugin_dirs = {BuiltinPluginDir(), broken};
  const StartResult started = process.Start(options);
  ASSERT_TRUE(started.serving) << started.message;
  auto client = process.Client();

  auto res = client->Get("/v1/plugins");
  ASSERT_TRUE(IsJson(res, 200, ""));
  EXPECT_TRUE(MatchesSchema(BodyJson(res), "plugins_list.schema.json"));
  const json plugins = BodyJson(res)["plugins"];
  std::map<std::string, json> by_file;
  for (const auto& p : plugins) by_file[fs::path(p["path"].get<std::string>()).stem().string()] = p;
  for (const char* stem :
       {"abi_major_2", "no_entry", "null_descriptor", "create_fails", "null_vtable", "null_compute",
        "unknown_kind", "bad_manifest", "manifest_mismatch", "manifest_wrong_kind", "not_elf",
        "good_features_copy"}) {
    ASSERT_TRUE(by_file.count(stem)) << stem << " not listed: " << plugins.dump();
    const json& p = by_file[stem];
    EXPECT_EQ(p["status"], "skipped") << p.dump();
    EXPECT_TRUE(p["error"].is_string() && !p["error"].get<std::string>().empty()) << p.dump();
  }
  ASSERT_TRUE(by_file.count("good_features"));
  EXPECT_EQ(by_file["good_features"]["status"], "loaded") << by_file["good_features"].dump();
  EXPECT_TRUE(by_file["good_features"]["error"].is_null());
  EXPECT_FALSE(by_file.count("nested")) << "the host must not scan subfolders";
  EXPECT_FALSE(by_file.count("readme")) << "readme.txt is no plugin";
  int builtin_loaded = 0;
  for (const auto& p : plugins) {
    const fs::path dir = fs::path(p["path"].get<std::string>()).parent_path();
    if (fs::weakly_canonical(dir) == fs::weakly_canonical(BuiltinPluginDir())) {
      EXPECT_EQ(p["status"], "loaded") << p.dump();
      ++builtin_loaded;
    }
  }
  EXPECT_GE(builtin_loaded, 2);
  EXPECT_NE(process.StderrText().find("plugin"), std::string::npos)
      << "stderr does not report the skipped plugins";

  const BoxScene scene;
  EXPECT_TRUE(IsJson(UploadScan(*client, "plugins", BoxScenePcd(scene, PcdEncoding::kBinary),
                                BoxSceneMeta(scene, "p")),
                     201, "scan_created.schema.json"));
  EXPECT_EQ(process.Stop(), 0) << process.StderrText();
}

}  // namespace
}  // namespace affmap::itest
