// Boxes: free, against a wall, beside a box or table, stacked, on a table, under a table top.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "synth/furniture.h"
#include "synth/samplers.h"

namespace affmap::synth {
namespace {

constexpr double kMinSideM = 0.15;
constexpr double kMaxSideM = 0.7;
constexpr double kOnFloorToleranceM = 1e-6;

enum class BoxPlacement { kFree, kAgainstWall, kBeside, kStacked, kOnTable, kUnderTable };

BoxPlacement DrawPlacement(Random& random) {
  constexpr double kWeights[] = {0.22, 0.14, 0.18, 0.14, 0.14, 0.18};
  double draw = random.Unit();
  for (int i = 0; i < 5; ++i) {
    if (draw < kWeights[i]) return static_cast<BoxPlacement>(i);
    draw -= kWeights[i];
  }
  return BoxPlacement::kUnderTable;
}

Eigen::Vector3d DrawSize(Random& random, double max_x, double max_y, double max_z) {
  auto side = [&random](double high) {
    return random.Uniform(kMinSideM, std::max(kMinSideM, high));
  };
  return {side(max_x), side(max_y), side(max_z)};
}

SceneObject Placed(const Eigen::Vector3d& size, const PlanarPose& pose, double bottom_z_m) {
  return PlaceTemplate(MakeBox(size.x(), size.y(), size.z()),
                       {pose.xy_m.x(), pose.xy_m.y(), bottom_z_m}, pose.yaw_rad);
}

std::optional<SceneObject> Free(Random& random) {
  const Eigen::Vector3d size = DrawSize(random, kMaxSideM, kMaxSideM, kMaxSideM);
  return Placed(size, {RandomFloorPoint(random), random.Angle()}, 0.0);
}

std::optional<SceneObject> AgainstWall(Random& random, const LayoutState& state) {
  const Eigen::Vector3d size = DrawSize(random, kMaxSideM, kMaxSideM, kMaxSideM);
  const auto pose =
      PoseAgainstWall(random, state.room, 0.5 * size.head<2>(), random.Uniform(0.001, 0.03));
  if (!pose) return std::nullopt;
  return Placed(size, *pose, 0.0);
}

std::optional<SceneObject> Beside(Random& random, const LayoutState& state) {
  std::vector<int> references = state.IndicesOf("table");
  for (int box : state.IndicesOf("box")) {
    if (ComputeObjectBox(state.objects[box]).bottom_z_m < kOnFloorToleranceM) {
      references.push_back(box);
    }
  }
  const std::optional<int> reference = PickOne(random, references);
  if (!reference) return std::nullopt;
  const Eigen::Vector3d size = DrawSize(random, kMaxSideM, kMaxSideM, kMaxSideM);
  const Footprint footprint = ComputeObjectBox(state.objects[*reference]).footprint;
  return Placed(
      size, PoseBeside(random, footprint, 0.5 * size.head<2>(), random.Uniform(0.001, 0.05)), 0.0);
}

std::optional<SceneObject> Stacked(Random& random, const LayoutState& state) {
  const std::optional<int> base = PickOne(random, state.IndicesOf("box"));
  if (!base) return std::nullopt;
  const Surface top = TopSurfaceOf(state.objects[*base]);
  const Eigen::Vector2d base_size = 2.0 * top.footprint.half_size_m;
  const Eigen::Vector3d size =
      DrawSize(random, std::min(0.6, base_size.x()), std::min(0.6, base_size.y()), 0.45);
  const Eigen::Vector2d shift(random.Uniform(-0.25, 0.25) * top.footprint.half_size_m.x(),
                              random.Uniform(-0.25, 0.25) * top.footprint.half_size_m.y());
  const double yaw = top.footprint.yaw_rad + (random.Chance(0.5) ? 0.0 : random.Uniform(-0.1, 0.1));
  const Eigen::Vector2d xy =
      top.footprint.centre_m + Eigen::Rotation2Dd(top.footprint.yaw_rad) * shift;
  return Placed(size, {xy, yaw}, top.top_z_m);
}

std::optional<SceneObject> OnTable(Random& random, const LayoutState& state) {
  const std::optional<int> table = PickOne(random, state.IndicesOf("table"));
  if (!table) return std::nullopt;
  const Surface top = TopSurfaceOf(state.objects[*table]);
  const Eigen::Vector3d size = DrawSize(random, 0.4, 0.4, 0.4);
  const auto xy = RandomPointOn(random, top, 0.5 * size.head<2>().norm());
  if (!xy) return std::nullopt;
  const double yaw = random.Chance(0.5) ? top.footprint.yaw_rad : random.Angle();
  return Placed(size, {*xy, yaw}, top.top_z_m);
}

/// Under a table top; the gap above the box is often under 0.1 m.
std::optional<SceneObject> UnderTable(Random& random, const LayoutState& state) {
  const std::optional<int> table = PickOne(random, state.IndicesOf("table"));
  if (!table) return std::nullopt;
  const Part& top_part = state.objects[*table].parts.front();
  const Surface top = TopSurfaceOf(state.objects[*table]);
  const double gap = random.Chance(0.7) ? random.Uniform(0.005, 0.1) : random.Uniform(0.1, 0.3);
  const double height = std::clamp(PartBottomZ(top_part) - gap, kMinSideM, kMaxSideM);
  const Eigen::Vector2d top_size = 2.0 * top.footprint.half_size_m;
  Eigen::Vector3d size = DrawSize(random, std::min(kMaxSideM, 0.8 * top_size.x()),
                                  std::min(kMaxSideM, 0.8 * top_size.y()), kMaxSideM);
  size.z() = height;
  const auto xy = RandomPointOn(random, top, 0.5 * size.head<2>().maxCoeff());
  if (!xy) return std::nullopt;
  const double yaw = top.footprint.yaw_rad + (random.Chance(0.7) ? 0.0 : random.Uniform(-0.2, 0.2));
  return Placed(size, {*xy, yaw}, 0.0);
}

}  // namespace

std::optional<SceneObject> SampleBox(Random& random, const LayoutState& state) {
  switch (DrawPlacement(random)) {
    case BoxPlacement::kFree:
      return Free(random);
    case BoxPlacement::kAgainstWall:
      return AgainstWall(random, state);
    case BoxPlacement::kBeside:
      return Beside(random, state);
    case BoxPlacement::kStacked:
      return Stacked(random, state);
    case BoxPlacement::kOnTable:
      return OnTable(random, state);
    case BoxPlacement::kUnderTable:
      return UnderTable(random, state);
  }
  return std::nullopt;
}

}  // namespace affmap::synth
