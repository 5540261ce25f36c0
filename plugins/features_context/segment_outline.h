// A segment's outline seen from above and how far it travels along a horizontal direction before
// it meets a point: the push sweep's precise test, which the voxel rows only pre-select. Base
// frame xy, metres.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace affmap::plugins {

/// The convex hull of the finite points, counter-clockwise, without repeated or collinear
/// corners (one or two corners when the points are one point or on a line; empty for none).
std::vector<Eigen::Vector2f> ConvexOutline(std::vector<Eigen::Vector2f> points);

/// How far (metres, at least 0) the outline moves along the unit direction u before its leading
/// edge reaches point: INFINITY when the point lies beside its path (more than margin_m beyond
/// the outline across u), or more than margin_m behind the leading edge (a point over the
/// outline's own footprint, or behind it, is not met by moving forward; nor is a point that is
/// not finite).
float TravelToPoint(const std::vector<Eigen::Vector2f>& outline, const Eigen::Vector2f& point,
                    const Eigen::Vector2f& u, float margin_m);

/// True when the point lies inside the outline or on its boundary, with no tolerance. The
/// outline must be convex and counter-clockwise, as ConvexOutline makes it; one of fewer than
/// three corners contains nothing.
bool OutlineContains(const std::vector<Eigen::Vector2f>& outline, const Eigen::Vector2f& point);

/// Where the outline's leading edge along the unit direction u lies (metres along u, from
/// nearest_m to furthest_m) for the lateral coordinates (across u, positive to its left) in
/// [w_low_m, w_high_m], the band clamped to the outline's lateral extent as TravelToPoint clamps
/// a point beside it. TravelToPoint meets a point of the band within clearance only when the
/// point lies from nearest_m - margin_m to furthest_m + clearance along u. False, with the
/// outputs unspecified, when the whole band lies more than margin_m beside the outline (or the
/// outline is empty).
bool LeadingEdgeRange(const std::vector<Eigen::Vector2f>& outline, const Eigen::Vector2f& u,
                      float w_low_m, float w_high_m, float margin_m, float& nearest_m,
                      float& furthest_m);

}  // namespace affmap::plugins
