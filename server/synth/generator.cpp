#include "synth/generator.h"

#include <chrono>
#include <cstdio>
#include <system_error>

#include "cloud_io/pcd_writer.h"
#include "synth/colours.h"
#include "synth/labelling.h"
#include "synth/layout.h"
#include "synth/random.h"
#include "synth/sensor.h"

namespace affmap::synth {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxImageSide = 4096;

Status CheckViews(int views) {
  if (views < 1 || views > kMaxViews) {
    return Status(ErrorCode::kInvalidArgument, "views must be 1.." + std::to_string(kMaxViews) +
                                                   ", got " + std::to_string(views));
  }
  return Status::Ok();
}

Status CheckOptions(const SynthOptions& options) {
  if (options.out_dir.empty()) return Status(ErrorCode::kInvalidArgument, "no output folder");
  if (options.first_seed > options.last_seed) {
    return Status(ErrorCode::kInvalidArgument, "first seed is after last seed");
  }
  return CheckViews(options.views);
}

/// Writes one scene folder: scene.json and its views.
Status WriteScene(const Scene& scene, const std::vector<Cloud>& clouds, const fs::path& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error)
    return Status(ErrorCode::kIo, "cannot create " + folder.string() + ": " + error.message());
  Status saved = SaveScene(scene, folder);
  if (!saved.ok()) return saved;
  for (size_t i = 0; i < clouds.size(); ++i) {
    Status written = WritePcdFile(folder / scene.views[i].file, clouds[i]);
    if (!written.ok()) return written;
  }
  return Status::Ok();
}

}  // namespace

std::string SceneNameForSeed(uint64_t seed) {
  char name[32];
  std::snprintf(name, sizeof(name), "scene_%04llu", static_cast<unsigned long long>(seed));
  return name;
}

Result<Scene> GenerateScene(uint64_t seed, int views, const RobotProfile& profile) {
  Status valid = CheckViews(views);
  if (!valid.ok()) return valid;
  Scene scene;
  scene.name = SceneNameForSeed(seed);
  scene.profile = profile;
  OfficeLayout layout = GenerateOfficeLayout(seed, views, scene.intrinsics);
  for (int view = 0; view < views; ++view) {
    scene.views.push_back(
        {"view" + std::to_string(view) + ".pcd", layout.T_base_sensor_views[view]});
  }
  scene.objects = std::move(layout.objects);
  ComputeLabels(scene);
  return scene;
}

Result<std::vector<Cloud>> RenderViews(const Scene& scene) {
  const Intrinsics& k = scene.intrinsics;
  if (k.width <= 0 || k.height <= 0 || k.width > kMaxImageSide || k.height > kMaxImageSide ||
      !(k.fx > 0) || !(k.fy > 0)) {
    return Status(ErrorCode::kInvalidValue, "unusable sensor intrinsics");
  }
  const uint64_t colour_seed = SeedFromName(scene.name);
  std::vector<Cloud> clouds;
  for (size_t view = 0; view < scene.views.size(); ++view) {
    const uint64_t noise_seed = MixBits(colour_seed ^ MixBits(view + 1));
    clouds.push_back(
        RenderView(scene.objects, scene.views[view].T_base_sensor, k, colour_seed, noise_seed));
  }
  return clouds;
}

Status GenerateScenes(const SynthOptions& options, std::ostream& progress) {
  Status valid = CheckOptions(options);
  if (!valid.ok()) return valid;
  for (uint64_t seed = options.first_seed;; ++seed) {
    const auto start = std::chrono::steady_clock::now();
    Result<Scene> scene = GenerateScene(seed, options.views, options.profile);
    if (!scene.ok()) return scene.status();
    Result<std::vector<Cloud>> clouds = RenderViews(*scene);
    if (!clouds.ok()) return clouds.status();
    const fs::path folder = options.out_dir / scene->name;
    Status written = WriteScene(*scene, *clouds, folder);
    if (!written.ok()) return written;
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    char timing[32];
    std::snprintf(timing, sizeof(timing), "%.2f s", seconds.count());
    progress << scene->name << ": " << scene->objects.size() << " objects, " << scene->views.size()
             << " views, " << timing << " -> " << folder.string() << "\n";
    if (seed == options.last_seed) break;
  }
  return Status::Ok();
}

}  // namespace affmap::synth
