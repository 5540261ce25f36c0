#include "synth/labelling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "synth/geometry.h"

namespace affmap::synth {
namespace {

constexpr double kSweepStepM = 0.01;
// Limits are inclusive; this absorbs floating-point error in sums of stored (mm) dimensions.
constexpr double kLimitSlackM = 1e-9;

bool IsFloor(const SceneObject& object) { return object.object_class == "floor"; }

/// Indices reachable from `start` along `edges`, excluding start itself, sorted.
std::vector<int> Closure(const std::vector<std::vector<int>>& edges, int start) {
  std::vector<bool> seen(edges.size(), false);
  std::vector<int> stack = {start}, reached;
  seen[start] = true;
  while (!stack.empty()) {
    const int current = stack.back();
    stack.pop_back();
    for (int next : edges[current]) {
      if (seen[next]) continue;
      seen[next] = true;
      reached.push_back(next);
      stack.push_back(next);
    }
  }
  std::sort(reached.begin(), reached.end());
  return reached;
}

std::vector<bool> MarkIndices(size_t count, const std::vector<int>& indices) {
  std::vector<bool> marks(count, false);
  for (int index : indices) marks[index] = true;
  return marks;
}

/// True when the object's box reaches into the band of heights the arms touch.
bool ReachesIntoBand(const ObjectBox& box, const RobotProfile& profile) {
  return box.top_z_m >= profile.reach_min_z_m - kLimitSlackM &&
         box.bottom_z_m <= profile.reach_max_z_m + kLimitSlackM;
}

/// The objects a push of object `index` ignores: the floor, its supporters and its load.
std::vector<bool> IgnoredByPush(const std::vector<SceneObject>& objects, int index,
                                const SupportGraph& graph) {
  std::vector<bool> ignored = MarkIndices(objects.size(), SupportersOf(graph, index));
  for (int load : LoadOf(graph, index)) ignored[load] = true;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (IsFloor(objects[i])) ignored[i] = true;
  }
  return ignored;
}

/// The first step k (travel k * kSweepStepM, in (0, clearance_m]) at which object `index`, moved
/// along direction, overlaps object `other`; 0 when it never does.
int FirstMeetingStep(const std::vector<SceneObject>& objects, int index,
                     const Eigen::Vector3d& direction, double clearance_m, size_t other) {
  const int steps = static_cast<int>(std::lround(clearance_m / kSweepStepM));
  for (int step = 1; step <= steps; ++step) {
    const Eigen::Vector3d offset_m = direction * (step * kSweepStepM);
    if (ObjectsOverlap(objects[index], offset_m, objects[other])) return step;
  }
  return 0;
}

/// An object a sweep meets and the step of the first travel at which it does.
struct Met {
  int index = 0;
  int step = 0;  ///< travel step * kSweepStepM
};

/// The objects not marked in ignored (nor object `index` itself) that object `index` meets moved
/// along direction within clearance_m, ascending; only the first of them when first_only.
std::vector<Met> SweptInto(const std::vector<SceneObject>& objects, int index,
                           const Eigen::Vector3d& direction, double clearance_m,
                           const std::vector<bool>& ignored, bool first_only) {
  std::vector<Met> met;
  for (size_t other = 0; other < objects.size(); ++other) {
    if (static_cast<int>(other) == index || ignored[other]) continue;
    const int step = FirstMeetingStep(objects, index, direction, clearance_m, other);
    if (step == 0) continue;
    met.push_back({static_cast<int>(other), step});
    if (first_only) break;
  }
  return met;
}

bool IsPushable(const std::vector<SceneObject>& objects, int index, const SupportGraph& graph,
                const Eigen::Vector3d& direction, const RobotProfile& profile) {
  if (!ReachesIntoBand(ComputeObjectBox(objects[index]), profile)) return false;
  return SweepIsFree(objects, index, direction, profile.block_clearance_m,
                     IgnoredByPush(objects, index, graph));
}

bool IsLiftable(const std::vector<SceneObject>& objects, int index, const SupportGraph& graph,
                const RobotProfile& profile) {
  if (!graph.carries[index].empty()) return false;
  const ObjectBox box = ComputeObjectBox(objects[index]);
  const Eigen::Vector2d extent_m = 2.0 * box.footprint.half_size_m;
  if (extent_m.maxCoeff() > profile.lift_max_footprint_m + kLimitSlackM) return false;
  if (box.height_m() > profile.lift_max_height_m + kLimitSlackM) return false;
  const std::vector<bool> ignored = MarkIndices(objects.size(), SupportersOf(graph, index));
  return SweepIsFree(objects, index, Eigen::Vector3d::UnitZ(), profile.lift_clearance_m, ignored);
}

}  // namespace

