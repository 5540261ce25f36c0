#include "pipeline/scene_views.h"

#include <filesystem>
#include <string>

#include "cloud_io/cloud_decode.h"

namespace affmap {
namespace {

/// A read error of a view's file named by the scene's path for it (with its folders):
/// ReadCloudFile names a file it cannot decode by its bare name, and the other errors by path.
Status NamedAsTheScene(const Status& status, const std::filesystem::path& path,
                       const std::string& scene_name) {
  const std::string bare = path.filename().string() + ": ";
  const std::string& message = status.message();
  if (message.rfind(bare, 0) != 0) return status;
  return Status(status.code(), scene_name + ": " + message.substr(bare.size()));
}

}  // namespace

Result<SegmentedCloud> ReadSegmentedView(const Scene& scene, const SceneView& view,
                                         const PipelineConfig& config, LabelField labels,
                                         StageTimings* timings) {
  const std::filesystem::path path = scene.folder / view.file;
  auto cloud = ReadCloudFile(path);
  if (!cloud.ok()) return NamedAsTheScene(cloud.status(), path, view.file);
  if (labels == LabelField::kRequired && !cloud->has_label()) {
    return Status(ErrorCode::kInvalidArgument, view.file + " has no label field");
  }
  auto segmented = SegmentView(*cloud, view.T_base_sensor, scene.profile, config, timings);
  if (!segmented.ok()) {
    return Status(segmented.status().code(), view.file + ": " + segmented.status().message());
  }
  return SegmentedCloud{std::move(cloud).value(), std::move(segmented).value()};
}

Result<std::vector<SegmentedCloud>> ReadSegmentedViews(const Scene& scene,
                                                       const PipelineConfig& config,
                                                       LabelField labels,
                                                       std::vector<StageTimings>* timings) {
  if (timings != nullptr) timings->assign(scene.views.size(), {});
  std::vector<SegmentedCloud> views;
  for (size_t v = 0; v < scene.views.size(); ++v) {
    auto segmented = ReadSegmentedView(scene, scene.views[v], config, labels,
                                       timings != nullptr ? &(*timings)[v] : nullptr);
    if (!segmented.ok()) return segmented.status();
    views.push_back(std::move(segmented).value());
  }
  return views;
}

}  // namespace affmap
