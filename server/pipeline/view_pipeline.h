// The per-view pipeline shared by the command line, the server and the tests:
// sensor-frame cloud + sensor pose -> segments -> features (plugins) -> probabilities.
// Nothing here knows about HTTP, SQLite or files.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/labels.h"
#include "core/pose.h"
#include "core/scene.h"
#include "pipeline/feature_extractor.h"
#include "segmentation/segmentation.h"

namespace affmap {

/// Configuration of the whole per-view pipeline.
struct PipelineConfig {
  SegmentationConfig segmentation;
  std::string paper_features_json = "{}";    ///< configuration of features_paper
  std::string color_features_json = "{}";    ///< configuration of features_color
  std::string context_features_json = "{}";  ///< configuration of features_context
  bool use_color_features = true;
  /// features_context describes the segments of a scene's views with all of them at once (what
  /// one view misses, another may show: the table top over a chair, the wall behind a box);
  /// false: each view alone. A single view (a server upload) is always alone.
  bool context_across_views = true;
  /// Threads for the work of one view that splits without changing its result: the organised
  /// segmentation's cells, normals and pixel assignment, the base transform, the feature plugins
  /// side by side, and features_context's per-object evidence (unless its config sets
  /// "threads"). It overrides segmentation.threads. 1-16.
  int threads = 2;
};

/// Reads {"segmentation": {...}, "features_paper": {...}, "features_color": {...},
/// "features_context": {...}, "use_color_features": bool, "context_across_views": bool,
/// "threads": int}; unknown keys are errors.
Result<PipelineConfig> PipelineConfigFromJson(const nlohmann::json& json);

/// Every segmentation setting the config JSON takes (threads aside), by its key.
nlohmann::json SegmentationRecord(const SegmentationConfig& config);

/// Finds a feature plugin's descriptor by name (nullptr when there is none).
using FeaturePluginLookup = std::function<const affmap_plugin_descriptor*(const std::string&)>;

/// The statically linked copy of a built-in feature plugin (features_paper, features_color,
/// features_context), or nullptr.
const affmap_plugin_descriptor* BuiltinFeatureDescriptor(const std::string& name);

/// Adds the pipeline's feature plugins (paper, colour when enabled, context) in their fixed
/// order, each found by lookup; kNotFound naming a plugin lookup does not have.
Status AddPipelineFeatures(FeatureExtractor& extractor, const PipelineConfig& config,
                           const FeaturePluginLookup& lookup);

/// An extractor of the pipeline's statically linked built-in feature plugins.
Result<FeatureExtractor> BuiltinFeatureExtractor(const PipelineConfig& config);

/// A segmented view in the base frame, with everything the feature plugins read.
struct SegmentedView {
  Segmentation segmentation;
  std::vector<Eigen::Vector3f> points_base;   ///< every cloud point (NaN where none)
  std::vector<Eigen::Vector3f> normals_base;  ///< every cloud point (NaN where none)
  std::vector<uint32_t> segment_offsets;      ///< samples of segment s: [offsets[s], offsets[s+1])
  std::vector<uint32_t> segment_samples;      ///< sample point indices grouped by segment
  std::vector<Eigen::Vector3f> centroids_base;  ///< mean sample point per segment
  Eigen::Vector3f sensor_origin_base = Eigen::Vector3f::Zero();
  std::string robot_profile_json;

  /// The plain-data form handed to plugins; valid while this object and `rgb` live.
  affmap_segmented_view AbiView(const std::vector<uint32_t>& rgb) const;
};

/// Milliseconds spent per stage of one view.
using StageTimings = std::map<std::string, double>;

/// Segments a sensor-frame cloud and expresses it in the base frame.
Result<SegmentedView> SegmentView(const Cloud& cloud_sensor, const Pose& T_base_sensor,
                                  const RobotProfile& profile, const PipelineConfig& config,
                                  StageTimings* timings = nullptr);

/// Features of every segment (rows) by every plugin of the extractor (columns).
Result<Eigen::MatrixXf> ComputeFeatures(const SegmentedView& view, const Cloud& cloud_sensor,
                                        const FeatureExtractor& extractor,
                                        StageTimings* timings = nullptr);

/// One view of a scene: its sensor-frame cloud and its segmented view.
struct SegmentedCloud {
  Cloud cloud_sensor;
  SegmentedView segmented;
};

/// A scene's views as one segmented view, with the colours AbiView takes.
struct JointView {
  SegmentedView view;  ///< the fields AbiView reads; `segmentation` stays empty
  std::vector<uint32_t> rgb;
};

/// Joins a scene's views: their points, normals and segments one after another (view 0's
/// segments first), and their colours when every view has them (else none, for all). The
/// sensor origin is view 0's, which orients the segments' PCA normals: the views of a scene
/// share the robot's pose and differ by the head's, a few centimetres.
JointView JoinViews(const std::vector<SegmentedCloud>& views);

/// Features of every segment of a scene's views (one matrix per view): the scene-scoped plugins
/// (features_context, when context_across_views) see every view at once, the others each view
/// alone. One view, or an extractor without scene-scoped plugins, gives what ComputeFeatures
/// gives per view. All views are held at once, and joined when a plugin is scene-scoped. `timings`
/// gets the whole scene's feature time.
Result<std::vector<Eigen::MatrixXf>> ComputeSceneFeatures(const std::vector<SegmentedCloud>& views,
                                                          const FeatureExtractor& extractor,
                                                          StageTimings* timings = nullptr);

}  // namespace affmap
