#include "service/pipeline_runtime.h"

#include "pipeline/pipeline_record.h"

namespace affmap {

Result<std::unique_ptr<PipelineRuntime>> PipelineRuntime::Create(const ServiceConfig& config,
                                                                 const PluginHost& host) {
  std::unique_ptr<PipelineRuntime> runtime(new PipelineRuntime());
  runtime->host_ = &host;
  runtime->options_.pipeline = config.pipeline;
  runtime->pipeline_record_ = PipelineRecord(config.pipeline);
  runtime->options_.entropy_form = config.entropy_form;
  runtime->options_.merge = config.merge;
  auto lookup = [&](const std::string& name) {
    if (auto* loaded = host.Find(AFFMAP_PLUGIN_FEATURES, name)) return loaded;
    runtime->warnings_.push_back("feature plugin " + name +
                                 " not found in the plugin folders: using the built-in copy");
    return BuiltinFeatureDescriptor(name);
  };
  if (Status added = AddPipelineFeatures(runtime->extractor_, config.pipeline, lookup);
      !added.ok()) {
    return added;
  }
  for (const affmap_plugin_descriptor* builtin : BuiltinClassifierDescriptors()) {
    if (host.Find(AFFMAP_PLUGIN_CLASSIFIER, builtin->name) != nullptr) continue;
    runtime->warnings_.push_back(std::string("classifier plugin ") + builtin->name +
                                 " not found in the plugin folders: using the built-in copy");
  }
  return runtime;
}

const affmap_plugin_descriptor* PipelineRuntime::Classifier(const std::string& name) const {
  if (const auto* loaded = host_->Find(AFFMAP_PLUGIN_CLASSIFIER, name)) return loaded;
  return BuiltinClassifierDescriptor(name);
}

Result<AffordanceModel> PipelineRuntime::LoadModel(const ModelFile& file) const {
  const affmap_plugin_descriptor* classifier = Classifier(file.classifier_name);
  if (classifier == nullptr) {
    return Status(ErrorCode::kUnsupported, "model needs classifier " + file.classifier_name +
                                               ", which is neither loaded nor built in");
  }
  return AffordanceModel::Create(file, extractor_.feature_names(), classifier);
}

void PipelineRuntime::Activate(int64_t id, AffordanceModel model) {
  auto active = std::make_shared<const ActiveModel>(ActiveModel{id, std::move(model)});
  std::lock_guard lock(active_mutex_);
  active_ = std::move(active);
}

std::shared_ptr<const ActiveModel> PipelineRuntime::Active() const {
  std::lock_guard lock(active_mutex_);
  return active_;
}

}  // namespace affmap
