// Predicting a whole scene folder: every view through the pipeline, then the objects merged
// across views (the paper's section V) and the Algorithm 1 tree over all segments.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "core/scene.h"
#include "grouping/entropy.h"
#include "grouping/kmeans_tree.h"
#include "grouping/multiview_merge.h"
#include "pipeline/affordance_model.h"
#include "pipeline/view_pipeline.h"

namespace affmap {

/// The prediction of one segment.
struct SegmentPrediction {
  int id = 0;
  LabelProbabilities probabilities{};
  double entropy = 0;
  Eigen::Vector3f centroid_base = Eigen::Vector3f::Zero();
  uint32_t num_points = 0;
};

/// The prediction of one view.
struct ViewPrediction {
  std::string file;
  uint32_t width = 0, height = 0;
  std::vector<int32_t> point_segment;
  std::vector<SegmentPrediction> segments;
  /// Milliseconds per stage. From PredictScene, the first view's "features" is the whole scene's
  /// (its views featurised together or one by one) and the other views have none.
  StageTimings timings_ms;
};

/// The prediction of a scene.
struct ScenePrediction {
  std::vector<ViewPrediction> views;
  std::vector<MergedObject> objects;
  KMeansTree tree;
};

/// Options of a scene prediction.
struct ScenePredictionOptions {
  PipelineConfig pipeline;
  EntropyForm entropy_form = EntropyForm::kBernoulli;
  MergeOptions merge;
  /// Algorithm 1; a split is kept only when both children have lower entropy than their parent,
  /// so that, as in the paper's Fig. 8a, sets whose split would not lower entropy stay whole.
  KMeansTreeOptions tree = [] {
    KMeansTreeOptions options;
    options.split_rule = SplitRule::kEveryChildLower;
    return options;
  }();
};

/// The tree's member id of a segment: view_index * kMemberIdViewStride + segment id.
inline constexpr int64_t kMemberIdViewStride = 1'000'000;

/// Runs the pipeline on one sensor-frame cloud and scores every segment. The segmented view and
/// the feature rows are handed back when asked for.
Result<ViewPrediction> PredictView(const Cloud& cloud_sensor, const Pose& T_base_sensor,
                                   const RobotProfile& profile, const FeatureExtractor& extractor,
                                   const AffordanceModel& model,
                                   const ScenePredictionOptions& options,
                                   SegmentedView* segmented_out = nullptr,
                                   Eigen::MatrixXf* features_out = nullptr);

/// Predicts every view of a scene folder (featurised together, ComputeSceneFeatures), merges
/// objects across views and builds the tree.
Result<ScenePrediction> PredictScene(const Scene& scene, const FeatureExtractor& extractor,
                                     const AffordanceModel& model,
                                     const ScenePredictionOptions& options);

/// The JSON of `affmap predict` (see the README).
nlohmann::json ScenePredictionToJson(const ScenePrediction& prediction);

}  // namespace affmap
