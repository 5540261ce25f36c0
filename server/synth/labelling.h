// The labelling rules of ../shared/spec/affordance-labels.md applied to a scene's full geometry.
// Everything is in the robot base frame: x forward, y left, z up, metres.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "core/labels.h"
#include "core/scene.h"

namespace affmap::synth {

/// Who rests on whom, by index into the object list.
struct SupportGraph {
  std::vector<std::vector<int>> rests_on;  ///< rests_on[a]: the objects a rests on directly
  std::vector<std::vector<int>> carries;   ///< carries[b]: the objects resting directly on b
};

/// True when a rests on b: a's lowest point is within tolerance of the top of a part of b and
/// a's footprint overlaps that part's footprint (or b is a floor and a's bottom is near z = 0).
bool RestsOn(const SceneObject& a, const SceneObject& b, double support_tolerance_m);
/// The direct support relations between all objects.
SupportGraph ComputeSupportGraph(const std::vector<SceneObject>& objects,
                                 double support_tolerance_m);
/// The load of an object: what rests on it, what rests on those, and so on (sorted indices).
std::vector<int> LoadOf(const SupportGraph& graph, int index);
/// The supporters of an object: what it rests on, and what that rests on (sorted indices).
std::vector<int> SupportersOf(const SupportGraph& graph, int index);

/// True when object `index`, moved by s * direction for every s in (0, clearance_m] sampled at
/// 0.01 m steps, overlaps none of the objects not marked in `ignored`.
bool SweepIsFree(const std::vector<SceneObject>& objects, int index,
                 const Eigen::Vector3d& direction, double clearance_m,
                 const std::vector<bool>& ignored);

/// The unit vector (base frame) of a push label, kPushableForward (+x) to kPushableRight (-y);
/// std::invalid_argument for any other label.
Eigen::Vector3d PushDirection(int push_label);

/// Why a push of an object is blocked: each object in its way and how far the push travels
/// before it meets the nearest, whether it lies outside the band of heights the arms reach, and
/// whether it is movable at all. The push is free when objects is empty and both flags are false.
struct PushBlockers {
  std::vector<int> objects;   ///< indices of the objects it meets, ascending
  bool out_of_reach = false;  ///< its top below reach_min_z_m or its bottom above reach_max_z_m
  bool not_movable = false;   ///< a static object or one without parts: never pushable
  /// The least travel (metres, a multiple of the 0.01 m sweep step) at which it meets one of
  /// objects: 0.01 for a blocker it touches, the first step past the gap for one a gap away;
  /// infinity when objects is empty.
  double contact_m = std::numeric_limits<double>::infinity();
};

/// The push rule of object `index` along direction, explained: the objects other than the floor,
/// its supporters and its load that it meets within block_clearance_m, the travel to the first
/// of them, and the reach band. Only not_movable for static objects and objects without parts.
PushBlockers FindPushBlockers(const std::vector<SceneObject>& objects, int index,
                              const SupportGraph& graph, const Eigen::Vector3d& direction,
                              const RobotProfile& profile);

/// The six labels of one object under the profile (all false for static objects and objects
/// without parts).
LabelTruth ComputeObjectLabels(const std::vector<SceneObject>& objects, int index,
                               const SupportGraph& graph, const RobotProfile& profile);

/// True when an object has a part thin enough to grip whose top the arms reach.
bool IsGraspable(const SceneObject& object, const RobotProfile& profile);

/// Recomputes the labels of every object of the scene with the scene's robot profile.
void ComputeLabels(Scene& scene);

}  // namespace affmap::synth
