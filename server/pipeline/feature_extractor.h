// The feature plugins of a pipeline; their columns concatenated in the order they were added.
// The work, one task per plugin and view (or per scene-scoped plugin and scene), runs on up to
// set_threads threads, the slowest first.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/status.h"
#include "sdk/affmap_plugin.h"

namespace affmap {

/// One created feature plugin instance; destroys it when dropped.
class FeaturePluginInstance {
 public:
  /// Creates an instance of a feature plugin with a JSON configuration text.
  static Result<std::unique_ptr<FeaturePluginInstance>> Create(
      const affmap_plugin_descriptor* descriptor, const std::string& config_json);
  ~FeaturePluginInstance();
  FeaturePluginInstance(const FeaturePluginInstance&) = delete;
  FeaturePluginInstance& operator=(const FeaturePluginInstance&) = delete;

  const std::string& plugin_name() const { return plugin_name_; }
  const std::vector<std::string>& feature_names() const { return names_; }
  /// Writes num_segments x feature_names().size() values, row-major.
  Status Compute(const affmap_segmented_view& view, float* out) const;
  /// Milliseconds the last Compute took (0 before the first): a scheduling hint.
  float last_compute_ms() const { return last_compute_ms_.load(std::memory_order_relaxed); }

 private:
  FeaturePluginInstance(const affmap_plugin_descriptor* descriptor, void* instance);
  const affmap_plugin_descriptor* descriptor_;
  void* instance_;
  std::string plugin_name_;
  std::vector<std::string> names_;
  mutable std::atomic<float> last_compute_ms_{0.f};
};

/// What a feature plugin sees of a scene when it describes a segment.
enum class FeatureScope {
  kView,   ///< the segment's own view only
  kScene,  ///< every view of the scene at once, in the one base frame they share
};

/// The ordered feature plugins of a pipeline.
class FeatureExtractor {
 public:
  /// Adds a plugin; its features follow those of the plugins added before. `scope` says what it
  /// sees in ComputeScene.
  Status Add(const affmap_plugin_descriptor* descriptor, const std::string& config_json = "{}",
             FeatureScope scope = FeatureScope::kView);
  /// All feature names, in column order.
  const std::vector<std::string>& feature_names() const { return names_; }
  /// The features of every segment of a view: num_segments x feature_names().size(). Every
  /// plugin sees this view alone, whatever its scope.
  Result<Eigen::MatrixXf> Compute(const affmap_segmented_view& view) const;
  /// The features of every segment of several views of one scene, one matrix per view. kView
  /// plugins see each view alone; kScene plugins see `joint`, the views in one, whose segments
  /// are those of views[0], then those of views[1], and so on (nullptr is enough when no plugin
  /// is scene-scoped).
  Result<std::vector<Eigen::MatrixXf>> ComputeScene(const std::vector<affmap_segmented_view>& views,
                                                    const affmap_segmented_view* joint) const;
  /// True when a plugin was added with FeatureScope::kScene.
  bool has_scene_plugins() const;
  /// How many tasks may compute at once (1 runs them one after another on the caller's thread).
  /// Plugins' compute must be thread-safe: ComputeScene runs one instance on several views at
  /// once, and the server calls one instance from several upload workers.
  void set_threads(int threads) { threads_ = threads; }

 private:
  struct Task;
  Result<std::vector<Eigen::MatrixXf>> Run(std::vector<Task>& tasks,
                                           const std::vector<size_t>& view_rows) const;

  std::vector<std::unique_ptr<FeaturePluginInstance>> plugins_;
  std::vector<FeatureScope> scopes_;        ///< one per plugin
  std::vector<Eigen::Index> first_column_;  ///< one per plugin
  std::vector<std::string> names_;
  int threads_ = 2;
};

}  // namespace affmap
