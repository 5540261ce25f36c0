#include "synth/labelling.h"

#include <algorithm>
#include <cmath>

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

bool IsPushable(const std::vector<SceneObject>& objects, int index, const SupportGraph& graph,
                const Eigen::Vector3d& direction, const RobotProfile& profile) {
  if (!ReachesIntoBand(ComputeObjectBox(objects[index]), profile)) return false;
  std::vector<bool> ignored = MarkIndices(objects.size(), SupportersOf(graph, index));
  for (int load : LoadOf(graph, index)) ignored[load] = true;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (IsFloor(objects[i])) ignored[i] = true;
  }
  return SweepIsFree(objects, index, direction, profile.block_clearance_m, ignored);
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
  const int steps = static_cast<int>(std::lround(clearance_m / kSweepStepM));
  for (size_t other = 0; other < objects.size(); ++other) {
    if (static_cast<int>(other) == index || ignored[other]) continue;
    for (int step = 1; step <= steps; ++step) {
      const Eigen::Vector3d offset_m = direction * (step * kSweepStepM);
      if (ObjectsOverlap(objects[index], offset_m, objects[other])) return false;
    }
  }
  return true;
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
  const Eigen::Vector3d directions[4] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                         Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
  const int push_labels[4] = {kPushableForward, kPushableBackward, kPushableLeft, kPushableRight};
  for (int d = 0; d < 4; ++d) {
    labels[push_labels[d]] = IsPushable(objects, index, graph, directions[d], profile);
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
