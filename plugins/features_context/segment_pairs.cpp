#include "segment_pairs.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "segment_relations.h"

namespace affmap::plugins {
namespace {

/// Per-axis distance between two bounding boxes, 0 where they overlap.
Eigen::Vector3f BoxGaps(const SegmentStats& a, const SegmentStats& b) {
  return (a.min - b.max).cwiseMax(b.min - a.max).cwiseMax(0.f);
}

/// Chromaticity distance and brightness ratio of two mean colours; -1, -1 without colour.
std::pair<float, float> ColourContrast(const std::vector<Eigen::Vector3f>& mean_rgb,
                                       SegmentPair pair) {
  if (mean_rgb.empty()) return {-1.f, -1.f};
  const Eigen::Vector3f& x = mean_rgb[pair.a];
  const Eigen::Vector3f& y = mean_rgb[pair.b];
  const float sum_x = x.sum() + 1e-3f, sum_y = y.sum() + 1e-3f;
  const float chroma = std::hypot(x.x() / sum_x - y.x() / sum_y, x.y() / sum_x - y.y() / sum_y);
  return {chroma, std::min(sum_x, sum_y) / std::max(sum_x, sum_y)};
}

}  // namespace

const std::vector<std::string>& PairFeatureNames() {
  static const std::vector<std::string> names = {
      "adjacent",         "rules_join",        "gap_horizontal",     "gap_vertical",
      "log_points_small", "log_points_large",  "lower_horizontal",   "upper_horizontal",
      "lower_width",      "upper_width",       "lower_span_z",       "upper_span_z",
      "lower_z_min",      "lower_z_max",       "upper_z_min",        "upper_z_max",
      "centroid_dz",      "centroid_dxy",      "normal_alignment",   "chroma_distance",
      "brightness_ratio", "union_diagonal_xy", "union_span_z",       "stacked",
      "leg_under",        "passes_through",    "frame_joint",        "support_contact",
      "lower_linearity",  "upper_linearity",   "lower_abs_normal_z", "upper_abs_normal_z"};
  return names;
}

std::vector<Eigen::Vector3f> SegmentMeanColours(const affmap_segmented_view& view) {
  std::vector<Eigen::Vector3f> means;
  if (view.rgb == nullptr) return means;
  means.reserve(view.num_segments);
  for (size_t s = 0; s < view.num_segments; ++s) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const uint32_t first = view.segment_offsets[s], last = view.segment_offsets[s + 1];
    for (uint32_t i = first; i < last; ++i) {
      const uint32_t c = view.rgb[view.segment_points[i]];
      sum += Eigen::Vector3d((c >> 16) & 255, (c >> 8) & 255, c & 255);
    }
    means.push_back((sum / std::max<uint32_t>(last - first, 1)).cast<float>());
  }
  return means;
}

std::vector<SegmentPair> NearbyPairs(const std::vector<SegmentStats>& stats,
                                     const std::vector<bool>& candidate, float max_gap_m) {
  std::vector<SegmentPair> pairs;
  const float max_gap_sq = max_gap_m * max_gap_m;
  for (uint32_t a = 0; a < stats.size(); ++a) {
    if (!candidate[a]) continue;
    for (uint32_t b = a + 1; b < stats.size(); ++b) {
      if (candidate[b] && BoxGaps(stats[a], stats[b]).squaredNorm() <= max_gap_sq) {
        pairs.push_back({a, b});
      }
    }
  }
  return pairs;
}

