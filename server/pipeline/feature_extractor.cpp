#include "pipeline/feature_extractor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>

#include "sdk/parallel.h"

namespace affmap {
namespace {

constexpr size_t kErrorCapacity = 512;

/// Writes a plugin's row-major block (width values per segment) into its columns from
/// first_column on, its rows filling the matrices of views [first_view, end_view) in turn;
/// values that are not finite become 0.
void CopyBlock(const std::vector<float>& block, size_t width, Eigen::Index first_column,
               size_t first_view, size_t end_view, std::vector<Eigen::MatrixXf>& features) {
  size_t row = 0;
  for (size_t v = first_view; v < end_view; ++v) {
    Eigen::MatrixXf& matrix = features[v];
    for (Eigen::Index s = 0; s < matrix.rows(); ++s, ++row) {
      for (size_t f = 0; f < width; ++f) {
        const float value = block[row * width + f];
        matrix(s, first_column + static_cast<Eigen::Index>(f)) = std::isfinite(value) ? value : 0.f;
      }
    }
  }
}

}  // namespace

Result<std::unique_ptr<FeaturePluginInstance>> FeaturePluginInstance::Create(
    const affmap_plugin_descriptor* descriptor, const std::string& config_json) {
  if (descriptor == nullptr || descriptor->kind != AFFMAP_PLUGIN_FEATURES ||
      descriptor->features == nullptr) {
    return Status(ErrorCode::kInvalidArgument, "not a feature plugin");
  }
  char text[kErrorCapacity] = "";
  affmap_error err{text, sizeof(text)};
  void* instance = descriptor->create(config_json.c_str(), &err);
  if (instance == nullptr) {
    return Status(ErrorCode::kInvalidValue, std::string("plugin ") + descriptor->name +
                                                " refused its configuration: " + text);
  }
  return std::unique_ptr<FeaturePluginInstance>(new FeaturePluginInstance(descriptor, instance));
}

FeaturePluginInstance::FeaturePluginInstance(const affmap_plugin_descriptor* descriptor,
                                             void* instance)
    : descriptor_(descriptor), instance_(instance), plugin_name_(descriptor->name) {
  const size_t count = descriptor_->features->num_features(instance_);
  for (size_t i = 0; i < count; ++i) {
    names_.emplace_back(descriptor_->features->feature_name(instance_, i));
  }
}

FeaturePluginInstance::~FeaturePluginInstance() { descriptor_->destroy(instance_); }

Status FeaturePluginInstance::Compute(const affmap_segmented_view& view, float* out) const {
  char text[kErrorCapacity] = "";
  affmap_error err{text, sizeof(text)};
  const auto start = std::chrono::steady_clock::now();
  const int failed = descriptor_->features->compute(instance_, &view, out, &err);
  last_compute_ms_.store(
      std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - start).count(),
      std::memory_order_relaxed);
  if (failed != 0) {
    return Status(ErrorCode::kInternal, "feature plugin " + plugin_name_ + " failed: " + text);
  }
  return Status::Ok();
}

/// One plugin's work on one view: its block of num_segments x width values.
struct FeatureExtractor::Task {
  size_t plugin = 0;
  const affmap_segmented_view* view = nullptr;
  size_t first_view = 0;  ///< the block's rows are those of views [first_view, end_view)
  size_t end_view = 1;
  std::vector<float> block;
  Status status;
};

Status FeatureExtractor::Add(const affmap_plugin_descriptor* descriptor,
                             const std::string& config_json, FeatureScope scope) {
  auto plugin = FeaturePluginInstance::Create(descriptor, config_json);
  if (!plugin.ok()) return plugin.status();
  first_column_.push_back(static_cast<Eigen::Index>(names_.size()));
  for (const auto& name : (*plugin)->feature_names()) names_.push_back(name);
  plugins_.push_back(std::move(plugin).value());
  scopes_.push_back(scope);
  return Status::Ok();
}

