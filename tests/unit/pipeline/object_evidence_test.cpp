// Known answers of the object evidence (plugins/features_context/object_hypotheses.h) on
// hand-built views: what blocks a lift and what only stands beside.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "features_context/object_hypotheses.h"

namespace affmap::plugins {
namespace {

/// A face of an axis-aligned box.
enum class Face { kTop, kFront /* the -x face */ };

/// Points and segments of a hand-built view, base frame.
class ViewBuilder {
 public:
  /// Adds the points of one face of the box [min, max] to the open segment, every 0.01 m.
  void AddFace(const Eigen::Vector3f& min, const Eigen::Vector3f& max, Face face) {
    constexpr float kSpacingM = 0.01f;
    const auto steps = [](float from, float to) {
      return static_cast<int>(std::lround((to - from) / kSpacingM));
    };
    if (face == Face::kTop) {
      for (int i = 0; i <= steps(min.x(), max.x()); ++i)
        for (int j = 0; j <= steps(min.y(), max.y()); ++j)
          Add({min.x() + i * kSpacingM, min.y() + j * kSpacingM, max.z()});
    } else {
      for (int j = 0; j <= steps(min.y(), max.y()); ++j)
        for (int k = 0; k <= steps(min.z(), max.z()); ++k)
          Add({min.x(), min.y() + j * kSpacingM, min.z() + k * kSpacingM});
    }
  }
  /// Closes the open segment.
  void EndSegment() { offsets_.push_back(static_cast<uint32_t>(xyz_.size() / 3)); }
  /// Adds a segment of one face.
  void AddSegment(const Eigen::Vector3f& min, const Eigen::Vector3f& max, Face face) {
    AddFace(min, max, face);
    EndSegment();
  }

  /// The view; valid while the builder lives and adds nothing more.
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
  // A chair seat 0.4 x 0.4 m at 0.45 m (its edge at y = 0.205 m, in the 2 cm cells 10 from
  // y = 0.20 m), tucked under a table top at 0.73 m (0.28 m over it: beyond the 0.10 m lift
  // clearance), one of whose legs rises 3 mm beside the seat's edge. In the seat's edge cells the
  // leg's voxel means lie 8 mm from the seat's, within the half-voxel "over" radius.
  builder.AddSegment({1.005f, -0.195f, 0.41f}, {1.405f, 0.205f, 0.45f}, Face::kTop);
  builder.AddSegment({1.205f, 0.208f, 0.0f}, {1.245f, 0.248f, 0.70f}, Face::kFront);
  builder.AddSegment({1.1f, 0.2f, 0.70f}, {2.1f, 1.0f, 0.73f}, Face::kTop);
  const affmap_segmented_view view = builder.View();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]) << "the leg is not the seat's";
  EXPECT_EQ(h.objects[h.segment_object[0]].lift_hits, 0)
      << "the leg's cells over the seat's edge reach down beside it";
}

TEST(ObjectEvidenceTest, ATableTopJustOverABoxBlocksItsLift) {
  ViewBuilder builder;
  builder.AddSegment({1.0f, -0.2f, 0.0f}, {1.4f, 0.2f, 0.60f}, Face::kTop);   // box top, 0.60 m
  builder.AddSegment({0.9f, -0.3f, 0.66f}, {1.6f, 0.3f, 0.68f}, Face::kTop);  // 0.08 m over it
  const affmap_segmented_view view = builder.View();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  EXPECT_GT(h.objects[h.segment_object[0]].lift_hits, 0);
}

TEST(ObjectEvidenceTest, ATopThatReachesDownElsewhereStillBlocksTheBoxUnderIt) {
  ViewBuilder builder;
  builder.AddSegment({1.0f, -0.2f, 0.0f}, {1.4f, 0.2f, 0.60f}, Face::kTop);  // box top, 0.60 m
  // A table top 0.08 m over the box and one of its legs, 0.2 m away, in one segment: the
  // segment reaches the floor, but not in the box's columns.
  builder.AddFace({0.9f, -0.3f, 0.66f}, {1.6f, 0.5f, 0.68f}, Face::kTop);
  builder.AddFace({1.2f, 0.42f, 0.0f}, {1.24f, 0.46f, 0.68f}, Face::kFront);
  builder.EndSegment();
  const affmap_segmented_view view = builder.View();
  const ViewHypotheses h = RuleHypotheses(view);
  ASSERT_NE(h.segment_object[0], h.segment_object[1]);
  EXPECT_GT(h.objects[h.segment_object[0]].lift_hits, 0);
}

}  // namespace
}  // namespace affmap::plugins