void PairFeatures(const PairContext& context, SegmentPair pair, bool adjacent, bool rules_join,
                  float* out) {
  const SegmentStats& a = context.stats[pair.a];
  const SegmentStats& b = context.stats[pair.b];
  const bool a_lower = a.centroid.z() <= b.centroid.z();
  const SegmentStats& lower = a_lower ? a : b;
  const SegmentStats& upper = a_lower ? b : a;
  const Eigen::Vector3f gaps = BoxGaps(a, b);
  const Eigen::Vector3f union_min = a.min.cwiseMin(b.min), union_max = a.max.cwiseMax(b.max);
  const auto [chroma, brightness] = ColourContrast(context.mean_rgb, pair);
  const float tolerance = context.stack_tolerance_m, bar = context.grip_max_width_m;
  const int order = StackOrder(lower, upper, tolerance, context.surface_step_m);
  const float values[] = {
      float(adjacent),
      float(rules_join),
      gaps.head<2>().norm(),
      gaps.z(),
      std::log1p(float(std::min(a.num_points, b.num_points))),
      std::log1p(float(std::max(a.num_points, b.num_points))),
      float(lower.horizontal()),
      float(upper.horizontal()),
      lower.width_m(),
      upper.width_m(),
      lower.max.z() - lower.min.z(),
      upper.max.z() - upper.min.z(),
      lower.min.z(),
      lower.max.z(),
      upper.min.z(),
      upper.max.z(),
      upper.centroid.z() - lower.centroid.z(),
      (upper.centroid.head<2>() - lower.centroid.head<2>()).norm(),
      std::abs(a.mean_normal.dot(b.mean_normal)),
      chroma,
      brightness,
      (union_max - union_min).head<2>().norm(),
      union_max.z() - union_min.z(),
      float(order != 0),
      float(IsLegUnder(a, b) || IsLegUnder(b, a)),
      float(PassesThroughSurface(a, b, tolerance) || PassesThroughSurface(b, a, tolerance)),
      float(IsPostOnRim(lower, upper, bar) || IsCrossbarOnPost(lower, upper, bar)),
      float(order != 0 && IsSupportContact(lower, upper)),
      Linearity(lower),
      Linearity(upper),
      std::abs(lower.pca_normal.z()),
      std::abs(upper.pca_normal.z())};
  std::copy(std::begin(values), std::end(values), out);
}

std::vector<int> AverageLinkage(size_t num_segments, std::span<const SegmentPair> pairs,
                                std::span<const float> probabilities, float threshold,
                                std::span<const SegmentPair> apart) {
  if (probabilities.size() != pairs.size()) {
    throw std::invalid_argument("one probability per pair expected");
  }
  for (std::span<const SegmentPair> list : {pairs, apart}) {
    for (const SegmentPair& pair : list) {
      if (pair.a >= num_segments || pair.b >= num_segments || pair.a == pair.b) {
        throw std::invalid_argument("a pair names a segment out of range, or one segment twice");
      }
    }
  }
  struct Link {
    double sum = 0;
    int count = 0;
    bool apart = false;  ///< the two clusters hold a pair that must stay apart
  };
  // links[c]: the clusters c has candidate pairs with, and their summed probabilities, or must
  // stay apart from (apart; such an entry may hold no pair, count 0).
  std::vector<std::unordered_map<int, Link>> links(num_segments);
  for (size_t i = 0; i < pairs.size(); ++i) {
    for (auto [x, y] : {std::pair{pairs[i].a, pairs[i].b}, std::pair{pairs[i].b, pairs[i].a}}) {
      Link& link = links[x][static_cast<int>(y)];
      link.sum += probabilities[i];
      ++link.count;
    }
  }
  for (const SegmentPair& pair : apart) {
    links[pair.a][static_cast<int>(pair.b)].apart = true;
    links[pair.b][static_cast<int>(pair.a)].apart = true;
  }
  std::vector<int> cluster(num_segments);
  for (size_t s = 0; s < num_segments; ++s) cluster[s] = static_cast<int>(s);
  while (true) {
    double best = -1;
    int keep = -1, gone = -1;
    for (size_t c = 0; c < num_segments; ++c) {
      for (const auto& [other, link] : links[c]) {
        if (link.apart) continue;  // every entry without a pair is an apart one
        const double mean = link.sum / link.count;
        // Ties go to the smallest ids, so that the result does not depend on hash order.
        const int lo = std::min<int>(c, other), hi = std::max<int>(c, other);
        if (mean > best || (mean == best && std::pair(lo, hi) < std::pair(keep, gone))) {
          best = mean, keep = lo, gone = hi;
        }
      }
    }
    if (keep < 0 || best < threshold) break;
    for (const auto& [other, link] : links[gone]) {
      links[other].erase(gone);
      if (other == keep) continue;
      Link& into = links[keep][other];
      into.sum += link.sum, into.count += link.count, into.apart |= link.apart;
      links[other][keep] = into;
    }
    links[gone].clear();
    for (int& c : cluster) c = c == gone ? keep : c;
  }
  return cluster;
}

}  // namespace affmap::plugins
