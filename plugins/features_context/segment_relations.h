// How two segments of one view stand to each other (base frame, metres): stacked, a leg under
// a surface, a post on a seat's rim... The object grouping's rules and the learned grouping's
// pair features both ask these questions.
#pragma once

#include "segment_geometry.h"

namespace affmap::plugins {

/// True when b stands entirely above a: b starts at a's top (within tolerance) and rises over it.
bool StandsAbove(const SegmentStats& a, const SegmentStats& b, float tolerance,
                 float surface_step_m);
/// +1 when b stands entirely above a, -1 when a stands entirely above b, 0 otherwise.
int StackOrder(const SegmentStats& a, const SegmentStats& b, float tolerance, float surface_step_m);
/// True when a non-horizontal segment passes through the plane of a horizontal one.
bool PassesThroughSurface(const SegmentStats& surface, const SegmentStats& other, float tolerance);
/// (lambda_0 - lambda_1) / lambda_0 of the covariance: 1 for a line, 0 for a disc.
float Linearity(const SegmentStats& s);
/// True for a piece of a bar at most max_width_m across, vertical or horizontal.
bool IsBarPiece(const SegmentStats& s, float max_width_m, bool vertical);
/// A thin vertical part whose top ends just under a horizontal surface, within its extent.
bool IsLegUnder(const SegmentStats& leg, const SegmentStats& surface);
/// True when a vertical bar stands on the rim of a horizontal surface and rises over it.
bool IsPostOnRim(const SegmentStats& surface, const SegmentStats& post, float max_width_m);
/// True when a horizontal bar lies on a vertical one: a backrest's top bar on its posts.
bool IsCrossbarOnPost(const SegmentStats& post, const SegmentStats& bar, float max_width_m);
/// A contact where the upper segment rests on the lower one, rather than being its top.
bool IsSupportContact(const SegmentStats& lower, const SegmentStats& upper);

}  // namespace affmap::plugins
