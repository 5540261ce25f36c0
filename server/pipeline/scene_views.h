// Reading and segmenting the views of a scene folder, for the commands that featurise a scene's
// views together (training rows, evaluation, prediction).
#pragma once

#include "core/scene.h"
#include "pipeline/view_pipeline.h"

namespace affmap {

/// Reads one view's cloud file of a scene folder and segments it; errors name the file.
Result<SegmentedCloud> ReadSegmentedView(const Scene& scene, const SceneView& view,
                                         const PipelineConfig& config,
                                         StageTimings* timings = nullptr);

/// Every view of a scene folder read and segmented, in order; `timings`, when given, gets one
/// record per view.
Result<std::vector<SegmentedCloud>> ReadSegmentedViews(
    const Scene& scene, const PipelineConfig& config, std::vector<StageTimings>* timings = nullptr);

}  // namespace affmap
