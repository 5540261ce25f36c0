// Labelled feature rows from scene folders: every view is segmented and featurised, and every
// segment takes the labels of the object owning most of its labelled points (the spec).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.h"
#include "pipeline/segmentation_quality.h"
#include "pipeline/view_pipeline.h"

namespace affmap {

/// The group of rows that cross-validation trains every fold on and scores in none (CrossValidate
/// treats every negative group so).
inline constexpr int kTrainOnlyGroup = -1;

/// Where a row came from.
struct RowOrigin {
  int scene = 0;    ///< index into LabelledRows::scene_names
  int view = 0;     ///< view index within the scene
  int segment = 0;  ///< segment id within the view
  uint32_t object_id = 0;
};

/// Feature rows with their ground truth, one per scored segment.
struct LabelledRows {
  Eigen::MatrixXf features;       ///< rows x feature columns
  std::vector<LabelTruth> truth;  ///< one per row
  std::vector<int> group;  ///< scene index per row (cross-validation groups), negative: train only
  std::vector<RowOrigin> origin;  ///< one per row
  std::vector<std::string> scene_names;
  std::vector<std::string> feature_names;
  RobotProfile profile;              ///< the profile every scene's labels were computed with
  SegmentationQuality segmentation;  ///< of the scored views (not of train-only ones)
};

/// Builds rows from labelled scene folders. Segments whose majority object is missing from
/// scene.json or marked "evaluate": false are left out. Scenes labelled for different robot
/// profiles are an error. Progress lines go to `progress`.
Result<LabelledRows> BuildLabelledRows(const std::vector<std::filesystem::path>& scene_folders,
                                       const FeatureExtractor& extractor,
                                       const PipelineConfig& config, std::ostream& progress);

/// Appends the rows of `more` to `into` (scene indices shifted past into's). With a
/// train_only_group (negative: kTrainOnlyGroup, or a member's TrainOnlyGroupOfMember) every row
/// appended gets it: cross-validation trains on them and scores none. Without, they are scored
/// rows, each in its own scene's group. An error when the group is not negative, or the feature
/// names or the robot profiles differ.
Status AppendLabelledRows(LabelledRows& into, LabelledRows more,
                          std::optional<int> train_only_group);

}  // namespace affmap
