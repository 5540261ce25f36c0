#include "pipeline/pipeline_record.h"

#include <set>
#include <utility>

namespace affmap {
namespace {

using nlohmann::json;

/// A plugin's config text as an object, without the keys that only set thread counts.
json PluginConfigRecord(const std::string& config_json) {
  json config = json::parse(config_json, nullptr, /*allow_exceptions=*/false);
  if (!config.is_object()) return config.is_discarded() ? json(config_json) : config;
  config.erase("threads");
  return config;
}

std::string DescribeValue(const json* value) {
  return value == nullptr ? "its default" : value->dump();
}

/// Appends the differences of two records below path (objects compared key by key, a key only
/// one side has against the other's default).
void AppendDifferences(const json* trained, const json* running, const std::string& path,
                       std::vector<std::string>& out) {
  const bool both_objects =
      trained != nullptr && running != nullptr && trained->is_object() && running->is_object();
  if (both_objects) {
    std::set<std::string> keys;
    for (const auto& item : trained->items()) keys.insert(item.key());
    for (const auto& item : running->items()) keys.insert(item.key());
    for (const std::string& key : keys) {
      const auto t = trained->find(key);
      const auto r = running->find(key);
      AppendDifferences(t == trained->end() ? nullptr : &*t, r == running->end() ? nullptr : &*r,
                        path.empty() ? key : path + "." + key, out);
    }
    return;
  }
  if (trained != nullptr && running != nullptr && *trained == *running) return;
  out.push_back(path + ": trained with " + DescribeValue(trained) + ", this run uses " +
                DescribeValue(running));
}

}  // namespace

nlohmann::json PipelineRecord(const PipelineConfig& config) {
  json record = {{"segmentation", SegmentationRecord(config.segmentation)},
                 {"use_color_features", config.use_color_features},
                 {"context_across_views", config.context_across_views},
                 {"features_paper", PluginConfigRecord(config.paper_features_json)},
                 {"features_context", PluginConfigRecord(config.context_features_json)}};
  // The colour plugin's config matters only when it runs.
  if (config.use_color_features) {
    record["features_color"] = PluginConfigRecord(config.color_features_json);
  }
  return record;
}

std::vector<std::string> PipelineDifferences(const ModelFile& model,
                                             const PipelineConfig& running) {
  return PipelineDifferences(model, PipelineRecord(running));
}

std::vector<std::string> PipelineDifferences(const ModelFile& model,
                                             const nlohmann::json& running_record) {
  std::vector<std::string> differences;
  if (!model.pipeline.is_object() || model.pipeline.empty()) return differences;
  json trained = model.pipeline;
  json record = running_record;
  // Records written before a setting came in were trained with its value then: each view
  // alone, regrouped components unbounded.
  const std::pair<json::json_pointer, json> settings_added_later[] = {
      {json::json_pointer("/context_across_views"), false},
      {json::json_pointer("/segmentation/max_residual_radius_m"), 0.0}};
  for (const auto& [setting, value_before] : settings_added_later) {
    const json::json_pointer parent = setting.parent_pointer();
    if (trained.contains(parent) && trained[parent].is_object() && !trained.contains(setting)) {
      trained[setting] = value_before;
    }
  }
  // Colour on one side only is reported once, as use_color_features.
  if (!trained.contains("features_color") || !record.contains("features_color")) {
    trained.erase("features_color");
    record.erase("features_color");
  }
  AppendDifferences(&trained, &record, "", differences);
  return differences;
}

}  // namespace affmap
