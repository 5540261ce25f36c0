// Known answers of the learned object grouping's parts (plugins/features_context): average
// linkage on hand-set probabilities, pairing by bounding-box gap, the pair features of a box on a
// table top, and the checks of the grouping model file and of the plugin's "grouping" option.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "features_context/grouping_model.h"
#include "features_context/object_hypotheses.h"
#include "features_context/segment_pairs.h"
#include "pipeline/feature_extractor.h"

extern "C" const affmap_plugin_descriptor* features_context_descriptor(void);

namespace affmap::plugins {
namespace {

/// A segment with the given bounds; planar and horizontal when flat, else a vertical bar.
SegmentStats Box(Eigen::Vector3f min, Eigen::Vector3f max, bool flat) {
  SegmentStats s;
  s.num_points = 100;
  s.min = min, s.max = max;
  s.centroid = 0.5f * (min + max);
  s.eigenvalues =
      flat ? Eigen::Vector3f(0.04f, 0.01f, 1e-6f) : Eigen::Vector3f(0.02f, 1e-4f, 5e-5f);
  s.pca_normal = flat ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
  s.mean_normal = s.pca_normal;
  return s;
}

float Feature(const std::vector<float>& row, const std::string& name) {
  const auto& names = PairFeatureNames();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return row[it - names.begin()];
}

TEST(AverageLinkageTest, OneStrongPairDoesNotChainThroughAWeakOne) {
  const std::vector<SegmentPair> pairs = {{0, 1}, {1, 2}, {0, 2}};
  const std::vector<float> p = {0.9f, 0.6f, 0.0f};
  // 0 and 1 merge (0.9); {0, 1} to 2 has the mean (0.6 + 0.0) / 2 = 0.3.
  const auto strict = AverageLinkage(3, pairs, p, 0.5f);
  EXPECT_EQ(strict[0], strict[1]);
  EXPECT_NE(strict[0], strict[2]);
  const auto loose = AverageLinkage(3, pairs, p, 0.25f);
  EXPECT_EQ(loose[0], loose[2]);
  EXPECT_EQ(loose[1], loose[2]);
}

TEST(AverageLinkageTest, PairsNotListedDoNotCountAndWeakPairsStayApart) {
  const std::vector<SegmentPair> chain = {{0, 1}, {1, 2}};
  const auto joined = AverageLinkage(4, chain, std::vector<float>{0.9f, 0.6f}, 0.5f);
  EXPECT_EQ(joined[0], joined[2]);  // (0, 2) is no candidate: the mean is 0.6
  EXPECT_NE(joined[3], joined[0]);  // segment 3 has no pair
  const auto apart = AverageLinkage(3, chain, std::vector<float>{0.4f, 0.49f}, 0.5f);
  EXPECT_NE(apart[0], apart[1]);
  EXPECT_NE(apart[1], apart[2]);
}

TEST(AverageLinkageTest, PairsKeptApartNeverShareACluster) {
  const std::vector<SegmentPair> chain = {{0, 1}, {1, 2}};
  const std::vector<SegmentPair> apart = {{0, 2}};
  // 0 and 1 merge first (0.9); the cluster {0, 1} may not take 2, however strong (1, 2) is.
  const auto first = AverageLinkage(3, chain, std::vector<float>{0.9f, 0.8f}, 0.5f, apart);
  EXPECT_EQ(first[0], first[1]);
  EXPECT_NE(first[2], first[0]);
  // 1 and 2 merge first (0.95): then 0 stays alone.
  const auto second = AverageLinkage(3, chain, std::vector<float>{0.9f, 0.95f}, 0.5f, apart);
  EXPECT_EQ(second[1], second[2]);
  EXPECT_NE(second[0], second[1]);
  EXPECT_THROW(AverageLinkage(3, chain, std::vector<float>{0.9f, 0.8f}, 0.5f,
                              std::vector<SegmentPair>{{0, 3}}),
               std::invalid_argument);
}

TEST(NearbyPairsTest, TheBoundingBoxGapDecides) {
  const std::vector<SegmentStats> stats = {
      Box({0, 0, 0}, {1, 1, 1}, false),
      Box({1.1f, 0, 0}, {2, 1, 1}, false),     // 0.1 m from the first along x
      Box({1.2f, 1.2f, 0}, {2, 2, 1}, false),  // 0.2 m from the second, 0.28 m from the first
      Box({1.1f, 0, 0}, {2, 1, 1}, false)};    // not a candidate
  const auto pairs = NearbyPairs(stats, {true, true, true, false}, 0.25f);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].a, 0u);
  EXPECT_EQ(pairs[0].b, 1u);
  EXPECT_EQ(pairs[1].a, 1u);
  EXPECT_EQ(pairs[1].b, 2u);
}

