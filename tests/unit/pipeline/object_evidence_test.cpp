// Known answers of the object evidence (plugins/features_context/object_hypotheses.h) on
// hand-built views: what blocks a lift and what only stands beside.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "features_context/object_hypotheses.h"

namespace affmap::plugins {
namespace {

/// Points and segments of a hand-built view, base frame.
class ViewBuilder {
 public:
  /// Adds a segment: the points of one face of an axis-aligned box ("top", "front": the -x
  /// face, "back": the +x face), sampled every spacing_m.
  void AddSegment(const Eigen::Vector3f& min, const Eigen::Vector3f& max, const char* face,
                  float spacing_m = 0.01f) {
    const std::string which(face);
    const auto steps = [&](float from, float to) {
      return std::max(1, static_cast<int>((to - from) / spacing_m));
    };
    if (which == "top") {
      for (int i = 0; i <= steps(min.x(), max.x()); ++i)
        for (int j = 0; j <= steps(min.y(), max.y()); ++j)
          Add({min.x() + i * spacing_m, min.y() + j * spacing_m, max.z()});
    } else {
      const float x = which == "front" ? min.x() : max.x();
      for (int j = 0; j <= steps(min.y(), max.y()); ++j)
        for (int k = 0; k <= steps(min.z(), max.z()); ++k)
          Add({x, min.y() + j * spacing_m, min.z() + k * spacing_m});
    }
    offsets_.push_back(static_cast<uint32_t>(xyz_.size() / 3));
  }

  /// The view; valid while the builder lives.
  affmap_segmented_view View() {
    indices_.resize(xyz_.size() / 3);
    for (uint32_t i = 0; i < indices_.size(); ++i) indices_[i] = i;
    affmap_segmented_view view{};
    view.xyz_base = xyz_.data();
    view.num_points = indices_.size();
    view.segment_offsets = offsets_.data();
    view.segment_points = indices_.data();
    view.num_segments = offsets_.size() - 1;
    view.sensor_origin_base = origin_;
    view.robot_profile_json = "{}";
    return view;
  }

 private:
  void Add(const Eigen::Vector3f& p) { xyz_.insert(xyz_.end(), {p.x(), p.y(), p.z()}); }

  std::vector<float> xyz_;
  std::vector<uint32_t> offsets_ = {0};
  std::vector<uint32_t> indices_;
  float origin_[3] = {0, 0, 1.3f};
};

/// The hypotheses of a view grouped by the rules alone (no pair model).
ViewHypotheses RuleHypotheses(const affmap_segmented_view& view) {
  return BuildHypotheses(view, ComputeSegmentStats(view), ProfileLimits{}, HypothesisConfig{});
}

TEST(ObjectEvidenceTest, ATableLegBesideASeatDoesNotBlockItsLift) {
  ViewBuilder builder;
  // A chair seat 0.4 x 0.4 m at 0.45 m, tucked under a table top at 0.70 m (0.25 m over it:
  // beyond the 0.10 m lift clearance), one of whose legs rises 3 mm beside the seat's edge.
  builder.AddSegment({1.0f, -0.195f, 0.41f}, {1.4f, 0.205f, 0.45f}, "top");
  builder.AddSegment({1.2f, 0.208f, 0.0f}, {1.24f, 0.248f, 0.70f}, "front");
  builder.AddSegment({1.1f, 0.2f, 0.70f}, {2.1f, 1.0f, 0.73f}, "top");
  const affmap_segmented_view view = builder.View();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]) << "the leg is not the seat's";
  EXPECT_EQ(h.objects[h.segment_object[0]].lift_hits, 0)
      << "the leg's cells over the seat's edge reach down beside it";
}

TEST(ObjectEvidenceTest, ATableTopJustOverABoxBlocksItsLift) {
  ViewBuilder builder;
  builder.AddSegment({1.0f, -0.2f, 0.0f}, {1.4f, 0.2f, 0.60f}, "top");   // box top at 0.60 m
  builder.AddSegment({0.9f, -0.3f, 0.66f}, {1.6f, 0.3f, 0.68f}, "top");  // 0.06 m over it
  const affmap_segmented_view view = builder.View();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  EXPECT_GT(h.objects[h.segment_object[0]].lift_hits, 0);
}

}  // namespace
}  // namespace affmap::plugins
