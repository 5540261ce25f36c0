#include "pipeline/view_pipeline.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "sdk/parallel.h"

extern "C" const affmap_plugin_descriptor* features_paper_descriptor(void);
extern "C" const affmap_plugin_descriptor* features_color_descriptor(void);
extern "C" const affmap_plugin_descriptor* features_context_descriptor(void);

namespace affmap {
namespace {

class StageTimer {
 public:
  StageTimer(StageTimings* timings, const char* stage) : timings_(timings), stage_(stage) {}
  ~StageTimer() {
    if (timings_ == nullptr) return;
    const auto elapsed = std::chrono::steady_clock::now() - start_;
    (*timings_)[stage_] += std::chrono::duration<double, std::milli>(elapsed).count();
  }

 private:
  StageTimings* timings_;
  const char* stage_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Points and normals into the base frame, in blocks of points on `threads` threads.
void TransformToBase(const Cloud& cloud, const Segmentation& segmentation,
                     const Pose& T_base_sensor, int threads, SegmentedView& view) {
  const Eigen::Isometry3f T = T_base_sensor.ToIsometry().cast<float>();
  const Eigen::Matrix3f R = T.linear();
  view.points_base.resize(cloud.size());
  view.normals_base.resize(cloud.size());
  sdk::ForEachRowBlock(static_cast<int>(cloud.size()), threads, [&](int first, int end) {
    for (int i = first; i < end; ++i) {
      view.points_base[i] = T * cloud.points[i];
      view.normals_base[i] = R * segmentation.normals_sensor[i];
    }
  });
  view.sensor_origin_base = T.translation();
}

void FlattenSegments(SegmentedView& view) {
  const auto& samples = view.segmentation.segment_samples;
  view.segment_offsets.assign(1, 0);
  view.segment_samples.clear();
  view.centroids_base.clear();
  for (const auto& segment : samples) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (uint32_t index : segment) {
      view.segment_samples.push_back(index);
      sum += view.points_base[index].cast<double>();
    }
    view.segment_offsets.push_back(static_cast<uint32_t>(view.segment_samples.size()));
    view.centroids_base.push_back((sum / std::max<size_t>(1, segment.size())).cast<float>());
  }
}

/// The context plugin's config with the pipeline's thread count, unless it sets its own (or is
/// not an object, which the plugin refuses itself).
std::string WithThreads(const std::string& plugin_config_json, int threads) {
  nlohmann::json config = nlohmann::json::parse(plugin_config_json, nullptr, false);
  if (!config.is_object() || config.contains("threads")) return plugin_config_json;
  config["threads"] = threads;
  return config.dump();
}

}  // namespace

const affmap_plugin_descriptor* BuiltinFeatureDescriptor(const std::string& name) {
  if (name == "features_paper") return features_paper_descriptor();
  if (name == "features_color") return features_color_descriptor();
  if (name == "features_context") return features_context_descriptor();
  return nullptr;
}

Status AddPipelineFeatures(FeatureExtractor& extractor, const PipelineConfig& config,
                           const FeaturePluginLookup& lookup) {
  std::vector<std::pair<std::string, std::string>> plugins = {
      {"features_paper", config.paper_features_json}};
  if (config.use_color_features) plugins.emplace_back("features_color", config.color_features_json);
  plugins.emplace_back("features_context",
                       WithThreads(config.context_features_json, config.threads));
  extractor.set_threads(config.threads);
  for (const auto& [name, plugin_config] : plugins) {
    const affmap_plugin_descriptor* descriptor = lookup(name);
    if (descriptor == nullptr) {
      return Status(ErrorCode::kNotFound, "feature plugin " + name + " is not available");
    }
    const FeatureScope scope = name == "features_context" && config.context_across_views
                                   ? FeatureScope::kScene
                                   : FeatureScope::kView;
    if (Status added = extractor.Add(descriptor, plugin_config, scope); !added.ok()) return added;
  }
  return Status::Ok();
}

Result<FeatureExtractor> BuiltinFeatureExtractor(const PipelineConfig& config) {
  FeatureExtractor extractor;
  if (Status added = AddPipelineFeatures(extractor, config, BuiltinFeatureDescriptor);
      !added.ok()) {
    return added;
  }
  return extractor;
}

affmap_segmented_view SegmentedView::AbiView(const std::vector<uint32_t>& rgb) const {
  affmap_segmented_view view{};
  view.xyz_base = points_base.empty() ? nullptr : points_base.front().data();
  view.normal_base = normals_base.empty() ? nullptr : normals_base.front().data();
  view.rgb = rgb.size() == points_base.size() && !rgb.empty() ? rgb.data() : nullptr;
  view.num_points = points_base.size();
  view.segment_offsets = segment_offsets.data();
  view.segment_points = segment_samples.data();
  view.num_segments = segment_offsets.size() - 1;
  view.sensor_origin_base = sensor_origin_base.data();
  view.robot_profile_json = robot_profile_json.c_str();
  return view;
}

Result<SegmentedView> SegmentView(const Cloud& cloud_sensor, const Pose& T_base_sensor,
                                  const RobotProfile& profile, const PipelineConfig& config,
                                  StageTimings* timings) {
  SegmentedView view;
  {
    StageTimer timer(timings, "segment");
    SegmentationConfig segmentation_config = config.segmentation;
    segmentation_config.threads = config.threads;
    auto segmentation = SegmentCloud(cloud_sensor, segmentation_config);
    if (!segmentation.ok()) return segmentation.status();
    view.segmentation = std::move(segmentation).value();
  }
  StageTimer timer(timings, "to_base");
  TransformToBase(cloud_sensor, view.segmentation, T_base_sensor, config.threads, view);
  FlattenSegments(view);
  view.robot_profile_json = RobotProfileToJson(profile).dump();
  return view;
}

Result<Eigen::MatrixXf> ComputeFeatures(const SegmentedView& view, const Cloud& cloud_sensor,
                                        const FeatureExtractor& extractor, StageTimings* timings) {
  StageTimer timer(timings, "features");
  return extractor.Compute(view.AbiView(cloud_sensor.rgb));
}

JointView JoinViews(const std::vector<SegmentedCloud>& views) {
  JointView out;
  SegmentedView& joint = out.view;
  const bool every_view_coloured =
      std::all_of(views.begin(), views.end(), [](const SegmentedCloud& v) {
        return v.cloud_sensor.has_rgb() &&
               v.cloud_sensor.rgb.size() == v.segmented.points_base.size();
      });
  joint.segment_offsets.assign(1, 0);
  if (!views.empty()) {
    joint.sensor_origin_base = views.front().segmented.sensor_origin_base;
    joint.robot_profile_json = views.front().segmented.robot_profile_json;
  }
  for (const SegmentedCloud& each : views) {
    const SegmentedView& view = each.segmented;
    const auto first_point = static_cast<uint32_t>(joint.points_base.size());
    const uint32_t first_sample = joint.segment_offsets.back();
    joint.points_base.insert(joint.points_base.end(), view.points_base.begin(),
                             view.points_base.end());
    joint.normals_base.insert(joint.normals_base.end(), view.normals_base.begin(),
                              view.normals_base.end());
    for (uint32_t index : view.segment_samples)
      joint.segment_samples.push_back(first_point + index);
    for (size_t s = 1; s < view.segment_offsets.size(); ++s) {
      joint.segment_offsets.push_back(first_sample + view.segment_offsets[s]);
    }
    joint.centroids_base.insert(joint.centroids_base.end(), view.centroids_base.begin(),
                                view.centroids_base.end());
    if (every_view_coloured) {
      out.rgb.insert(out.rgb.end(), each.cloud_sensor.rgb.begin(), each.cloud_sensor.rgb.end());
    }
  }
  return out;
}

Result<std::vector<Eigen::MatrixXf>> ComputeSceneFeatures(const std::vector<SegmentedCloud>& views,
                                                          const FeatureExtractor& extractor,
                                                          StageTimings* timings) {
  if (views.size() == 1) {
    auto features = ComputeFeatures(views[0].segmented, views[0].cloud_sensor, extractor, timings);
    if (!features.ok()) return features.status();
    return std::vector<Eigen::MatrixXf>{std::move(features).value()};
  }
  StageTimer timer(timings, "features");
  std::vector<affmap_segmented_view> abi_views;
  for (const SegmentedCloud& view : views) {
    abi_views.push_back(view.segmented.AbiView(view.cloud_sensor.rgb));
  }
  if (!extractor.has_scene_plugins()) return extractor.ComputeScene(abi_views, nullptr);
  const JointView joint = JoinViews(views);
  const affmap_segmented_view joint_abi = joint.view.AbiView(joint.rgb);
  return extractor.ComputeScene(abi_views, &joint_abi);
}

}  // namespace affmap
