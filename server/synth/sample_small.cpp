// Bottles, cans, mugs and books: mostly on tables (often side by side), a few on a book, a box
// or a chair seat.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "synth/furniture.h"
#include "synth/labelling.h"
#include "synth/samplers.h"

namespace affmap::synth {
namespace {

constexpr double kSideBySideChance = 0.5;
constexpr double kSupportToleranceM = 1e-4;  // small objects stand exactly on their support

ObjectTemplate DrawShape(Random& random) {
  const double draw = random.Unit();
  if (draw < 0.2) return MakeBottle(random);
  if (draw < 0.55) return MakeCan(random);
  if (draw < 0.75) return MakeMug(random);
  return MakeBook(random);
}

/// Radius of the main part about the origin: it must stand on the surface (a handle may not).
double StandingRadius(const ObjectTemplate& shape) {
  const Part& body = shape.parts.front();
  return body.type == Part::Type::kCylinder ? body.radius_m : 0.5 * body.size_m.head<2>().norm();
}

std::string DrawSupportClass(Random& random) {
  const double draw = random.Unit();
  if (draw < 0.72) return "table";
  if (draw < 0.82) return "book";
  if (draw < 0.92) return "box";
  return "chair";
}

/// Where to stand next to a small object already on the support, with a gap of 0-0.06 m.
std::optional<Eigen::Vector2d> BesideNeighbour(Random& random, const LayoutState& state,
                                               int support, double radius_m) {
  std::vector<int> neighbours;
  for (size_t i = 0; i < state.objects.size(); ++i) {
    const std::string& object_class = state.objects[i].object_class;
    const bool small = object_class == "bottle" || object_class == "can" || object_class == "mug" ||
                       object_class == "book";
    if (small && RestsOn(state.objects[i], state.objects[support], kSupportToleranceM)) {
      neighbours.push_back(static_cast<int>(i));
    }
  }
  const std::optional<int> neighbour = PickOne(random, neighbours);
  if (!neighbour) return std::nullopt;
  const Footprint body = PartFootprint(state.objects[*neighbour].parts.front());
  const double neighbour_radius = body.is_circle ? body.radius_m : body.half_size_m.norm();
  const double distance = neighbour_radius + radius_m + random.Uniform(0.001, 0.06);
  const Eigen::Vector2d xy =
      body.centre_m + Eigen::Rotation2Dd(random.Angle()) * Eigen::Vector2d(distance, 0.0);
  if (!Holds(TopSurfaceOf(state.objects[support]), xy, radius_m)) return std::nullopt;
  return xy;
}

}  // namespace

std::optional<SceneObject> SampleSmallObject(Random& random, const LayoutState& state) {
  const ObjectTemplate shape = DrawShape(random);
  const std::string support_class = DrawSupportClass(random);
  const std::optional<int> support = PickOne(random, state.IndicesOf(support_class));
  if (!support) return std::nullopt;
  const Surface surface = TopSurfaceOf(state.objects[*support]);
  const double radius = StandingRadius(shape);
  std::optional<Eigen::Vector2d> xy;
  if (support_class == "table" && random.Chance(kSideBySideChance)) {
    xy = BesideNeighbour(random, state, *support, radius);
  }
  if (!xy) {
    // A mug may stand on a book narrower than itself: fit at most 90 % of the surface.
    xy = RandomPointOn(random, surface,
                       std::min(radius, 0.9 * surface.footprint.half_size_m.minCoeff()));
  }
  if (!xy) return std::nullopt;
  return PlaceTemplate(shape, {xy->x(), xy->y(), surface.top_z_m}, random.Angle());
}

}  // namespace affmap::synth
