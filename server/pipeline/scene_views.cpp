#include "pipeline/scene_views.h"

#include "cloud_io/cloud_decode.h"

namespace affmap {

Result<SegmentedCloud> ReadSegmentedView(const Scene& scene, const SceneView& view,
                                         const PipelineConfig& config, LabelField labels,
                                         StageTimings* timings) {
  auto cloud = ReadCloudFile(scene.folder / view.file);  // its errors name the file
  if (!cloud.ok()) return cloud.status();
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
