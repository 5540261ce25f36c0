// A scene the project's own generator makes for one seed, written to a temporary folder and
// read back: what the pipeline tests run on without ../shared.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "core/scene.h"
#include "synth/generator.h"

namespace affmap {

/// Generates scene `seed`, labelled for `profile`, into the temporary folder `folder_name`
/// (replacing it) and loads it; a test failure and an empty scene when either step fails.
inline Scene GeneratedScene(uint64_t seed, const std::string& folder_name,
                            const RobotProfile& profile = RobotProfile{}) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / folder_name;
  std::filesystem::remove_all(out);
  synth::SynthOptions options;
  options.out_dir = out;
  options.first_seed = options.last_seed = seed;
  options.profile = profile;
  std::ostringstream progress;
  const Status generated = synth::GenerateScenes(options, progress);
  EXPECT_TRUE(generated.ok()) << generated.ToString();
  auto folders = FindSceneFolders({out});
  EXPECT_TRUE(folders.ok() && !folders->empty()) << "no scene folder in " << out;
  if (!folders.ok() || folders->empty()) return Scene{};
  auto scene = LoadScene(folders->front());
  EXPECT_TRUE(scene.ok()) << scene.status().ToString();
  return scene.ok() ? std::move(scene).value() : Scene{};
}

}  // namespace affmap
