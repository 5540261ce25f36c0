// Labelled synthetic office scenes: layout, labels and Kinect v1 views, in memory or written as
// scene folders (scene.json plus one organised PCD per view) like ../shared/data/synthetic-office.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/scene.h"
#include "core/status.h"

namespace affmap::synth {

/// Most views a generated scene may have.
inline constexpr int kMaxViews = 8;

/// What `affmap synth` generates: one scene per seed in [first_seed, last_seed].
struct SynthOptions {
  std::filesystem::path out_dir;  ///< scene folders go to out_dir/scene_NNNN
  uint64_t first_seed = 1;
  uint64_t last_seed = 1;
  int views = 2;         ///< head pans per scene, 1..kMaxViews
  RobotProfile profile;  ///< the labels are computed for this robot
};

/// "scene_NNNN": the seed with at least four digits.
std::string SceneNameForSeed(uint64_t seed);

/// The labelled scene of a seed (no clouds): layout, sensor poses of `views` head pans, labels
/// for the profile. Views are named view0.pcd, view1.pcd, ...; the folder is left empty.
Result<Scene> GenerateScene(uint64_t seed, int views, const RobotProfile& profile);

/// Renders every view of a scene with the simulated Kinect v1. Colours are seeded by the scene
/// name and the noise by the name and view index, so a scene always renders the same clouds.
Result<std::vector<Cloud>> RenderViews(const Scene& scene);

/// Generates, labels, renders and writes every scene of the options, one line of progress per
/// scene. Stops at the first failure.
Status GenerateScenes(const SynthOptions& options, std::ostream& progress);

}  // namespace affmap::synth
