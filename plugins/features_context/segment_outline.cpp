#include "segment_outline.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace affmap::plugins {
namespace {

float Cross(const Eigen::Vector2f& o, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// The outline's extent along u (min, max) on the line across u at lateral coordinate w
/// (coordinates: along = x . u, across = x . left of u); false when the line misses it.
bool ChordAt(const std::vector<Eigen::Vector2f>& outline, const Eigen::Vector2f& u, float w,
             float& back, float& front) {
  const Eigen::Vector2f left(-u.y(), u.x());
  back = INFINITY, front = -INFINITY;
  const size_t n = outline.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& a = outline[i];
    const Eigen::Vector2f& b = outline[(i + 1) % n];
    const float wa = a.dot(left), wb = b.dot(left);
    // A guard: a w clamped to the outline's extent stays on its extreme corner's edges even if
    // the lateral values were rounded differently there.
    constexpr float kToleranceM = 1e-6f;
    if (w < std::min(wa, wb) - kToleranceM || w > std::max(wa, wb) + kToleranceM) continue;
    const float t = wa == wb ? 0.f : std::clamp((w - wa) / (wb - wa), 0.f, 1.f);
    const float along_a = a.dot(u), along_b = b.dot(u);
    const float lo = wa == wb ? std::min(along_a, along_b) : along_a + t * (along_b - along_a);
    const float hi = wa == wb ? std::max(along_a, along_b) : lo;
    back = std::min(back, lo);
    front = std::max(front, hi);
  }
  return front >= back;
}

/// The outline's lateral extent (across u, positive to its left).
std::pair<float, float> LateralExtent(const std::vector<Eigen::Vector2f>& outline,
                                      const Eigen::Vector2f& u) {
  const Eigen::Vector2f left(-u.y(), u.x());
  float w_min = INFINITY, w_max = -INFINITY;
  for (const Eigen::Vector2f& corner : outline) {
    w_min = std::min(w_min, corner.dot(left));
    w_max = std::max(w_max, corner.dot(left));
  }
  return {w_min, w_max};
}

}  // namespace

std::vector<Eigen::Vector2f> ConvexOutline(std::vector<Eigen::Vector2f> points) {
  std::erase_if(points, [](const Eigen::Vector2f& p) { return !p.allFinite(); });
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  // Andrew's monotone chain: the lower hull left to right, then the upper hull back.
  std::vector<Eigen::Vector2f> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last corner repeats the first
  return hull;
}

bool LeadingEdgeRange(const std::vector<Eigen::Vector2f>& outline, const Eigen::Vector2f& u,
                      float w_low_m, float w_high_m, float margin_m, float& nearest_m,
                      float& furthest_m) {
  if (outline.empty()) return false;
  const auto [w_min, w_max] = LateralExtent(outline, u);
  if (w_high_m < w_min - margin_m || w_low_m > w_max + margin_m) return false;
  // TravelToPoint takes a point beside the outline (within the margin) at the outline's side.
  const float low = std::clamp(w_low_m, w_min, w_max), high = std::clamp(w_high_m, w_min, w_max);
  // The leading edge of a convex outline is concave in w: its least value over the band lies at
  // an end of the band, its greatest at an end or at a corner inside.
  nearest_m = INFINITY, furthest_m = -INFINITY;
  for (const float w : {low, high}) {
    float back = 0, front = 0;
    if (!ChordAt(outline, u, w, back, front)) continue;
    nearest_m = std::min(nearest_m, front);
    furthest_m = std::max(furthest_m, front);
  }
  const Eigen::Vector2f left(-u.y(), u.x());
  for (const Eigen::Vector2f& corner : outline) {
    const float w = corner.dot(left);
    if (w > low && w < high) furthest_m = std::max(furthest_m, corner.dot(u));
  }
  return furthest_m >= nearest_m;
}

float TravelToPoint(const std::vector<Eigen::Vector2f>& outline, const Eigen::Vector2f& point,
                    const Eigen::Vector2f& u, float margin_m) {
  if (outline.empty() || !point.allFinite()) return INFINITY;
  const Eigen::Vector2f left(-u.y(), u.x());
  const auto [w_min, w_max] = LateralExtent(outline, u);
  const float w = point.dot(left);
  if (w < w_min - margin_m || w > w_max + margin_m) return INFINITY;
  float back = 0, front = 0;
  if (!ChordAt(outline, u, std::clamp(w, w_min, w_max), back, front)) return INFINITY;
  const float along = point.dot(u);
  if (along < front - margin_m) return INFINITY;
  return std::max(0.f, along - front);
}

bool OutlineContains(const std::vector<Eigen::Vector2f>& outline, const Eigen::Vector2f& point) {
  if (outline.size() < 3) return false;
  for (size_t i = 0; i < outline.size(); ++i) {
    if (Cross(outline[i], outline[(i + 1) % outline.size()], point) < 0) return false;  // right
  }
  return true;
}

}  // namespace affmap::plugins
