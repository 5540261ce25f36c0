#include "pipeline/labelled_rows.h"

#include <nlohmann/json.hpp>
#include <ostream>

#include "pipeline/scene_views.h"

namespace affmap {
namespace {

bool SameProfile(const RobotProfile& a, const RobotProfile& b) {
  return RobotProfileToJson(a) == RobotProfileToJson(b);
}

/// True when Table II scores the scene's object: it is in scene.json and not "evaluate": false.
bool IsScored(const Scene& scene, uint32_t object_id) {
  const SceneObject* object = scene.FindObject(object_id);
  return object != nullptr && object->evaluate;
}

struct RowBuffer {
  std::vector<std::vector<float>> features;
  LabelledRows rows;
};

/// The rows of one view's scored segments.
void AddViewRows(const Scene& scene, int scene_index, int view_index, const SegmentedCloud& view,
                 const Eigen::MatrixXf& features, RowBuffer& buffer) {
  const Segmentation& segmentation = view.segmented.segmentation;
  const SegmentObjectPoints counts =
      CountSegmentObjectPoints(segmentation.point_segment, view.cloud_sensor.label,
                               static_cast<size_t>(segmentation.num_segments()));
  const std::vector<uint32_t> majority = MajorityObjects(counts);
  buffer.rows.segmentation.AddView(counts, majority,
                                   [&scene](uint32_t id) { return IsScored(scene, id); });
  for (size_t s = 0; s < majority.size(); ++s) {
    if (!IsScored(scene, majority[s])) continue;
    const SceneObject& object = *scene.FindObject(majority[s]);
    const Eigen::VectorXf row = features.row(static_cast<Eigen::Index>(s)).transpose();
    buffer.features.emplace_back(row.data(), row.data() + row.size());
    buffer.rows.truth.push_back(object.labels);
    buffer.rows.group.push_back(scene_index);
    buffer.rows.origin.push_back({scene_index, view_index, static_cast<int>(s), object.id});
  }
}

/// Every view of a scene segmented, then featurised together (ComputeSceneFeatures).
Status AddScene(const Scene& scene, int scene_index, const FeatureExtractor& extractor,
                const PipelineConfig& config, RowBuffer& buffer) {
  auto views = ReadSegmentedViews(scene, config, LabelField::kRequired);
  if (!views.ok()) return views.status();
  auto features = ComputeSceneFeatures(*views, extractor);
  if (!features.ok()) return features.status();
  for (size_t v = 0; v < views->size(); ++v) {
    AddViewRows(scene, scene_index, static_cast<int>(v), (*views)[v], (*features)[v], buffer);
  }
  return Status::Ok();
}

}  // namespace

Result<LabelledRows> BuildLabelledRows(const std::vector<std::filesystem::path>& scene_folders,
                                       const FeatureExtractor& extractor,
                                       const PipelineConfig& config, std::ostream& progress) {
  RowBuffer buffer;
  buffer.rows.feature_names = extractor.feature_names();
  for (size_t i = 0; i < scene_folders.size(); ++i) {
    auto scene = LoadScene(scene_folders[i]);
    if (!scene.ok()) return scene.status();
    if (scene->objects.empty()) {
      return Status(ErrorCode::kInvalidArgument,
                    scene_folders[i].string() + " has no labelled objects");
    }
    if (i == 0) {
      buffer.rows.profile = scene->profile;
    } else if (!SameProfile(scene->profile, buffer.rows.profile)) {
      return Status(ErrorCode::kInvalidArgument,
                    scene_folders[i].string() + " is labelled for another robot profile than " +
                        scene_folders[0].string() + ": one model serves one profile");
    }
    const int scene_index = static_cast<int>(buffer.rows.scene_names.size());
    buffer.rows.scene_names.push_back(scene->name);
    if (Status s = AddScene(*scene, scene_index, extractor, config, buffer); !s.ok()) {
      return Status(s.code(), scene_folders[i].string() + ": " + s.message());
    }
    progress << "[" << (i + 1) << "/" << scene_folders.size() << "] " << scene->name << ": "
             << buffer.rows.truth.size() << " segments so far\n";
  }
  const size_t cols = buffer.rows.feature_names.size();
  buffer.rows.features.resize(static_cast<Eigen::Index>(buffer.features.size()),
                              static_cast<Eigen::Index>(cols));
  for (size_t r = 0; r < buffer.features.size(); ++r) {
    for (size_t c = 0; c < cols; ++c) buffer.rows.features(r, c) = buffer.features[r][c];
  }
  return std::move(buffer.rows);
}

Status AppendLabelledRows(LabelledRows& into, LabelledRows more,
                          std::optional<int> train_only_group) {
  if (train_only_group && *train_only_group >= 0) {
    return Status(ErrorCode::kInvalidArgument,
                  "train-only group " + std::to_string(*train_only_group) + " is not negative");
  }
  if (more.feature_names != into.feature_names) {
    return Status(ErrorCode::kInvalidArgument, "rows to append have other feature columns");
  }
  if (!into.scene_names.empty() && !SameProfile(more.profile, into.profile)) {
    return Status(ErrorCode::kInvalidArgument,
                  "scenes labelled for different robot profiles: one model serves one profile");
  }
  if (into.scene_names.empty()) into.profile = more.profile;
  const int scene_offset = static_cast<int>(into.scene_names.size());
  const Eigen::Index old_rows = into.features.rows();
  into.features.conservativeResize(old_rows + more.features.rows(),
                                   static_cast<Eigen::Index>(into.feature_names.size()));
  into.features.bottomRows(more.features.rows()) = more.features;
  for (size_t r = 0; r < more.truth.size(); ++r) {
    into.truth.push_back(more.truth[r]);
    into.group.push_back(train_only_group ? *train_only_group : more.group[r] + scene_offset);
    RowOrigin origin = more.origin[r];
    origin.scene += scene_offset;
    into.origin.push_back(origin);
  }
  for (auto& name : more.scene_names) into.scene_names.push_back(std::move(name));
  if (!train_only_group) into.segmentation.Add(more.segmentation);
  return Status::Ok();
}

}  // namespace affmap
