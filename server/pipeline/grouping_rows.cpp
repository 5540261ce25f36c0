#include "pipeline/grouping_rows.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "features_context/object_hypotheses.h"
#include "features_context/segment_pairs.h"
#include "pipeline/scene_views.h"
#include "pipeline/segmentation_quality.h"

namespace affmap {
namespace {

/// The rows of one labelled view, appended to blocks and same_object.
Status AddViewRows(const Scene& scene, const SceneView& view, const PipelineConfig& config,
                   const plugins::HypothesisConfig& grouping, std::vector<Eigen::MatrixXf>& blocks,
                   std::vector<uint8_t>& same_object) {
  auto read = ReadSegmentedView(scene, view, config, LabelField::kRequired);
  if (!read.ok()) return read.status();
  const Cloud& cloud = read->cloud_sensor;
  const Segmentation& segmentation = read->segmented.segmentation;
  const std::vector<uint32_t> majority = MajorityObjects(CountSegmentObjectPoints(
      segmentation.point_segment, cloud.label, static_cast<size_t>(segmentation.num_segments())));
  const affmap_segmented_view abi = read->segmented.AbiView(cloud.rgb);
  try {
    const auto stats = plugins::ComputeSegmentStats(abi);
    plugins::GroupingPairRows rows = plugins::BuildGroupingPairRows(
        abi, stats, plugins::ProfileLimitsFromJson(abi.robot_profile_json), grouping, majority);
    same_object.insert(same_object.end(), rows.same_object.begin(), rows.same_object.end());
    blocks.push_back(std::move(rows.features));
  } catch (const std::exception& error) {
    return Status(ErrorCode::kInvalidArgument, view.file + ": " + error.what());
  }
  return Status::Ok();
}

/// The grouping's tuning from the pipeline config's "features_context" object, as the plugin
/// reads it, so that the pairs are those the plugin will score.
Result<plugins::HypothesisConfig> GroupingConfig(const PipelineConfig& config) {
  try {
    return plugins::HypothesisConfigFromJson(nlohmann::json::parse(config.context_features_json));
  } catch (const std::exception& error) {
    return Status(ErrorCode::kInvalidValue, std::string("features_context: ") + error.what());
  }
}

}  // namespace

const std::vector<std::string>& GroupingFeatureNames() { return plugins::PairFeatureNames(); }

Result<GroupingRows> BuildGroupingRows(const std::vector<std::filesystem::path>& scene_folders,
                                       const PipelineConfig& config, std::ostream& progress) {
  auto grouping = GroupingConfig(config);
  if (!grouping.ok()) return grouping.status();
  GroupingRows out;
  std::vector<Eigen::MatrixXf> blocks;
  for (size_t i = 0; i < scene_folders.size(); ++i) {
    auto scene = LoadScene(scene_folders[i]);
    if (!scene.ok()) return scene.status();
    for (const SceneView& view : scene->views) {
      if (Status added = AddViewRows(*scene, view, config, *grouping, blocks, out.same_object); !added.ok()) {
        return Status(added.code(), scene_folders[i].string() + ": " + added.message());
      }
      ++out.views;
    }
    progress << "[" << (i + 1) << "/" << scene_folders.size() << "] " << scene->name << ": "
             << out.same_object.size() << " pairs so far\n";
  }
  out.features.resize(static_cast<Eigen::Index>(out.same_object.size()),
                      static_cast<Eigen::Index>(GroupingFeatureNames().size()));
  Eigen::Index row = 0;
  for (const Eigen::MatrixXf& block : blocks) {
    out.features.middleRows(row, block.rows()) = block;
    row += block.rows();
  }
  return out;
}

}  // namespace affmap
