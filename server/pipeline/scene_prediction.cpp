#include "pipeline/scene_prediction.h"

#include <chrono>
#include <nlohmann/json.hpp>

#include "pipeline/scene_views.h"

namespace affmap {
namespace {

nlohmann::json ProbabilitiesToJson(const LabelProbabilities& p) {
  nlohmann::json out = nlohmann::json::object();
  for (int l = 0; l < kNumLabels; ++l) out[std::string(kLabelNames[l])] = p[l];
  return out;
}

/// The segment's sample points in the map frame, for the merge.
std::vector<Eigen::Vector3f> SamplesInWorld(const SegmentedView& view, int segment,
                                            const Eigen::Isometry3f& T_world_base) {
  std::vector<Eigen::Vector3f> points;
  for (uint32_t i = view.segment_offsets[segment]; i < view.segment_offsets[segment + 1]; ++i) {
    points.push_back(T_world_base * view.points_base[view.segment_samples[i]]);
  }
  return points;
}

/// Scores every segment of a featurised view.
Result<ViewPrediction> ScoreView(const Cloud& cloud, const SegmentedView& segmented,
                                 const Eigen::MatrixXf& features, const AffordanceModel& model,
                                 const ScenePredictionOptions& options, StageTimings timings) {
  ViewPrediction out;
  out.width = cloud.width;
  out.height = cloud.height;
  out.timings_ms = std::move(timings);
  const auto start = std::chrono::steady_clock::now();
  auto probabilities = model.Predict(features);
  if (!probabilities.ok()) return probabilities.status();
  out.timings_ms["classify"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const Segmentation& segmentation = segmented.segmentation;
  for (int s = 0; s < segmentation.num_segments(); ++s) {
    SegmentPrediction segment;
    segment.id = s;
    segment.probabilities = (*probabilities)[s];
    segment.entropy = LabelEntropy(segment.probabilities, options.entropy_form);
    segment.centroid_base = segmented.centroids_base[s];
    segment.num_points = segmentation.segment_point_counts[s];
    out.segments.push_back(segment);
  }
  out.point_segment = segmentation.point_segment;
  return out;
}

}  // namespace

Result<ViewPrediction> PredictView(const Cloud& cloud, const Pose& T_base_sensor,
                                   const RobotProfile& profile, const FeatureExtractor& extractor,
                                   const AffordanceModel& model,
                                   const ScenePredictionOptions& options,
                                   SegmentedView* segmented_out, Eigen::MatrixXf* features_out) {
  StageTimings timings;
  auto segmented = SegmentView(cloud, T_base_sensor, profile, options.pipeline, &timings);
  if (!segmented.ok()) return segmented.status();
  auto features = ComputeFeatures(*segmented, cloud, extractor, &timings);
  if (!features.ok()) return features.status();
  auto out = ScoreView(cloud, *segmented, *features, model, options, std::move(timings));
  if (!out.ok()) return out.status();
  if (segmented_out != nullptr) *segmented_out = std::move(segmented).value();
  if (features_out != nullptr) *features_out = std::move(features).value();
  return out;
}

Result<ScenePrediction> PredictScene(const Scene& scene, const FeatureExtractor& extractor,
                                     const AffordanceModel& model,
                                     const ScenePredictionOptions& options) {
  std::vector<StageTimings> timings;
  auto views = ReadSegmentedViews(scene, options.pipeline, LabelField::kOptional, &timings);
  if (!views.ok()) return views.status();
  // The scene's feature time, its views together or one by one, goes to the first view's record.
  auto features =
      ComputeSceneFeatures(*views, extractor, timings.empty() ? nullptr : &timings.front());
  if (!features.ok()) return features.status();
  ScenePrediction out;
  MultiViewMerger merger(options.merge);
  const Eigen::Isometry3f T_world_base = scene.T_world_base.ToIsometry().cast<float>();
  std::vector<LabelProbabilities> labels;
  std::vector<int64_t> members;
  for (int v = 0; v < static_cast<int>(views->size()); ++v) {
    const SegmentedCloud& view = (*views)[v];
    auto prediction = ScoreView(view.cloud_sensor, view.segmented, (*features)[v], model, options,
                                std::move(timings[v]));
    const std::string& file = scene.views[v].file;
    if (!prediction.ok())
      return Status(prediction.status().code(), file + ": " + prediction.status().message());
    prediction->file = file;
    std::vector<ViewSegment> merge_segments;
    for (const SegmentPrediction& s : prediction->segments) {
      merge_segments.push_back({s.id, SamplesInWorld(view.segmented, s.id, T_world_base),
                                s.probabilities, static_cast<int64_t>(s.num_points)});
      labels.push_back(s.probabilities);
      members.push_back(v * kMemberIdViewStride + s.id);
    }
    if (Status merged = merger.AddView(v, std::move(merge_segments)); !merged.ok()) return merged;
    out.views.push_back(std::move(prediction).value());
  }
  out.objects = merger.Objects();
  if (!labels.empty()) {
    auto tree = BuildKMeansTree(labels, members, options.tree);
    if (!tree.ok()) return tree.status();
    out.tree = std::move(tree).value();
  }
  return out;
}

nlohmann::json ScenePredictionToJson(const ScenePrediction& prediction) {
  nlohmann::json views = nlohmann::json::array();
  for (const ViewPrediction& view : prediction.views) {
    nlohmann::json segments = nlohmann::json::array();
    for (const SegmentPrediction& s : view.segments) {
      segments.push_back({{"id", s.id}, {"probabilities", ProbabilitiesToJson(s.probabilities)},
                          {"entropy", s.entropy},
                          {"centroid_base", {s.centroid_base.x(), s.centroid_base.y(), s.centroid_base.z()}},
                          {"num_points", s.num_points}});
    }
    views.push_back({{"file", view.file}, {"width", view.width}, {"height", view.height},
                     {"point_segment", view.point_segment}, {"segments", segments},
                     {"timings_ms", view.timings_ms}});
  }
  nlohmann::json objects = nlohmann::json::array();
  for (const MergedObject& object : prediction.objects) {
    nlohmann::json members = nlohmann::json::array();
    for (const SegmentKey& key : object.members) members.push_back({key.view_index, key.segment_id});
    objects.push_back({{"id", object.id}, {"members", members},
                       {"probabilities", ProbabilitiesToJson(object.probabilities)},
                       {"entropy", object.entropy}, {"num_points", object.num_points}});
  }
  return {{"views", views}, {"objects", objects}, {"tree", KMeansTreeToJson(prediction.tree)}};
}

}  // namespace affmap
