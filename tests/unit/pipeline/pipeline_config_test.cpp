// The pipeline's --config JSON: known keys are read and checked, anything else is refused with
// a message naming the key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pipeline/view_pipeline.h"

namespace affmap {
namespace {

using nlohmann::json;

/// The error message of a config that must be refused.
std::string RefusalOf(const json& config) {
  auto parsed = PipelineConfigFromJson(config);
  EXPECT_FALSE(parsed.ok()) << config.dump();
  return parsed.ok() ? "" : parsed.status().message();
}

TEST(PipelineConfigTest, EmptyObjectGivesTheDefaults) {
  auto config = PipelineConfigFromJson(json::object());
  ASSERT_TRUE(config.ok()) << config.status().ToString();
  EXPECT_EQ(config->threads, 2);
  EXPECT_TRUE(config->use_color_features);
  EXPECT_TRUE(config->context_across_views);
  EXPECT_EQ(config->segmentation.grid_step_px, SegmentationConfig{}.grid_step_px);
}

TEST(PipelineConfigTest, ReadsThreadsColourAndSegmentationKeys) {
  auto config = PipelineConfigFromJson(
      {{"threads", 3},
       {"use_color_features", false},
       {"context_across_views", false},
       {"segmentation", {{"smoothness_angle_deg", 5.5}, {"min_segment_points", 40}}}});
  ASSERT_TRUE(config.ok()) << config.status().ToString();
  EXPECT_EQ(config->threads, 3);
  EXPECT_FALSE(config->use_color_features);
  EXPECT_FALSE(config->context_across_views);
  EXPECT_DOUBLE_EQ(config->segmentation.smoothness_angle_deg, 5.5);
  EXPECT_EQ(config->segmentation.min_segment_points, 40);
}

TEST(PipelineConfigTest, RefusesBadThreadCounts) {
  for (const json& threads : {json(0), json(17), json(2.5), json("2")}) {
    EXPECT_NE(RefusalOf({{"threads", threads}}).find("threads"), std::string::npos) << threads;
  }
  // Threads are the pipeline's, not the segmentation's.
  EXPECT_NE(RefusalOf({{"segmentation", {{"threads", 2}}}}).find("unknown segmentation key"),
            std::string::npos);
}

TEST(PipelineConfigTest, RefusesUnknownKeysAndWrongTypes) {
  EXPECT_NE(RefusalOf({{"thread", 2}}).find("\"thread\""), std::string::npos);
  EXPECT_NE(RefusalOf({{"use_color_features", 1}}).find("use_color_features"), std::string::npos);
  EXPECT_NE(RefusalOf({{"context_across_views", "yes"}}).find("context_across_views"),
            std::string::npos);
  EXPECT_NE(RefusalOf({{"segmentation", {{"min_segment_points", 40.5}}}}).find("integer"),
            std::string::npos);
  EXPECT_NE(RefusalOf(json::array()).find("object"), std::string::npos);
}

TEST(PipelineConfigTest, TheContextPluginTakesThePipelineThreadsOrItsOwn) {
  PipelineConfig config;
  config.threads = 4;
  EXPECT_TRUE(BuiltinFeatureExtractor(config).ok());
  config.context_features_json = R"({"threads": 1})";
  EXPECT_TRUE(BuiltinFeatureExtractor(config).ok());
  config.context_features_json = R"({"threads": 0})";  // its own value is still checked
  auto refused = BuiltinFeatureExtractor(config);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("threads"), std::string::npos);
  // The pipeline's count reaches the plugin: one it refuses (JSON configs stop at 16 before)
  // makes it fail, unless the plugin's own value takes its place.
  config.threads = 17;
  config.context_features_json = "{}";
  auto passed_on = BuiltinFeatureExtractor(config);
  ASSERT_FALSE(passed_on.ok());
  EXPECT_NE(passed_on.status().message().find("features_context"), std::string::npos);
  EXPECT_NE(passed_on.status().message().find("threads"), std::string::npos);
  config.context_features_json = R"({"threads": 2})";
  EXPECT_TRUE(BuiltinFeatureExtractor(config).ok());
}

}  // namespace
}  // namespace affmap
