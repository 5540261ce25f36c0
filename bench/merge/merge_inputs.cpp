#include "merge_inputs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace affmap::bench {
namespace {

/// Label prototypes (pushable f/b/l/r, liftable, graspable) of table, chair, box, book, mug,
/// bottle: neighbours in this list are mostly within 0.7 of each other, far ones are not.
constexpr std::array<LabelProbabilities, 6> kPrototypes = {{
    {0.05f, 0.05f, 0.05f, 0.05f, 0.02f, 0.01f},
    {0.60f, 0.50f, 0.50f, 0.50f, 0.20f, 0.05f},
    {0.80f, 0.80f, 0.70f, 0.70f, 0.60f, 0.20f},
    {0.70f, 0.70f, 0.70f, 0.70f, 0.90f, 0.50f},
    {0.85f, 0.85f, 0.85f, 0.85f, 0.95f, 0.85f},
    {0.90f, 0.90f, 0.90f, 0.90f, 0.95f, 0.95f},
}};

/// One box standing on the floor.
struct Box {
  Eigen::Vector3f centre_m;  ///< of its footprint, z = 0
  Eigen::Vector3f half_m;    ///< half extents; half_m.z() is half the height
  int prototype = 0;
};

std::vector<Box> MakeBoxes(int num_boxes, std::mt19937_64& random) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(num_boxes))));
  std::uniform_real_distribution<float> jitter(-0.2f, 0.2f), half(0.1f, 0.25f),
      half_height(0.05f, 0.4f);
  std::uniform_int_distribution<int> prototype(0, static_cast<int>(kPrototypes.size()) - 1);
  std::vector<Box> boxes(num_boxes);
  for (int i = 0; i < num_boxes; ++i) {
    const float x = static_cast<float>((i % side) * kObjectSpacingM) + jitter(random);
    const float y = static_cast<float>((i / side) * kObjectSpacingM) + jitter(random);
    boxes[i].centre_m = {x, y, 0.0f};
    boxes[i].half_m = {half(random), half(random), half_height(random)};
    boxes[i].prototype = prototype(random);
  }
  return boxes;
}

/// A fresh sighting of a box: points on its top face and on its -x face, with noise.
ViewSegment Sight(const Box& box, int64_t segment_id, std::mt19937_64& random) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), label_noise(-0.05f, 0.05f);
  std::normal_distribution<float> noise(0.0f, 0.003f);
  const float top_m = 2 * box.half_m.z();
  const float top_area = box.half_m.x() * box.half_m.y();
  const float front_area = box.half_m.y() * box.half_m.z();
  std::bernoulli_distribution on_top(top_area / (top_area + front_area));
  ViewSegment segment;
  segment.segment_id = segment_id;
  segment.points_m.reserve(kPointsPerSegment);
  for (int k = 0; k < kPointsPerSegment; ++k) {
    Eigen::Vector3f p;
    if (on_top(random)) {
      p = {box.half_m.x() * unit(random), box.half_m.y() * unit(random), top_m};
    } else {
      p = {-box.half_m.x(), box.half_m.y() * unit(random), box.half_m.z() * (1 + unit(random))};
    }
    p += box.centre_m + Eigen::Vector3f(noise(random), noise(random), noise(random));
    segment.points_m.push_back(p);
  }
  for (int l = 0; l < kNumLabels; ++l) {
    segment.probabilities[l] =
        std::clamp(kPrototypes[box.prototype][l] + label_noise(random), 0.0f, 1.0f);
  }
  segment.point_count = 20 * kPointsPerSegment;
  return segment;
}

}  // namespace

int SegmentsPerView(int num_segments) {
  return std::min(kSegmentsPerView, std::max(1, num_segments / 4));
}

MergeScene MakeMergeScene(int num_segments, uint64_t seed) {
  std::mt19937_64 random(seed);
  const int per_view = SegmentsPerView(num_segments);
  const int num_views = (num_segments + per_view - 1) / per_view;
  const int step = std::max(1, per_view / 2);
  MergeScene scene;
  scene.num_objects = (num_views - 1) * step + per_view;
  scene.floor_side_m =
      std::ceil(std::sqrt(static_cast<double>(scene.num_objects))) * kObjectSpacingM;
  const std::vector<Box> boxes = MakeBoxes(scene.num_objects, random);
  for (int v = 0; v < num_views; ++v) {
    MergeView view;
    view.view_index = v;
    for (int k = 0; k < per_view && scene.num_segments < num_segments; ++k) {
      view.segments.push_back(Sight(boxes[v * step + k], k, random));
      ++scene.num_segments;
    }
    scene.views.push_back(std::move(view));
  }
  return scene;
}

}  // namespace affmap::bench
