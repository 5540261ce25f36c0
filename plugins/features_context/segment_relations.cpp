#include "segment_relations.h"

#include <algorithm>
#include <cmath>

namespace affmap::plugins {

/// True when b stands entirely above a: b starts at a's top (within tolerance) and rises over
/// it. Over a horizontal surface the rise is measured from the surface's plane (its centroid
/// height), so that thin things lying on it (a book, a lid) count as above it.
bool StandsAbove(const SegmentStats& a, const SegmentStats& b, float tolerance,
                 float surface_step_m) {
  if (b.min.z() < a.max.z() - tolerance) return false;
  if (b.max.z() > a.max.z() + tolerance) return true;
  return a.horizontal() && b.centroid.z() > a.centroid.z() + surface_step_m;
}

/// +1 when b stands entirely above a, -1 when a stands entirely above b, 0 otherwise. Two
/// horizontal surfaces whose heights differ by more than surface_step_m are stacked (a book on a
/// table, a table top over a box under it), however thin the upper one.
int StackOrder(const SegmentStats& a, const SegmentStats& b, float tolerance,
               float surface_step_m) {
  if (a.horizontal() && b.horizontal()) {
    const float step_m = b.centroid.z() - a.centroid.z();
    if (std::abs(step_m) > surface_step_m) return step_m > 0 ? 1 : -1;
  }
  if (StandsAbove(a, b, tolerance, surface_step_m)) return 1;
  if (StandsAbove(b, a, tolerance, surface_step_m)) return -1;
  return 0;
}

/// True when a non-horizontal segment passes through the plane of a horizontal one: it stands
/// beside that surface (a chair back at a table edge, a tall box next to a table), it is not a
/// part of it.
bool PassesThroughSurface(const SegmentStats& surface, const SegmentStats& other, float tolerance) {
  if (!surface.horizontal() || other.horizontal()) return false;
  const float plane_z = surface.centroid.z();
  return other.min.z() < plane_z - tolerance && other.max.z() > plane_z + tolerance;
}

float Linearity(const SegmentStats& s) {
  return (s.eigenvalues(0) - s.eigenvalues(1)) / std::max(s.eigenvalues(0), 1e-9f);
}

/// True for a piece of a bar: linear, at most max_width_m across, its long axis vertical (within
/// acos(0.8)) when vertical is set, horizontal (within asin(0.3)) otherwise.
bool IsBarPiece(const SegmentStats& s, float max_width_m, bool vertical) {
  const float axis_z = std::abs(s.eigenvectors.col(0).z());
  const bool linear = Linearity(s) > 0.6f && s.width_m() <= max_width_m;
  return linear && (vertical ? axis_z > 0.8f : axis_z < 0.3f);
}

/// A thin vertical part (a leg, a post) whose top ends just under a horizontal surface and
/// whose position lies within that surface's extent: the surface's top hides the leg's upper
/// end, so the two are rarely adjacent in the data, yet they are one object.
bool IsLegUnder(const SegmentStats& leg, const SegmentStats& surface) {
  if (!surface.horizontal() || leg.horizontal() || !IsBarPiece(leg, 0.12f, true)) return false;
  // A leg reaches down through the lower half of the surface's height, towards the floor: a
  // chair's back post under a table's edge starts at the seat, higher up.
  const float lowest_z_m = std::min(surface.min.z() - 0.1f, 0.5f * surface.min.z());
  const bool just_under = leg.max.z() <= surface.max.z() &&
                          leg.max.z() >= surface.min.z() - 0.12f && leg.min.z() < lowest_z_m;
  const float margin = 0.05f;
  const bool inside =
      leg.centroid.x() > surface.min.x() - margin && leg.centroid.x() < surface.max.x() + margin &&
      leg.centroid.y() > surface.min.y() - margin && leg.centroid.y() < surface.max.y() + margin;
  return just_under && inside;
}

/// True when a vertical bar stands on the rim of a horizontal surface and rises over it: a
/// backrest's post on a seat. Something standing on a surface stands inside it, rarely at its
/// rim. The rim is the outer quarter of the surface's half-width (from its covariance).
bool IsPostOnRim(const SegmentStats& surface, const SegmentStats& post, float max_width_m) {
  if (!surface.horizontal() || !IsBarPiece(post, max_width_m, true)) return false;
  if (post.max.z() < surface.max.z() + 0.1f) return false;
  const float half_short_m = std::sqrt(3.f * std::max(surface.eigenvalues(1), 0.f));
  const float half_long_m = std::sqrt(3.f * std::max(surface.eigenvalues(0), 0.f));
  const float from_centre_m = (post.centroid.head<2>() - surface.centroid.head<2>()).norm();
  return from_centre_m >= 0.75f * half_short_m && from_centre_m <= 1.42f * half_long_m + 0.05f;
}

/// True when a horizontal bar lies on a vertical one: a backrest's top bar on its posts.
bool IsCrossbarOnPost(const SegmentStats& post, const SegmentStats& bar, float max_width_m) {
  return IsBarPiece(post, max_width_m, true) && IsBarPiece(bar, max_width_m, false);
}

/// A contact where the upper segment rests on the lower one, rather than being its top.
/// A horizontal surface over vertical ones is a top on legs or sides; anything else over a
/// horizontal surface, or a vertical part over another, stands on it.
bool IsSupportContact(const SegmentStats& lower, const SegmentStats& upper) {
  return !upper.horizontal() || lower.horizontal();
}

}  // namespace affmap::plugins
