// The pipeline record a model file keeps: what it holds, and the differences a model trained
// under another configuration reports, by setting.
#include "pipeline/pipeline_record.h"

#include <gtest/gtest.h>

namespace affmap {
namespace {

/// A model file trained under config (only its pipeline record matters here).
ModelFile TrainedUnder(const PipelineConfig& config) {
  ModelFile model;
  model.pipeline = PipelineRecord(config);
  return model;
}

TEST(PipelineRecordTest, HoldsEverySegmentationSettingAndThePluginConfigsWithoutThreads) {
  PipelineConfig config;
  config.context_features_json = R"({"grouping": "rules", "threads": 1})";
  const nlohmann::json record = PipelineRecord(config);
  EXPECT_EQ(record["segmentation"]["grid_step_px"], 2);
  EXPECT_DOUBLE_EQ(record["segmentation"]["smoothness_angle_deg"].get<double>(), 7.0);
  EXPECT_FALSE(record["segmentation"].contains("threads"));
  EXPECT_EQ(record["use_color_features"], true);
  EXPECT_EQ(record["context_across_views"], true);
  EXPECT_EQ(record["features_paper"], nlohmann::json::object());
  EXPECT_EQ(record["features_context"], (nlohmann::json{{"grouping", "rules"}}));
}

TEST(PipelineRecordTest, TheSameConfigurationOrAnotherPluginThreadCountDiffersInNothing) {
  PipelineConfig trained;
  PipelineConfig running;
  EXPECT_TRUE(PipelineDifferences(TrainedUnder(trained), running).empty());
  running.context_features_json = R"({"threads": 4})";
  EXPECT_TRUE(PipelineDifferences(TrainedUnder(trained), running).empty());
}

TEST(PipelineRecordTest, TheColourPluginsConfigCountsOnlyWhenItRuns) {
  PipelineConfig trained;
  trained.use_color_features = false;
  trained.color_features_json = R"({"bins": 8})";
  PipelineConfig running = trained;
  running.color_features_json = "{}";
  EXPECT_TRUE(PipelineDifferences(TrainedUnder(trained), running).empty());
  trained.use_color_features = running.use_color_features = true;
  EXPECT_EQ(
      PipelineDifferences(TrainedUnder(trained), running),
      (std::vector<std::string>{"features_color.bins: trained with 8, this run uses its default"}));
}

TEST(PipelineRecordTest, NamesEachSettingThatDiffersWithBothValues) {
  PipelineConfig trained;
  trained.context_features_json = R"({"grouping": "rules"})";
  trained.segmentation.smoothness_angle_deg = 5.0;
  PipelineConfig running;
  running.use_color_features = false;
  const std::vector<std::string> differences = PipelineDifferences(TrainedUnder(trained), running);
  ASSERT_EQ(differences.size(), 3u);
  EXPECT_EQ(differences[0],
            "features_context.grouping: trained with \"rules\", this run uses its default");
  EXPECT_EQ(differences[1],
            "segmentation.smoothness_angle_deg: trained with 5.0, this run uses 7.0");
  EXPECT_EQ(differences[2], "use_color_features: trained with true, this run uses false");
}

TEST(PipelineRecordTest, AModelFileWithoutARecordDiffersInNothing) {
  PipelineConfig running;
  running.context_features_json = R"({"grouping": "rules"})";
  const ModelFile older;  // no "pipeline" in its file
  EXPECT_TRUE(PipelineDifferences(older, running).empty());
}

TEST(PipelineRecordTest, ARecordWithoutTheViewsKeyWasTrainedWithEachViewAlone) {
  ModelFile older = TrainedUnder(PipelineConfig{});
  older.pipeline.erase("context_across_views");
  EXPECT_EQ(
      PipelineDifferences(older, PipelineConfig{}),
      (std::vector<std::string>{"context_across_views: trained with false, this run uses true"}));
  PipelineConfig alone;
  alone.context_across_views = false;
  EXPECT_TRUE(PipelineDifferences(older, alone).empty());
}

TEST(PipelineRecordTest, ARecordWithoutTheResidualRadiusRegroupedUnbounded) {
  ModelFile older = TrainedUnder(PipelineConfig{});
  older.pipeline["segmentation"].erase("max_residual_radius_m");
  EXPECT_TRUE(PipelineDifferences(older, PipelineConfig{}).empty());
  PipelineConfig bounded;
  bounded.segmentation.max_residual_radius_m = 0.6;
  EXPECT_EQ(PipelineDifferences(older, bounded),
            (std::vector<std::string>{
                "segmentation.max_residual_radius_m: trained with 0.0, this run uses 0.6"}));
}

}  // namespace
}  // namespace affmap
