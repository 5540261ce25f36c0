// The pipeline the server runs: feature plugins from the plugin host (or their built-in
// copies), and the active model, which can be swapped while uploads and queries run.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/affordance_model.h"
#include "pipeline/feature_extractor.h"
#include "pipeline/scene_prediction.h"
#include "plugin_host/plugin_host.h"
#include "service/service_config.h"

namespace affmap {

/// A model in use: its store id and the loaded model.
struct ActiveModel {
  int64_t id = 0;
  AffordanceModel model;
};

/// The feature extractor and the active model.
class PipelineRuntime {
 public:
  /// Builds the extractor from the host's feature plugins (the host must outlive the runtime),
  /// falling back to the built-in copy of each one the host does not have (noted in warnings()).
  static Result<std::unique_ptr<PipelineRuntime>> Create(const ServiceConfig& config,
                                                         const PluginHost& host);

  /// Loads a model file against this pipeline's features and the classifier plugin it names
  /// (see Classifier).
  Result<AffordanceModel> LoadModel(const ModelFile& file) const;
  /// Makes a loaded model the one uploads use.
  void Activate(int64_t id, AffordanceModel model);
  /// The active model (never null after the first Activate).
  std::shared_ptr<const ActiveModel> Active() const;

  const FeatureExtractor& extractor() const { return extractor_; }
  const ScenePredictionOptions& options() const { return options_; }
  /// The record of the pipeline this runtime runs (PipelineRecord of options().pipeline).
  const nlohmann::json& pipeline_record() const { return pipeline_record_; }
  /// The classifier plugin of that name: the host's loaded one, else the built-in copy, else
  /// NULL.
  const affmap_plugin_descriptor* Classifier(const std::string& name) const;
  /// Why a built-in copy was used instead of a loaded plugin, one line each.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  PipelineRuntime() = default;
  const PluginHost* host_ = nullptr;  ///< outlives the runtime
  FeatureExtractor extractor_;
  ScenePredictionOptions options_;
  nlohmann::json pipeline_record_;
  std::vector<std::string> warnings_;
  mutable std::mutex active_mutex_;
  std::shared_ptr<const ActiveModel> active_;
};

}  // namespace affmap
