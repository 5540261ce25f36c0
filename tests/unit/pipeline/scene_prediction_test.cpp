// End to end on a generated scene: synth -> segment -> features -> default model -> merge, tree.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "learning/metrics.h"
#include "pipeline/labelled_rows.h"
#include "pipeline/scene_prediction.h"
#include "synth/generator.h"

namespace affmap {
namespace {

namespace fs = std::filesystem;

TEST(ScenePredictionTest, DefaultModelPredictsAGeneratedScene) {
  const fs::path out = fs::temp_directory_path() / "affmap_pipeline_test";
  fs::remove_all(out);
  synth::SynthOptions options;
  options.out_dir = out;
  options.first_seed = options.last_seed = 4242;  // not among the default model's seeds
  std::ostringstream progress;
  ASSERT_TRUE(synth::GenerateScenes(options, progress).ok());
  auto folders = FindSceneFolders({out});
  ASSERT_TRUE(folders.ok());
  auto scene = LoadScene(folders->front());
  ASSERT_TRUE(scene.ok());

  ScenePredictionOptions prediction_options;
  FeatureExtractor extractor;
  ASSERT_TRUE(AddBuiltinFeatures(extractor, prediction_options.pipeline).ok());
  auto model_file = EmbeddedDefaultModel();
  ASSERT_TRUE(model_file.ok()) << model_file.status().ToString();
  auto model = AffordanceModel::Create(*model_file, extractor.feature_names());
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  auto prediction = PredictScene(*scene, extractor, *model, prediction_options);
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
  EXPECT_GE(prediction->tree.Depth(), 1);

  // Against the scene's own labels the default model beats the paper's plain re-implementation
  // (class-weighted average 0.72 precision) on this unseen scene.
  auto rows = BuildLabelledRows(*folders, extractor, prediction_options.pipeline, progress);
  ASSERT_TRUE(rows.ok()) << rows.status().ToString();
  auto probabilities = model->Predict(rows->features);
  ASSERT_TRUE(probabilities.ok());
  auto table = ComputeTable2(rows->truth, *probabilities);
  ASSERT_TRUE(table.ok());
  EXPECT_GT(table->average_weighted.precision, 0.80);
  EXPECT_GT(table->average_weighted.recall, 0.80);
  fs::remove_all(out);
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