bool RestsOn(const SceneObject& a, const SceneObject& b, double support_tolerance_m) {
  if (a.parts.empty() || b.parts.empty()) return false;
  const ObjectBox box_a = ComputeObjectBox(a);
  if (IsFloor(b) && std::abs(box_a.bottom_z_m) <= support_tolerance_m + kLimitSlackM) return true;
  for (const Part& part : b.parts) {
    if (std::abs(box_a.bottom_z_m - PartTopZ(part)) > support_tolerance_m + kLimitSlackM) continue;
    if (FootprintsOverlap(box_a.footprint, PartFootprint(part))) return true;
  }
  return false;
}

SupportGraph ComputeSupportGraph(const std::vector<SceneObject>& objects,
                                 double support_tolerance_m) {
  SupportGraph graph;
  graph.rests_on.resize(objects.size());
  graph.carries.resize(objects.size());
  for (size_t a = 0; a < objects.size(); ++a) {
    for (size_t b = 0; b < objects.size(); ++b) {
      if (a == b || !RestsOn(objects[a], objects[b], support_tolerance_m)) continue;
      graph.rests_on[a].push_back(static_cast<int>(b));
      graph.carries[b].push_back(static_cast<int>(a));
    }
  }
  return graph;
}

std::vector<int> LoadOf(const SupportGraph& graph, int index) {
  return Closure(graph.carries, index);
}

std::vector<int> SupportersOf(const SupportGraph& graph, int index) {
  return Closure(graph.rests_on, index);
}

bool SweepIsFree(const std::vector<SceneObject>& objects, int index,
                 const Eigen::Vector3d& direction, double clearance_m,
                 const std::vector<bool>& ignored) {
  return SweptInto(objects, index, direction, clearance_m, ignored, /*first_only=*/true).empty();
}

Eigen::Vector3d PushDirection(int push_label) {
  switch (push_label) {
    case kPushableForward:
      return Eigen::Vector3d::UnitX();
    case kPushableBackward:
      return -Eigen::Vector3d::UnitX();
    case kPushableLeft:
      return Eigen::Vector3d::UnitY();
    case kPushableRight:
      return -Eigen::Vector3d::UnitY();
    default:
      throw std::invalid_argument("not a push label: " + std::to_string(push_label));
  }
}

PushBlockers FindPushBlockers(const std::vector<SceneObject>& objects, int index,
                              const SupportGraph& graph, const Eigen::Vector3d& direction,
                              const RobotProfile& profile) {
  PushBlockers blockers;
  if (objects[index].is_static || objects[index].parts.empty()) {
    blockers.not_movable = true;
    return blockers;
  }
  blockers.out_of_reach = !ReachesIntoBand(ComputeObjectBox(objects[index]), profile);
  for (const Met& met : SweptInto(objects, index, direction, profile.block_clearance_m,
                                  IgnoredByPush(objects, index, graph), /*first_only=*/false)) {
    blockers.objects.push_back(met.index);
    blockers.contact_m = std::min(blockers.contact_m, met.step * kSweepStepM);
  }
  return blockers;
}

bool IsGraspable(const SceneObject& object, const RobotProfile& profile) {
  for (const Part& part : object.parts) {
    if (PartSmallestDimension(part) <= profile.grip_max_width_m + kLimitSlackM &&
        PartTopZ(part) >= profile.reach_min_z_m - kLimitSlackM) {
      return true;
    }
  }
  return false;
}

LabelTruth ComputeObjectLabels(const std::vector<SceneObject>& objects, int index,
                               const SupportGraph& graph, const RobotProfile& profile) {
  LabelTruth labels{};
  if (objects[index].is_static || objects[index].parts.empty()) return labels;
  for (int label = kPushableForward; label <= kPushableRight; ++label) {
    labels[label] = IsPushable(objects, index, graph, PushDirection(label), profile);
  }
  labels[kLiftable] = IsLiftable(objects, index, graph, profile);
  labels[kGraspable] = IsGraspable(objects[index], profile);
  return labels;
}

void ComputeLabels(Scene& scene) {
  const SupportGraph graph = ComputeSupportGraph(scene.objects, scene.profile.support_tolerance_m);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    scene.objects[i].labels =
        ComputeObjectLabels(scene.objects, static_cast<int>(i), graph, scene.profile);
  }
}

}  // namespace affmap::synth
