#include "synth/furniture.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "synth/geometry.h"

namespace affmap::synth {
namespace {

constexpr double kMillimetre = 0.001;
constexpr double kCentreStep = 0.0001;
constexpr double kYawStep = 0.0001;

double Mm(double metres) { return RoundTo(metres, kMillimetre); }

/// A box part resting with its bottom at z = bottom_m.
Part BoxPart(double x, double y, double bottom_m, double sx, double sy, double sz) {
  Part part;
  part.type = Part::Type::kBox;
  part.size_m = Eigen::Vector3d(Mm(sx), Mm(sy), Mm(sz));
  part.centre_m = Eigen::Vector3d(x, y, bottom_m + 0.5 * part.size_m.z());
  return part;
}

/// A vertical cylinder part resting with its bottom at z = bottom_m.
Part CylinderPart(double x, double y, double bottom_m, double radius_m, double height_m) {
  Part part;
  part.type = Part::Type::kCylinder;
  part.radius_m = Mm(radius_m);
  part.height_m = Mm(height_m);
  part.centre_m = Eigen::Vector3d(x, y, bottom_m + 0.5 * part.height_m);
  return part;
}

/// Four legs under the corners of a rectangle, inset from its edges; round or square.
void AddLegs(Random& random, double half_x, double half_y, double inset_m, double height_m,
             double round_radius_m, double square_side_m, std::vector<Part>& parts) {
  const bool round = random.Chance(0.5);
  const double half_leg = round ? Mm(round_radius_m) : 0.5 * Mm(square_side_m);
  const double x = half_x - inset_m - half_leg, y = half_y - inset_m - half_leg;
  for (double sx : {1.0, -1.0}) {
    for (double sy : {1.0, -1.0}) {
      parts.push_back(round ? CylinderPart(sx * x, sy * y, 0.0, round_radius_m, height_m)
                            : BoxPart(sx * x, sy * y, 0.0, square_side_m, square_side_m, height_m));
    }
  }
}

/// 2-4 bars and a top bar across the back of the seat.
void AddBarBackrest(Random& random, double back_x, double seat_top_m, double width_m,
                    double depth_x_m, double top_m, std::vector<Part>& parts) {
  const int bars = random.UniformInt(2, 4);
  const double bar_width = Mm(random.Uniform(0.02, 0.03));
  const double top_bar_height = Mm(random.Uniform(0.03, 0.06));
  const double bar_height = top_m - top_bar_height - seat_top_m;
  const double span = 0.5 * (Mm(width_m) - bar_width);
  for (int i = 0; i < bars; ++i) {
    const double y = -span + 2.0 * span * i / (bars - 1);
    parts.push_back(BoxPart(back_x, y, seat_top_m, depth_x_m, bar_width, bar_height));
  }
  parts.push_back(
      BoxPart(back_x, 0.0, seat_top_m + bar_height, depth_x_m, width_m, top_bar_height));
}

/// Two posts, a slab between them and a top bar.
void AddSlabBackrest(Random& random, double back_x, double seat_top_m, double width_m,
                     double depth_x_m, double top_m, std::vector<Part>& parts) {
  const double post_width = Mm(random.Uniform(0.02, 0.03));
  const double top_bar_height = Mm(random.Uniform(0.03, 0.06));
  const double post_height = top_m - top_bar_height - seat_top_m;
  const double slab_height = Mm(std::min(post_height, random.Uniform(0.15, 0.3)));
  const double y = 0.5 * (Mm(width_m) - post_width);
  parts.push_back(BoxPart(back_x, y, seat_top_m, depth_x_m, post_width, post_height));
  parts.push_back(BoxPart(back_x, -y, seat_top_m, depth_x_m, post_width, post_height));
  parts.push_back(BoxPart(back_x, 0.0, seat_top_m + post_height - slab_height, depth_x_m,
                          Mm(width_m) - 2.0 * post_width, slab_height));
  parts.push_back(
      BoxPart(back_x, 0.0, seat_top_m + post_height, depth_x_m, width_m, top_bar_height));
}

}  // namespace

double RoundTo(double value, double step) { return std::round(value / step) * step; }

ObjectTemplate MakeTable(Random& random) {
  const double length = Mm(random.Uniform(1.0, 1.6)), depth = Mm(random.Uniform(0.55, 0.8));
  const double thickness = Mm(random.Uniform(0.03, 0.05));
  const double surface = Mm(random.Uniform(0.70, 0.76));
  const double leg_height = surface - thickness;
  ObjectTemplate table{"table", {BoxPart(0, 0, leg_height, length, depth, thickness)}};
  AddLegs(random, 0.5 * length, 0.5 * depth, Mm(random.Uniform(0.03, 0.08)), leg_height,
          random.Uniform(0.02, 0.03), random.Uniform(0.04, 0.06), table.parts);
  return table;
}

ChairTemplate MakeChair(Random& random) {
  const double depth = Mm(random.Uniform(0.40, 0.48)), width = Mm(random.Uniform(0.40, 0.48));
  const double thickness = Mm(random.Uniform(0.03, 0.05));
  const double seat_top = Mm(random.Uniform(0.40, 0.48));
  const double top = Mm(random.Uniform(std::max(0.72, seat_top + 0.25), 0.95));
  ChairTemplate chair;
  chair.shape.object_class = "chair";
  std::vector<Part>& parts = chair.shape.parts;
  parts.push_back(BoxPart(0, 0, seat_top - thickness, depth, width, thickness));
  AddLegs(random, 0.5 * depth, 0.5 * width, Mm(random.Uniform(0.0, 0.02)), seat_top - thickness,
          random.Uniform(0.012, 0.018), random.Uniform(0.025, 0.032), parts);
  const double back_depth = Mm(random.Uniform(0.02, 0.03));
  const double back_x = -0.5 * depth + 0.5 * back_depth;
  if (random.Chance(0.6)) {
    AddBarBackrest(random, back_x, seat_top, width, back_depth, top, parts);
  } else {
    AddSlabBackrest(random, back_x, seat_top, width, back_depth, top, parts);
  }
  chair.backrest_front_x_m = -0.5 * depth + back_depth;
  return chair;
}

ObjectTemplate MakeBox(double size_x_m, double size_y_m, double size_z_m) {
  return {"box", {BoxPart(0, 0, 0, size_x_m, size_y_m, size_z_m)}};
}

ObjectTemplate MakeBottle(Random& random) {
  const double body_height = Mm(random.Uniform(0.15, 0.25));
  return {
      "bottle",
      {CylinderPart(0, 0, 0, random.Uniform(0.025, 0.045), body_height),
       CylinderPart(0, 0, body_height, random.Uniform(0.012, 0.017), random.Uniform(0.04, 0.075))}};
}

ObjectTemplate MakeCan(Random& random) {
  return {"can", {CylinderPart(0, 0, 0, random.Uniform(0.03, 0.034), random.Uniform(0.1, 0.125))}};
}

ObjectTemplate MakeMug(Random& random) {
  const double radius = Mm(random.Uniform(0.035, 0.043));
  const double height = Mm(random.Uniform(0.08, 0.11));
  const double handle_height = Mm(0.6 * height);
  return {"mug",
          {CylinderPart(0, 0, 0, radius, height),
           BoxPart(radius + 0.01, 0, 0.5 * (height - handle_height), 0.03, 0.012, handle_height)}};
}

ObjectTemplate MakeBook(Random& random) {
  return {"book",
          {BoxPart(0, 0, 0, random.Uniform(0.14, 0.25), random.Uniform(0.11, 0.21),
                   random.Uniform(0.02, 0.05))}};
}

double TemplateRadius(const ObjectTemplate& shape) {
  double radius = 0.0;
  for (const Part& part : shape.parts) {
    const double reach =
        part.type == Part::Type::kBox ? 0.5 * part.size_m.head<2>().norm() : part.radius_m;
    radius = std::max(radius, part.centre_m.head<2>().norm() + reach);
  }
  return radius;
}

double TemplateHeight(const ObjectTemplate& shape) {
  double top = 0.0;
  for (const Part& part : shape.parts) top = std::max(top, PartTopZ(part));
  return top;
}

SceneObject PlaceTemplate(const ObjectTemplate& shape, const Eigen::Vector3d& origin_base_m,
                          double yaw_rad) {
  const double yaw = RoundTo(std::remainder(yaw_rad, 2.0 * std::numbers::pi), kYawStep);
  const Eigen::Rotation2Dd rotation(yaw);
  SceneObject object;
  object.object_class = shape.object_class;
  for (Part part : shape.parts) {
    const Eigen::Vector2d xy = origin_base_m.head<2>() + rotation * part.centre_m.head<2>();
    part.centre_m = Eigen::Vector3d(RoundTo(xy.x(), kCentreStep), RoundTo(xy.y(), kCentreStep),
                                    RoundTo(origin_base_m.z() + part.centre_m.z(), kCentreStep));
    part.yaw_rad = yaw;
    object.parts.push_back(part);
  }
  return object;
}

}  // namespace affmap::synth
