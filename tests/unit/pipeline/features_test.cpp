// Known answers of the paper's features on analytic shapes: a plane, a line, a sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "hand_built_view.h"
#include "pipeline/feature_extractor.h"

extern "C" const affmap_plugin_descriptor* features_paper_descriptor(void);

namespace affmap {
namespace {

float Feature(const FeatureExtractor& e, const Eigen::MatrixXf& m, int row,
              const std::string& name) {
  const auto& names = e.feature_names();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return m(row, static_cast<int>(it - names.begin()));
}

TEST(PaperFeaturesTest, PlaneLineSphereAndOccupancy) {
  HandBuiltView shapes;
  std::vector<Eigen::Vector3f> plane, line, sphere;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j)
      plane.emplace_back(2.f + i * 0.01f, j * 0.01f, 0.f);                      // 0.49 m square
  for (int i = 0; i < 100; ++i) line.emplace_back(2.f, 1.f, 0.2f + i * 0.01f);  // vertical line
  for (int i = 0; i < 1600; ++i) {  // a Fibonacci sphere: evenly spread points
    const float z = 1.f - 2.f * (i + 0.5f) / 1600, r = std::sqrt(1.f - z * z);
    const float phi = static_cast<float>(i * M_PI * (3.0 - std::sqrt(5.0)));
    sphere.emplace_back(2.25f + 0.1f * r * std::cos(phi), 0.25f + 0.1f * r * std::sin(phi),
                        0.15f + 0.1f * z);  // 5 cm above the plane's centre
  }
  shapes.AddSegment(plane);
  shapes.AddSegment(line);
  shapes.AddSegment(sphere);
  FeatureExtractor extractor;
  ASSERT_TRUE(extractor.Add(features_paper_descriptor()).ok());
  auto features = extractor.Compute(shapes.Abi());
  ASSERT_TRUE(features.ok()) << features.status().ToString();
  // Plane: lambda_2 = 0, lambda_0 = lambda_1 = (0.49^2 - ...) ~ L^2 / 12 with L = 0.5.
  EXPECT_NEAR(Feature(extractor, *features, 0, "scatter"), 0.5f * 0.5f / 12, 2e-3);
  EXPECT_NEAR(Feature(extractor, *features, 0, "linearity_ratio"), 0.f, 1e-3);
  EXPECT_NEAR(Feature(extractor, *features, 0, "planarity_ratio"), 1.f, 1e-3);
  EXPECT_NEAR(std::abs(Feature(extractor, *features, 0, "normal_z")), 1.f, 1e-4);
  EXPECT_NEAR(Feature(extractor, *features, 0, "span_x"), 0.49f, 1e-5);
  // Line: linearity ratio 1, centroid at its middle.
  EXPECT_NEAR(Feature(extractor, *features, 1, "linearity_ratio"), 1.f, 1e-4);
  EXPECT_NEAR(Feature(extractor, *features, 1, "centroid_z"), 0.695f, 1e-4);
  // Sphere: all three eigenvalues about r^2 / 3.
  EXPECT_GT(Feature(extractor, *features, 2, "sphericity_ratio"), 0.9f);
  // The sphere floats 5 cm over the plane, whose centroid (z = 0) is under the sphere's lowest
  // point (z = 0.05): the plane fills one of the sphere's "below" bins.
  float below = 0;
  for (const char* d : {"front", "left", "back", "right"}) {
    below = std::max(below, Feature(extractor, *features, 2, std::string("occupancy_below_") + d));
  }
  EXPECT_GT(below, 0.3f);
  // The line is 0.5 m from everything: no occupancy at all.
  for (const char* layer : {"below", "level", "above"})
    for (const char* d : {"front", "left", "back", "right"})
      EXPECT_EQ(Feature(extractor, *features, 1, std::string("occupancy_") + layer + "_" + d), 0.f);
}

}  // namespace
}  // namespace affmap
