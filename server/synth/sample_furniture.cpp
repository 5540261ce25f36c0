// Tables and chairs.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "synth/furniture.h"
#include "synth/samplers.h"

namespace affmap::synth {
namespace {

constexpr double kTableAgainstWallChance = 0.35;
constexpr double kTuckedChairChance = 0.55;
constexpr double kCloseBackrestChance = 0.6;

/// One side of a table top: outward normal, tangent, and the top's half extents along them.
struct TableSide {
  Eigen::Vector2d normal, tangent;
  double half_normal_m = 0.0, half_tangent_m = 0.0;
};

/// Mostly the long side facing the robot, sometimes the far long side or a short side.
TableSide PickTableSide(Random& random, const Footprint& top) {
  const Eigen::Rotation2Dd rotation(top.yaw_rad);
  const Eigen::Vector2d along = rotation * Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across = rotation * Eigen::Vector2d::UnitY();
  const Eigen::Vector2d facing = across.dot(-top.centre_m) > 0 ? across : -across;
  const double draw = random.Unit();
  if (draw < 0.6) return {facing, along, top.half_size_m.y(), top.half_size_m.x()};
  if (draw < 0.8) return {-facing, along, top.half_size_m.y(), top.half_size_m.x()};
  const Eigen::Vector2d end = draw < 0.9 ? along : -along;
  return {end, across, top.half_size_m.x(), top.half_size_m.y()};
}

SceneObject TuckedChair(Random& random, const ChairTemplate& chair, const SceneObject& table) {
  const TableSide side = PickTableSide(random, TopSurfaceOf(table).footprint);
  const double half_width = 0.5 * chair.shape.parts.front().size_m.y();
  const double slide = std::max(0.0, side.half_tangent_m - half_width);
  const double gap = random.Chance(kCloseBackrestChance) ? random.Uniform(0.001, 0.09)
                                                         : random.Uniform(0.12, 0.45);
  const double offset_normal = side.half_normal_m + gap + chair.backrest_front_x_m;
  const Eigen::Vector2d origin = TopSurfaceOf(table).footprint.centre_m +
                                 offset_normal * side.normal +
                                 random.Uniform(-slide, slide) * side.tangent;
  const double facing_table = std::atan2(-side.normal.y(), -side.normal.x());
  const double turn = random.Chance(0.5) ? 0.0 : random.Uniform(-0.05, 0.05);
  return PlaceTemplate(chair.shape, {origin.x(), origin.y(), 0.0}, facing_table + turn);
}

}  // namespace

std::optional<SceneObject> SampleTable(Random& random, const LayoutState& state) {
  const ObjectTemplate table = MakeTable(random);
  const Eigen::Vector2d half_top = 0.5 * table.parts.front().size_m.head<2>();
  std::optional<PlanarPose> pose;
  if (random.Chance(kTableAgainstWallChance)) {
    pose = PoseAgainstWall(random, state.room, half_top, random.Uniform(0.001, 0.05));
  }
  if (!pose) pose = PlanarPose{RandomFloorPoint(random), random.Angle()};
  return PlaceTemplate(table, {pose->xy_m.x(), pose->xy_m.y(), 0.0}, pose->yaw_rad);
}

std::optional<SceneObject> SampleChair(Random& random, const LayoutState& state) {
  const ChairTemplate chair = MakeChair(random);
  const std::optional<int> table = PickOne(random, state.IndicesOf("table"));
  if (table && random.Chance(kTuckedChairChance)) {
    return TuckedChair(random, chair, state.objects[*table]);
  }
  const Eigen::Vector2d xy = RandomFloorPoint(random);
  return PlaceTemplate(chair.shape, {xy.x(), xy.y(), 0.0}, random.Angle());
}

}  // namespace affmap::synth