TEST(PairFeaturesTest, ABoxStandingOnATableTop) {
  const std::vector<SegmentStats> stats = {Box({0.2f, 0.2f, 0.9f}, {0.4f, 0.3f, 1.2f}, false),
                                           Box({0, 0, 0.68f}, {1.0f, 0.8f, 0.7f}, true)};
  const std::vector<Eigen::Vector3f> red_green = {{200, 0, 0}, {0, 100, 0}};
  const PairContext context{stats, red_green};
  std::vector<float> row(PairFeatureNames().size());
  PairFeatures(context, {0, 1}, /*adjacent=*/false, /*rules_join=*/true, row.data());
  EXPECT_EQ(Feature(row, "adjacent"), 0.f);
  EXPECT_EQ(Feature(row, "rules_join"), 1.f);
  EXPECT_NEAR(Feature(row, "gap_vertical"), 0.2f, 1e-6f);
  EXPECT_EQ(Feature(row, "gap_horizontal"), 0.f);
  EXPECT_EQ(Feature(row, "lower_horizontal"), 1.f);  // the table top, whatever the pair order
  EXPECT_EQ(Feature(row, "upper_horizontal"), 0.f);
  EXPECT_NEAR(Feature(row, "upper_z_max"), 1.2f, 1e-6f);
  EXPECT_NEAR(Feature(row, "union_span_z"), 0.52f, 1e-6f);
  EXPECT_NEAR(Feature(row, "centroid_dz"), 1.05f - 0.69f, 1e-5f);
  EXPECT_EQ(Feature(row, "stacked"), 1.f);
  EXPECT_EQ(Feature(row, "support_contact"), 1.f);
  EXPECT_NEAR(Feature(row, "chroma_distance"), std::sqrt(2.f), 1e-3f);  // (1, 0) to (0, 1)
  EXPECT_NEAR(Feature(row, "brightness_ratio"), 0.5f, 1e-3f);
  const std::vector<Eigen::Vector3f> no_colour;
  PairFeatures(PairContext{stats, no_colour}, {0, 1}, true, false, row.data());
  EXPECT_EQ(Feature(row, "chroma_distance"), -1.f);
  EXPECT_EQ(Feature(row, "adjacent"), 1.f);
}

TEST(GroupingModelTest, TheEmbeddedModelLoadsAndOtherFilesAreRefused) {
  std::string error;
  ASSERT_NE(GroupingModel::Embedded(&error), nullptr) << error;
  EXPECT_GT(GroupingModel::Embedded()->link_threshold(), 0.f);
  const auto columns = static_cast<Eigen::Index>(PairFeatureNames().size());
  const Eigen::MatrixXf rows = Eigen::MatrixXf::Random(8, columns);
  gbt::TargetMatrix same(8, 1);
  same << 0, 1, 0, 1, 0, 1, 0, 1;
  gbt::BoostOptions options;
  options.num_trees = 2;
  const gbt::Model trees = gbt::TrainModel(rows, same, options);
  nlohmann::json file = GroupingModelToJson(trees, 0.3f, 0.25f, nlohmann::json::object());
  GroupingModel model;
  EXPECT_TRUE(model.Load(file, &error)) << error;
  file["feature_names"][0] = "something_else";
  EXPECT_FALSE(model.Load(file, &error));
  EXPECT_NE(error.find("other pair features"), std::string::npos) << error;
  EXPECT_FALSE(model.Load(nlohmann::json{{"format", "affmap-model"}}, &error));
  EXPECT_NE(error.find("format"), std::string::npos) << error;
  EXPECT_FALSE(model.Load(nlohmann::json{{"format", 1}}, &error));  // wrong type: no throw
  file = GroupingModelToJson(trees, 0.3f, 0.25f, nlohmann::json::object());
  file["format_version"] = 1.5;
  EXPECT_FALSE(model.Load(file, &error));
  EXPECT_NE(error.find("format_version"), std::string::npos) << error;
  file["format_version"] = 1;
  file["link_threshold"] = "high";
  EXPECT_FALSE(model.Load(file, &error));
  EXPECT_NE(error.find("link_threshold"), std::string::npos) << error;
}

TEST(AverageLinkageTest, InconsistentInputIsAnErrorNotACrash) {
  const std::vector<SegmentPair> pairs = {{0, 5}};
  EXPECT_THROW(AverageLinkage(3, pairs, std::vector<float>{0.9f}, 0.5f), std::invalid_argument);
  EXPECT_THROW(AverageLinkage(6, pairs, std::vector<float>{}, 0.5f), std::invalid_argument);
  EXPECT_TRUE(AverageLinkage(0, {}, {}, 0.5f).empty());
}

TEST(ContextPluginTest, TheGroupingOptionIsLearnedRulesOrAnError) {
  for (const char* config : {"{}", R"({"grouping": "learned"})", R"({"grouping": "rules"})"}) {
    FeatureExtractor extractor;
    EXPECT_TRUE(extractor.Add(features_context_descriptor(), config).ok()) << config;
  }
  for (const char* bad : {R"({"grouping": "magic"})", R"({"grouping_model_file": "/nonexistent"})",
                          R"({"voxel_m": "fine"})", R"({"wall_min_length_m": 0.1})",
                          R"({"surface_under_surface_m": -1})", R"({"wall_min_lenght_m": 2})"}) {
    FeatureExtractor extractor;
    const Status refused = extractor.Add(features_context_descriptor(), bad);
    EXPECT_FALSE(refused.ok()) << bad;
    const std::string key = nlohmann::json::parse(bad).begin().key();
    EXPECT_NE(refused.message().find(key), std::string::npos) << refused.message();
  }
}

TEST(HypothesisConfigTest, TheJsonSetsTheLengthsItNames) {
  const HypothesisConfig config = HypothesisConfigFromJson(
      nlohmann::json::parse(R"({"surface_under_surface_m": 0.3, "wall_min_length_m": 2.5})"));
  EXPECT_FLOAT_EQ(config.surface_under_surface_m, 0.3f);
  EXPECT_FLOAT_EQ(config.wall_min_length_m, 2.5f);
  EXPECT_FLOAT_EQ(config.voxel_m, HypothesisConfig{}.voxel_m);
  try {
    HypothesisConfigFromJson(nlohmann::json::parse(R"({"wall_min_top_z_m": 9})"));
    ADD_FAILURE() << "a wall height of 9 m was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "wall_min_top_z_m must be in [0.5, 5]");
  }
}

}  // namespace
}  // namespace affmap::plugins
