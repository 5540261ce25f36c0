#include "merge_scenes.h"

#include <algorithm>
#include <array>
#include <random>

namespace affmap::test {
namespace {

/// Grid points on the face of the cube whose outward normal is +/- axis `axis`.
std::vector<Eigen::Vector3f> FacePoints(const Eigen::Vector3f& center_m, float edge_m,
                                        float spacing_m, int axis, float side) {
  const int steps = static_cast<int>(edge_m / spacing_m + 0.5f);
  const int u_axis = (axis + 1) % 3;
  const int v_axis = (axis + 2) % 3;
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i <= steps; ++i) {
    for (int j = 0; j <= steps; ++j) {
      Eigen::Vector3f point = center_m;
      point[axis] += side * edge_m / 2;
      point[u_axis] += -edge_m / 2 + i * spacing_m;
      point[v_axis] += -edge_m / 2 + j * spacing_m;
      points.push_back(point);
    }
  }
  return points;
}

}  // namespace

std::vector<ViewSegment> BoxFaceSegments(const Eigen::Vector3f& center_m, float edge_m,
                                         float spacing_m, const LabelProbabilities& labels,
                                         int64_t first_id) {
  std::vector<ViewSegment> segments;
  for (int axis = 0; axis < 3; ++axis) {
    for (const float side : {-1.0f, 1.0f}) {
      ViewSegment segment;
      segment.segment_id = first_id + static_cast<int64_t>(segments.size());
      segment.points_m = FacePoints(center_m, edge_m, spacing_m, axis, side);
      segment.probabilities = labels;
      segments.push_back(std::move(segment));
    }
  }
  return segments;
}

std::vector<MergeView> RandomScene(int num_views, int num_segments, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> room(0.0f, 2.0f);
  std::uniform_real_distribution<float> blob(-0.08f, 0.08f);
  std::uniform_real_distribution<float> noise(-0.25f, 0.25f);
  std::uniform_int_distribution<int> point_count(5, 30);
  std::uniform_int_distribution<int> prototype(0, 3);
  const std::array<LabelProbabilities, 4> prototypes = {{{0.9f, 0.9f, 0.9f, 0.9f, 0.8f, 0.2f},
                                                         {0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f},
                                                         {0.8f, 0.8f, 0.8f, 0.8f, 0.9f, 0.9f},
                                                         {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f}}};
  std::vector<MergeView> views;
  for (int v = 0; v < num_views; ++v) {
    MergeView view;
    view.view_index = 10 * v + 3;
    for (int s = 0; s < num_segments; ++s) {
      ViewSegment segment;
      segment.segment_id = 1000 - 3 * s;
      const Eigen::Vector3f center(room(rng), room(rng), room(rng));
      const int count = point_count(rng);
      for (int i = 0; i < count; ++i) {
        segment.points_m.push_back(center + Eigen::Vector3f(blob(rng), blob(rng), blob(rng)));
      }
      segment.probabilities = prototypes[prototype(rng)];
      for (float& p : segment.probabilities) p = std::clamp(p + noise(rng), 0.0f, 1.0f);
      segment.point_count = s % 3 == 0 ? 100 * count : 0;
      view.segments.push_back(std::move(segment));
    }
    views.push_back(std::move(view));
  }
  return views;
}

}  // namespace affmap::test