Result<Eigen::MatrixXf> FeatureExtractor::Compute(const affmap_segmented_view& view) const {
  std::vector<Task> tasks(plugins_.size());
  for (size_t p = 0; p < plugins_.size(); ++p) tasks[p] = {p, &view, 0, 1, {}, Status::Ok()};
  auto features = Run(tasks, {view.num_segments});
  if (!features.ok()) return features.status();
  return std::move(features->front());
}

Result<std::vector<Eigen::MatrixXf>> FeatureExtractor::ComputeScene(
    const std::vector<affmap_segmented_view>& views, const affmap_segmented_view* joint) const {
  std::vector<size_t> view_rows;
  for (const auto& view : views) view_rows.push_back(view.num_segments);
  const size_t total = std::accumulate(view_rows.begin(), view_rows.end(), size_t{0});
  if ((joint == nullptr && has_scene_plugins()) ||
      (joint != nullptr && joint->num_segments != total)) {
    return Status(ErrorCode::kInvalidArgument,
                  "the joint view's segments are not those of the scene's views");
  }
  // The scene-wide tasks come first: before any time is known, they are the longest.
  std::vector<Task> tasks;
  for (size_t p = 0; p < plugins_.size(); ++p) {
    if (scopes_[p] == FeatureScope::kScene) {
      tasks.push_back({p, joint, 0, views.size(), {}, Status::Ok()});
    }
  }
  for (size_t p = 0; p < plugins_.size(); ++p) {
    if (scopes_[p] == FeatureScope::kScene) continue;
    for (size_t v = 0; v < views.size(); ++v) {
      tasks.push_back({p, &views[v], v, v + 1, {}, Status::Ok()});
    }
  }
  return Run(tasks, view_rows);
}

bool FeatureExtractor::has_scene_plugins() const {
  return std::find(scopes_.begin(), scopes_.end(), FeatureScope::kScene) != scopes_.end();
}

Result<std::vector<Eigen::MatrixXf>> FeatureExtractor::Run(
    std::vector<Task>& tasks, const std::vector<size_t>& view_rows) const {
  // The task whose plugin was slowest last time starts first, so that the others share the other
  // threads instead of waiting behind it. The columns keep the plugins' order.
  // The times are copied first: other workers may update them while this one sorts, and a sort
  // needs one consistent order.
  std::vector<float> last_ms(tasks.size());
  for (size_t t = 0; t < tasks.size(); ++t)
    last_ms[t] = plugins_[tasks[t].plugin]->last_compute_ms();
  std::vector<size_t> start_order(tasks.size());
  std::iota(start_order.begin(), start_order.end(), 0);
  std::stable_sort(start_order.begin(), start_order.end(),
                   [&](size_t a, size_t b) { return last_ms[a] > last_ms[b]; });
  sdk::ForEachIndex(tasks.size(), threads_, [&](size_t i) {
    Task& task = tasks[start_order[i]];
    if (task.view->num_segments == 0) return;  // nothing to describe
    const FeaturePluginInstance& plugin = *plugins_[task.plugin];
    task.block.assign(task.view->num_segments * plugin.feature_names().size(), 0.f);
    task.status = plugin.Compute(*task.view, task.block.data());
  });
  // NaN until a task writes it: a cell no task covers cannot pass for a feature value.
  std::vector<Eigen::MatrixXf> features;
  for (size_t rows : view_rows) {
    features.push_back(Eigen::MatrixXf::Constant(static_cast<Eigen::Index>(rows),
                                                 static_cast<Eigen::Index>(names_.size()), NAN));
  }
  for (const Task& task : tasks) {
    if (!task.status.ok()) {
      if (view_rows.size() < 2) return task.status;
      const std::string where = task.end_view - task.first_view == 1
                                    ? "view " + std::to_string(task.first_view)
                                    : std::string("the scene's views together");
      return Status(task.status.code(), where + ": " + task.status.message());
    }
    CopyBlock(task.block, plugins_[task.plugin]->feature_names().size(), first_column_[task.plugin],
              task.first_view, task.end_view, features);
  }
  return features;
}

}  // namespace affmap
