// `affmap synth` argument handling: usage errors exit 2, a good run writes the scene folders.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/cli/commands.h"

namespace affmap::cli {
namespace {
namespace fs = std::filesystem;

TEST(CmdSynthTest, UsageErrorsExitTwo) {
  EXPECT_EQ(RunSynth({}), 2);
  EXPECT_EQ(RunSynth({"--out", "x"}), 2) << "no seeds";
  EXPECT_EQ(RunSynth({"--seeds", "1-2"}), 2) << "no out";
  EXPECT_EQ(RunSynth({"--out", "x", "--seeds", "5-3"}), 2);
  EXPECT_EQ(RunSynth({"--out", "x", "--seeds", "a-b"}), 2);
  EXPECT_EQ(RunSynth({"--out", "x", "--seeds", "1-2", "--views", "0"}), 2);
  EXPECT_EQ(RunSynth({"--out", "x", "--seeds", "1-2", "--views", "9"}), 2);
  EXPECT_EQ(RunSynth({"--out", "x", "--seeds", "1-2", "--colour"}), 2);
  EXPECT_EQ(RunSynth({"--out", "x", "--seeds", "1-2", "--frobnicate", "1"}), 2);
  EXPECT_EQ(RunSynth({"--out", "x", "--seeds", "1", "--profile", "/no/such/file.json"}), 2);
}

TEST(CmdSynthTest, WritesScenesWithProfile) {
  const fs::path out = fs::temp_directory_path() / "affmap_cmd_synth_test";
  fs::remove_all(out);
  fs::create_directories(out);
  {
    std::ofstream profile(out / "profile.json");
    profile << R"({"robot_profile": {"name": "small", "grip_max_width": 0.05}})";
  }
  const std::string profile_path = (out / "profile.json").string();
  EXPECT_EQ(
      RunSynth({"--out", out.string(), "--seeds", "8", "--views", "1", "--profile", profile_path}),
      0);
  EXPECT_TRUE(fs::exists(out / "scene_0008" / "scene.json"));
  EXPECT_TRUE(fs::exists(out / "scene_0008" / "view0.pcd"));
  EXPECT_FALSE(fs::exists(out / "scene_0008" / "view1.pcd"));
  std::ifstream scene(out / "scene_0008" / "scene.json");
  const std::string text((std::istreambuf_iterator<char>(scene)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"small\""), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace affmap::cli
