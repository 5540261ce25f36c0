// End to end on a generated scene: synth -> segment -> features -> default model -> merge, tree.
#include "pipeline/scene_prediction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "generated_scene.h"
#include "learning/metrics.h"
#include "learning/monotone_constraints.h"
#include "pipeline/labelled_rows.h"

namespace affmap {
namespace {

namespace fs = std::filesystem;

/// The built-in plugins and the embedded default model, with default options.
struct DefaultPipeline {
  ScenePredictionOptions options;
  FeatureExtractor extractor;
  AffordanceModel model;
};

/// The default pipeline, or why it could not be set up.
Result<DefaultPipeline> MakeDefaultPipeline() {
  const ScenePredictionOptions options;
  auto extractor = BuiltinFeatureExtractor(options.pipeline);
  if (!extractor.ok()) return extractor.status();
  auto model_file = EmbeddedDefaultModel();
  if (!model_file.ok()) return model_file.status();
  auto model = AffordanceModel::Create(*model_file, extractor->feature_names());
  if (!model.ok()) return model.status();
  return DefaultPipeline{options, std::move(extractor).value(), std::move(model).value()};
}

TEST(ScenePredictionTest, DefaultModelPredictsAGeneratedScene) {
  const Scene scene = GeneratedScene(4242, "affmap_pipeline_test");  // not a default-model seed
  ASSERT_FALSE(scene.views.empty());

  auto pipeline = MakeDefaultPipeline();
  ASSERT_TRUE(pipeline.ok()) << pipeline.status().ToString();
  auto prediction = PredictScene(scene, pipeline->extractor, pipeline->model, pipeline->options);
  ASSERT_TRUE(prediction.ok()) << prediction.status().ToString();
  ASSERT_EQ(prediction->views.size(), 2u);
  for (const auto& view : prediction->views) {
    EXPECT_EQ(view.point_segment.size(), 640u * 480u);
    EXPECT_GT(view.segments.size(), 5u);
    for (const auto& s : view.segments) {
      EXPECT_GE(s.entropy, 0.0);
      EXPECT_LE(s.entropy, 6 * std::log(2.0) + 1e-9);
    }
  }
  EXPECT_GT(prediction->objects.size(), 0u);
  // Algorithm 1 runs over every segment of the scene. Whether its root splits depends on the
  // label vectors (kEveryChildLower refuses a split that leaves one child's entropy higher), and
  // builds that generate this scene with other rounding differ there: the known answers of the
  // split are in the grouping tests.
  size_t segments = 0;
  for (const auto& view : prediction->views) segments += view.segments.size();
  ASSERT_FALSE(prediction->tree.nodes().empty());
  EXPECT_EQ(prediction->tree.nodes().front().members.size(), segments);

  // Against the scene's own labels the default model beats the paper's plain re-implementation
  // (class-weighted average 0.72 precision) on this unseen scene.
  std::ostringstream progress;
  auto rows =
      BuildLabelledRows({scene.folder}, pipeline->extractor, pipeline->options.pipeline, progress);
  ASSERT_TRUE(rows.ok()) << rows.status().ToString();
  auto probabilities = pipeline->model.Predict(rows->features);
  ASSERT_TRUE(probabilities.ok());
  auto table = ComputeTable2(rows->truth, *probabilities);
  ASSERT_TRUE(table.ok());
  EXPECT_GT(table->average_weighted.precision, 0.80);
  EXPECT_GT(table->average_weighted.recall, 0.80);
  fs::remove_all(scene.folder.parent_path());
}

// The physical set leaves out features the layout lacks, so a renamed feature would drop out
// of it silently: every name it gives must be one of the built-in plugins'.
TEST(ScenePredictionTest, ThePhysicalMonotoneSetNamesBuiltInFeatures) {
  auto extractor = BuiltinFeatureExtractor(ScenePredictionOptions{}.pipeline);
  ASSERT_TRUE(extractor.ok()) << extractor.status().message();
  const auto& names = extractor->feature_names();
  size_t constrained = 0;
  const nlohmann::json physical = PhysicalMonotoneConstraints();
  for (const auto& [label, features] : physical.items()) {
    for (const auto& [feature, sign] : features.items()) {
      EXPECT_NE(std::find(names.begin(), names.end(), feature), names.end())
          << label << ": " << feature;
      ++constrained;
    }
  }
  EXPECT_EQ(constrained, 4u * 10u + 3u);
}

TEST(ScenePredictionTest, RowsOfScenesLabelledForDifferentProfilesAreRefused) {
  RobotProfile small_robot;
  small_robot.name = "small";
  small_robot.lift_max_height_m = 0.4;
  const Scene pr2 = GeneratedScene(4244, "affmap_profile_test_a");
  const Scene small = GeneratedScene(4245, "affmap_profile_test_b", small_robot);
  ASSERT_FALSE(pr2.views.empty());
  ASSERT_FALSE(small.views.empty());
  auto extractor = BuiltinFeatureExtractor(PipelineConfig{});
  ASSERT_TRUE(extractor.ok());
  std::ostringstream progress;
  auto one = BuildLabelledRows({small.folder}, *extractor, PipelineConfig{}, progress);
  ASSERT_TRUE(one.ok()) << one.status().ToString();
  EXPECT_EQ(one->profile.name, "small");  // the model trained on them records this profile
  EXPECT_DOUBLE_EQ(one->profile.lift_max_height_m, 0.4);
  auto mixed =
      BuildLabelledRows({pr2.folder, small.folder}, *extractor, PipelineConfig{}, progress);
  ASSERT_FALSE(mixed.ok());
  EXPECT_NE(mixed.status().message().find("another robot profile"), std::string::npos);
  fs::remove_all(pr2.folder.parent_path());
  fs::remove_all(small.folder.parent_path());
}

/// Marks every table of the scene folder "evaluate": false in its scene.json.
void StopScoringTables(const fs::path& folder) {
  nlohmann::json scene;
  std::ifstream(folder / "scene.json") >> scene;
  for (auto& object : scene["objects"]) {
    if (object.value("class", "") == "table") object["evaluate"] = false;
  }
  std::ofstream(folder / "scene.json") << scene.dump();
}

TEST(ScenePredictionTest, SegmentationFiguresCountTheScoredSegmentsAndPoints) {
  const Scene scene = GeneratedScene(4249, "affmap_quality_test");
  ASSERT_FALSE(scene.views.empty());
  auto extractor = BuiltinFeatureExtractor(PipelineConfig{});
  ASSERT_TRUE(extractor.ok());
  std::ostringstream progress;
  auto all = BuildLabelledRows({scene.folder}, *extractor, PipelineConfig{}, progress);
  ASSERT_TRUE(all.ok()) << all.status().ToString();
  EXPECT_EQ(all->segmentation.views, scene.views.size());
  EXPECT_EQ(all->segmentation.segments, all->truth.size());  // one row per scored segment
  EXPECT_EQ(all->segmentation.unscored_segment_points, 0u);
  StopScoringTables(scene.folder);
  auto no_tables = BuildLabelledRows({scene.folder}, *extractor, PipelineConfig{}, progress);
  ASSERT_TRUE(no_tables.ok()) << no_tables.status().ToString();
  EXPECT_LT(no_tables->truth.size(), all->truth.size());
  EXPECT_EQ(no_tables->segmentation.segments, no_tables->truth.size());
  EXPECT_LT(no_tables->segmentation.labelled_points, all->segmentation.labelled_points);
  EXPECT_LT(no_tables->segmentation.object_views, all->segmentation.object_views);
  fs::remove_all(scene.folder.parent_path());
}

TEST(ScenePredictionTest, AppendedTrainOnlyRowsKeepTheirOriginAndNeedTheSameProfile) {
  RobotProfile small_robot;
  small_robot.name = "small";
  const Scene scored = GeneratedScene(4246, "affmap_append_test_a");
  const Scene extra = GeneratedScene(4247, "affmap_append_test_b");
  const Scene other_profile = GeneratedScene(4248, "affmap_append_test_c", small_robot);
  auto extractor = BuiltinFeatureExtractor(PipelineConfig{});
  ASSERT_TRUE(extractor.ok());
  std::ostringstream progress;
  auto rows = BuildLabelledRows({scored.folder}, *extractor, PipelineConfig{}, progress);
  auto extra_rows = BuildLabelledRows({extra.folder}, *extractor, PipelineConfig{}, progress);
  auto small_rows =
      BuildLabelledRows({other_profile.folder}, *extractor, PipelineConfig{}, progress);
  ASSERT_TRUE(rows.ok() && extra_rows.ok() && small_rows.ok());
  const size_t scored_count = rows->truth.size(), extra_count = extra_rows->truth.size();
  const size_t scored_views = rows->segmentation.views;
  ASSERT_GT(scored_views, 0u);
  EXPECT_GT(rows->segmentation.labelled_points, rows->segmentation.unsegmented_points);
  ASSERT_GT(scored_count, 0u);
  ASSERT_GT(extra_count, 0u);
  const Eigen::VectorXf last_extra_row = extra_rows->features.row(extra_count - 1).transpose();
  const Eigen::VectorXf first_row = rows->features.row(0).transpose();
  ASSERT_TRUE(AppendLabelledRows(*rows, std::move(*extra_rows), kTrainOnlyGroup).ok());
  ASSERT_EQ(rows->truth.size(), scored_count + extra_count);
  ASSERT_EQ(static_cast<size_t>(rows->features.rows()), scored_count + extra_count);
  EXPECT_EQ(rows->scene_names.size(), 2u);
  EXPECT_EQ(rows->group[0], 0);
  EXPECT_EQ(rows->group.back(), -1);
  EXPECT_EQ(rows->origin.back().scene, 1);
  EXPECT_EQ(Eigen::VectorXf(rows->features.bottomRows(1).transpose()), last_extra_row);
  EXPECT_EQ(Eigen::VectorXf(rows->features.row(0).transpose()), first_row);  // kept
  EXPECT_EQ(rows->segmentation.views, scored_views);  // train-only views are not scored
  // Scored rows appended keep their own scene as their group, past the scenes before them.
  auto more_scored = BuildLabelledRows({extra.folder}, *extractor, PipelineConfig{}, progress);
  ASSERT_TRUE(more_scored.ok());
  ASSERT_TRUE(AppendLabelledRows(*rows, std::move(*more_scored), std::nullopt).ok());
  EXPECT_EQ(rows->group.back(), 2);
  EXPECT_GT(rows->segmentation.views, scored_views);
  EXPECT_EQ(rows->origin.back().scene, 2);
  EXPECT_EQ(rows->scene_names.size(), 3u);
  const size_t before_refusal = rows->truth.size();
  const Status refused = AppendLabelledRows(*rows, std::move(*small_rows), kTrainOnlyGroup);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("robot profiles"), std::string::npos);
  EXPECT_EQ(rows->truth.size(), before_refusal);  // nothing appended
  // A member's own train-only group is kept; a group that would be scored is refused.
  auto member_rows = BuildLabelledRows({extra.folder}, *extractor, PipelineConfig{}, progress);
  auto scored_group_rows = member_rows;
  ASSERT_TRUE(member_rows.ok());
  ASSERT_TRUE(AppendLabelledRows(*rows, std::move(*member_rows), -3).ok());
  EXPECT_EQ(rows->group.back(), -3);
  EXPECT_EQ(rows->group[before_refusal], -3);
  const size_t before_scored_group = rows->truth.size();
  const Status not_negative = AppendLabelledRows(*rows, std::move(*scored_group_rows), 0);
  EXPECT_EQ(not_negative.message(), "train-only group 0 is not negative");
  EXPECT_EQ(rows->truth.size(), before_scored_group);
  for (const Scene* scene : {&scored, &extra, &other_profile}) {
    fs::remove_all(scene->folder.parent_path());
  }
}

// A view file cut short is refused with its name in the scene (folders too) said once, then
// what is wrong.
TEST(ScenePredictionTest, ATruncatedViewIsNamedOnceInTheError) {
  Scene scene = GeneratedScene(4250, "affmap_truncated_view_test");
  ASSERT_EQ(scene.views.size(), 2u);
  fs::create_directories(scene.folder / "clouds");
  const std::string moved = "clouds/" + scene.views[1].file;
  fs::rename(scene.folder / scene.views[1].file, scene.folder / moved);
  scene.views[1].file = moved;
  const fs::path view1 = scene.folder / moved;
  fs::resize_file(view1, fs::file_size(view1) / 2);
  auto pipeline = MakeDefaultPipeline();
  ASSERT_TRUE(pipeline.ok()) << pipeline.status().ToString();
  auto prediction = PredictScene(scene, pipeline->extractor, pipeline->model, pipeline->options);
  ASSERT_FALSE(prediction.ok());
  const std::string message = prediction.status().message();
  const std::string name = scene.views[1].file + ": ";
  EXPECT_EQ(message.find(name), 0u) << message;
  EXPECT_EQ(message.find(name, name.size()), std::string::npos) << message;
}

TEST(ScenePredictionTest, TheModelFilesOffsetsShiftEveryLabelsLogOdds) {
  auto model_file = EmbeddedDefaultModel();
  ASSERT_TRUE(model_file.ok());
  const std::vector<std::string> names = model_file->feature_names;
  // At the standardisation's means every label's probability is that of its intercept: away
  // from 0 and 1, where float probabilities would saturate.
  const std::vector<float> means =
      model_file->parameters.at("standardization").at("mean").get<std::vector<float>>();
  ASSERT_EQ(means.size(), names.size());
  const Eigen::MatrixXf rows =
      Eigen::Map<const Eigen::RowVectorXf>(means.data(), static_cast<Eigen::Index>(means.size()));
  auto plain = AffordanceModel::Create(*model_file, names);
  ASSERT_TRUE(plain.ok()) << plain.status().ToString();
  model_file->log_odds_offsets = {1, -1, 0.5, 0, 2, -2};
  auto shifted = AffordanceModel::Create(*model_file, names);
  ASSERT_TRUE(shifted.ok()) << shifted.status().ToString();
  auto before = plain->Predict(rows), after = shifted->Predict(rows);
  ASSERT_TRUE(before.ok() && after.ok());
  const auto log_odds = [](double p) { return std::log(p / (1 - p)); };
  for (size_t r = 0; r < before->size(); ++r) {
    for (int label = 0; label < kNumLabels; ++label) {
      EXPECT_NEAR(log_odds((*after)[r][label]) - log_odds((*before)[r][label]),
                  model_file->log_odds_offsets[label], 1e-3)
          << r << " " << label;
    }
  }
}

TEST(ScenePredictionTest, ModelRefusesAnotherFeatureLayout) {
  auto model_file = EmbeddedDefaultModel();
  ASSERT_TRUE(model_file.ok());
  auto model = AffordanceModel::Create(*model_file, {"scatter", "linearity"});
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.status().code(), ErrorCode::kInvalidValue);
}

}  // namespace
}  // namespace affmap
