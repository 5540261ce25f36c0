#include "pipeline/scene_views.h"

#include "cloud_io/cloud_decode.h"

namespace affmap {

Result<SegmentedCloud> ReadSegmentedView(const Scene& scene, const SceneView& view,
                                         const PipelineConfig& config, StageTimings* timings) {
  auto cloud = ReadCloudFile(scene.folder / view.file);
  if (!cloud.ok()) {
    return Status(cloud.status().code(), view.file + ": " + cloud.status().message());
  }
  auto segmented = SegmentView(*cloud, view.T_base_sensor, scene.profile, config, timings);
  if (!segmented.ok()) {
    return Status(segmented.status().code(), view.file + ": " + segmented.status().message());
  }
  return SegmentedCloud{std::move(cloud).value(), std::move(segmented).value()};
}

Result<std::vector<SegmentedCloud>> ReadSegmentedViews(const Scene& scene,
                                                       const PipelineConfig& config,
                                                       std::vector<StageTimings>* timings) {
  if (timings != nullptr) timings->assign(scene.views.size(), {});
  std::vector<SegmentedCloud> views;
  for (size_t v = 0; v < scene.views.size(); ++v) {
    auto segmented = ReadSegmentedView(scene, scene.views[v], config,
                                       timings != nullptr ? &(*timings)[v] : nullptr);
    if (!segmented.ok()) return segmented.status();
    views.push_back(std::move(segmented).value());
  }
  return views;
}

}  // namespace affmap
