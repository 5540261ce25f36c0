// The model file: JSON round trips, format checks and the feature layout check.
#include "learning/model_file.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace affmap {
namespace {

ModelFile SampleModel() {
  ModelFile model;
  model.classifier_name = "classifier_logreg";
  model.classifier_version = "1.0.0";
  model.feature_names = {"centroid_z", "extent_x", "normal_z"};
  model.robot_profile.grip_max_width_m = 0.05;
  model.training.scenes = {"office_001", "office_002"};
  model.training.segments = 42;
  model.training.created_at = "2024-05-01T12:00:00Z";
  model.metrics = {{"average", {{"precision", 0.8}}}};
  model.parameters = {{"model", "logistic_regression"}, {"labels", {1, 2, 3}}};
  model.pipeline = {{"features_context", {{"grouping", "rules"}}}};
  model.log_odds_offsets = {0.25, -0.5, 0, 0, 1.5, -2};
  return model;
}

void ExpectSameModel(const ModelFile& a, const ModelFile& b) {
  EXPECT_EQ(a.classifier_name, b.classifier_name);
  EXPECT_EQ(a.classifier_version, b.classifier_version);
  EXPECT_EQ(a.feature_names, b.feature_names);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_DOUBLE_EQ(a.robot_profile.grip_max_width_m, b.robot_profile.grip_max_width_m);
  EXPECT_EQ(a.robot_profile.name, b.robot_profile.name);
  EXPECT_EQ(a.entropy_form, b.entropy_form);
  EXPECT_EQ(a.training.scenes, b.training.scenes);
  EXPECT_EQ(a.training.segments, b.training.segments);
  EXPECT_EQ(a.training.created_at, b.training.created_at);
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_EQ(a.parameters, b.parameters);
  EXPECT_EQ(a.members, b.members);
  EXPECT_EQ(a.pipeline, b.pipeline);
  EXPECT_EQ(a.log_odds_offsets, b.log_odds_offsets);
}

TEST(ModelFileTest, StringRoundTripKeepsEverything) {
  const ModelFile model = SampleModel();
  const std::string text = ModelFileToString(model);
  auto parsed = ParseModelFile(text);
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  ExpectSameModel(model, *parsed);
  const nlohmann::json json = nlohmann::json::parse(text);
  EXPECT_EQ(json["format"], "affmap-model");
  EXPECT_EQ(json["format_version"], 1);
  EXPECT_EQ(json["labels"][5], "graspable");
  EXPECT_EQ(json["robot_profile"]["grip_max_width"], 0.05);
}

TEST(ModelFileTest, AFileWithoutAPipelineRecordReadsAsEmptyAndABadOneIsRefused) {
  nlohmann::json json = ModelFileToJson(SampleModel());
  json.erase("pipeline");
  auto older = ModelFileFromJson(json);
  ASSERT_TRUE(older.ok()) << older.status().ToString();
  EXPECT_TRUE(older->pipeline.empty());
  json["pipeline"] = "rules";
  EXPECT_EQ(ModelFileFromJson(json).status().message(), "model file: pipeline must be an object");
}

TEST(ModelFileTest, OffsetsAreZeroInOlderFilesAndMustBeSixFiniteNumbers) {
  nlohmann::json json = ModelFileToJson(SampleModel());
  json.erase("log_odds_offsets");
  auto older = ModelFileFromJson(json);
  ASSERT_TRUE(older.ok()) << older.status().ToString();
  EXPECT_EQ(older->log_odds_offsets, LogOddsOffsets{});
  const std::string expected = "model file: log_odds_offsets must be an array of 6 finite numbers";
  for (const nlohmann::json& bad :
       {nlohmann::json{0, 0, 0, 0, 0}, nlohmann::json{0, 0, 0, 0, 0, "1"}, nlohmann::json(0.5)}) {
    json["log_odds_offsets"] = bad;
    EXPECT_EQ(ModelFileFromJson(json).status().message(), expected) << bad.dump();
  }
}

TEST(ModelFileTest, MembersMakeAVersionTwoFileWhoseParametersAreTheFirstMember) {
  ModelFile model = SampleModel();
  model.members = {{{"model", "a"}}, {{"model", "b"}}};
  model.parameters = model.members.front();
  const nlohmann::json json = ModelFileToJson(model);
  EXPECT_EQ(json["format_version"], 2);
  EXPECT_EQ(json["members"].size(), 2u);
  EXPECT_FALSE(json.contains("parameters")) << "the first member is not repeated";
  auto parsed = ModelFileFromJson(json);
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  ExpectSameModel(model, *parsed);
  // One member is one classifier: a version 1 file of its parameters.
  model.members.pop_back();
  EXPECT_EQ(ModelFileToJson(model)["format_version"], 1);
  EXPECT_FALSE(ModelFileToJson(model).contains("members"));
}

TEST(ModelFileTest, RefusesMembersThatAreNotTwoOrMoreObjectsOfAVersionTwoFile) {
  ModelFile model = SampleModel();
  model.members = {{{"model", "a"}}, {{"model", "b"}}};
  const nlohmann::json json = ModelFileToJson(model);
  const std::string expected =
      "model file: members must be an array of two or more objects in a format_version 2 file";
  for (const nlohmann::json& bad :
       {nlohmann::json::array({{{"model", "a"}}}), nlohmann::json::array({{{"model", "a"}}, 3}),
        nlohmann::json(nlohmann::json::object())}) {
    nlohmann::json other = json;
    other["members"] = bad;
    EXPECT_EQ(ModelFileFromJson(other).status().message(), expected) << bad.dump();
  }
  nlohmann::json repeated = json;
  repeated["parameters"] = {{"model", "a"}};
  EXPECT_EQ(ModelFileFromJson(repeated).status().message(),
            "model file: parameters must be absent in a format_version 2 file (members hold them)");
  nlohmann::json without = json;
  without.erase("members");
  EXPECT_EQ(ModelFileFromJson(without).status().message(), expected);
  nlohmann::json version_one = json;
  version_one["format_version"] = 1;
  version_one["parameters"] = {{"model", "a"}};
  EXPECT_EQ(ModelFileFromJson(version_one).status().message(),
            "model file: members must be absent in a format_version 1 file");
}

TEST(ModelFileTest, FileRoundTripKeepsEverything) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "affmap_model_file_test.json";
  ASSERT_TRUE(SaveModelFile(SampleModel(), path).ok());
  auto loaded = LoadModelFile(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  ExpectSameModel(SampleModel(), *loaded);
  std::filesystem::remove(path);
  EXPECT_EQ(LoadModelFile(path).status().code(), ErrorCode::kNotFound);
}

TEST(ModelFileTest, RefusesOtherFormatsVersionsAndLabels) {
  nlohmann::json json = ModelFileToJson(SampleModel());
  nlohmann::json other = json;
  other["format"] = "something-else";
  EXPECT_EQ(ModelFileFromJson(other).status().code(), ErrorCode::kUnsupported);
  other = json;
  other["format_version"] = 3;
  EXPECT_EQ(ModelFileFromJson(other).status().code(), ErrorCode::kUnsupported);
  other = json;
  std::swap(other["labels"][0], other["labels"][1]);
  EXPECT_EQ(ModelFileFromJson(other).status().code(), ErrorCode::kInvalidValue);
  other = json;
  other.erase("parameters");
  EXPECT_EQ(ModelFileFromJson(other).status().code(), ErrorCode::kInvalidArgument);
  other = json;
  other["feature_names"].push_back("extent_x");
  EXPECT_EQ(ModelFileFromJson(other).status().code(), ErrorCode::kInvalidValue);
  other = json;
  other["classifier"].erase("version");
  EXPECT_NE(ModelFileFromJson(other).status().message().find("classifier.version"),
            std::string::npos);
  EXPECT_FALSE(ParseModelFile("{not json").ok());
}

TEST(ModelFileTest, FeatureLayoutMismatchNamesTheFirstDifference) {
  const ModelFile model = SampleModel();
  EXPECT_TRUE(CheckFeatureLayout(model, {"centroid_z", "extent_x", "normal_z"}).ok());

  Status renamed = CheckFeatureLayout(model, {"centroid_z", "extent_y", "normal_z"});
  EXPECT_EQ(renamed.code(), ErrorCode::kInvalidValue);
  EXPECT_NE(renamed.message().find("index 1: the model has 'extent_x', the input has 'extent_y'"),
            std::string::npos)
      << renamed.message();

  Status shorter = CheckFeatureLayout(model, {"centroid_z", "extent_x"});
  EXPECT_NE(shorter.message().find("the model has 3 features, the input has 2"), std::string::npos)
      << shorter.message();
  EXPECT_NE(shorter.message().find("index 2: the model has 'normal_z', the input has nothing"),
            std::string::npos)
      << shorter.message();
}

TEST(ModelFileTest, TimestampIsIsoUtc) {
  const std::string now = CurrentUtcTimestamp();
  ASSERT_EQ(now.size(), 20u);
  EXPECT_EQ(now[10], 'T');
  EXPECT_EQ(now.back(), 'Z');
}

}  // namespace
}  // namespace affmap
