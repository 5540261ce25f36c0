// Reading and segmenting the views of a scene folder, for the commands that featurise a scene's
// views together (training rows, evaluation, prediction).
#pragma once

#include "core/scene.h"
#include "pipeline/view_pipeline.h"

namespace affmap {

/// Whether a view's cloud must carry the label field (training and evaluation rows).
enum class LabelField { kOptional, kRequired };

/// Reads one view's cloud file of a scene folder and segments it; errors name the file. A
/// missing label field that `labels` requires is refused before the segmentation.
Result<SegmentedCloud> ReadSegmentedView(const Scene& scene, const SceneView& view,
                                         const PipelineConfig& config, LabelField labels,
                                         StageTimings* timings = nullptr);

/// Every view of a scene folder read and segmented, in order; `timings`, when given, gets one
/// record per view.
Result<std::vector<SegmentedCloud>> ReadSegmentedViews(
    const Scene& scene, const PipelineConfig& config, LabelField labels,
    std::vector<StageTimings>* timings = nullptr);

}  // namespace affmap
