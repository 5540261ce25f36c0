#include "pipeline/feature_extractor.h"

#include <chrono>
#include <cmath>
#include <numeric>

#include "sdk/parallel.h"

namespace affmap {
namespace {

constexpr size_t kErrorCapacity = 512;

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

Status FeatureExtractor::Add(const affmap_plugin_descriptor* descriptor,
                             const std::string& config_json) {
  auto plugin = FeaturePluginInstance::Create(descriptor, config_json);
  if (!plugin.ok()) return plugin.status();
  for (const auto& name : (*plugin)->feature_names()) names_.push_back(name);
  plugins_.push_back(std::move(plugin).value());
  return Status::Ok();
}

Result<Eigen::MatrixXf> FeatureExtractor::Compute(const affmap_segmented_view& view) const {
  Eigen::MatrixXf features(static_cast<Eigen::Index>(view.num_segments),
                           static_cast<Eigen::Index>(names_.size()));
  if (view.num_segments == 0) return features;  // nothing to describe
  std::vector<std::vector<float>> blocks(plugins_.size());
  std::vector<Status> statuses(plugins_.size());
  // The slowest plugin of the last view starts first, so that the others share the other thread
  // instead of waiting behind it. The columns keep the plugins' order.
  // The times are copied first: other workers may update them while this one sorts, and a sort
  // needs one consistent order.
  std::vector<float> last_ms(plugins_.size());
  for (size_t p = 0; p < plugins_.size(); ++p) last_ms[p] = plugins_[p]->last_compute_ms();
  std::vector<size_t> start_order(plugins_.size());
  std::iota(start_order.begin(), start_order.end(), 0);
  std::stable_sort(start_order.begin(), start_order.end(),
                   [&](size_t a, size_t b) { return last_ms[a] > last_ms[b]; });
  sdk::ForEachIndex(plugins_.size(), threads_, [&](size_t i) {
    const size_t p = start_order[i];
    blocks[p].assign(view.num_segments * plugins_[p]->feature_names().size(), 0.f);
    statuses[p] = plugins_[p]->Compute(view, blocks[p].data());
  });
  Eigen::Index column = 0;
  for (size_t p = 0; p < plugins_.size(); ++p) {
    if (!statuses[p].ok()) return statuses[p];
    const size_t width = plugins_[p]->feature_names().size();
    const std::vector<float>& block = blocks[p];
    for (size_t s = 0; s < view.num_segments; ++s) {
      for (size_t f = 0; f < width; ++f) {
        const float value = block[s * width + f];
        features(static_cast<Eigen::Index>(s), column + static_cast<Eigen::Index>(f)) =
            std::isfinite(value) ? value : 0.f;
      }
    }
    column += static_cast<Eigen::Index>(width);
  }
  return features;
}

}  // namespace affmap
