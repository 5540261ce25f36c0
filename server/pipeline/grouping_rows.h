// Training rows of the learned object grouping (plugins/features_context/segment_pairs.h):
// every nearby pair of movable segments of labelled views, its features, and whether the two
// segments' majority objects are one object. What `affmap train-grouping` fits.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

#include "core/status.h"
#include "pipeline/view_pipeline.h"

namespace affmap {

/// Pair rows of labelled scenes.
struct GroupingRows {
  Eigen::MatrixXf features;          ///< one row per pair
  std::vector<uint8_t> same_object;  ///< 1 when both segments' majority object is one object
  size_t views = 0;                  ///< labelled views the rows come from
};

/// The pair features' names, in column order.
const std::vector<std::string>& GroupingFeatureNames();

/// Rows of every view of the scene folders (each labelled: clouds with a label field).
/// Progress per scene goes to progress.
Result<GroupingRows> BuildGroupingRows(const std::vector<std::filesystem::path>& scene_folders,
                                       const PipelineConfig& config, std::ostream& progress);

}  // namespace affmap
