// Random shapes of office objects, built in their own frame: origin at the centre of the
// footprint on the object's bottom (z = 0), yaw 0. Sizes are whole millimetres so that stacked
// parts touch exactly after the centres are rounded to 0.1 mm.
#pragma once

#include <string>
#include <vector>

#include "core/scene.h"
#include "synth/random.h"

namespace affmap::synth {

/// An object's class and parts in its own frame.
struct ObjectTemplate {
  std::string object_class;
  std::vector<Part> parts;
};

/// A chair, with what tucking it at a table needs.
struct ChairTemplate {
  ObjectTemplate shape;           ///< seat first, then 4 legs, then the backrest; faces +x
  double backrest_front_x_m = 0;  ///< local x of the backrest's face toward the seat
};

/// A table: a top slab 0.03-0.05 m thick whose surface is 0.70-0.76 m high, on 4 square or round
/// legs. The top is part 0; its long side runs along x.
ObjectTemplate MakeTable(Random& random);
/// A chair: seat, 4 thin legs, and a backrest of 2-4 bars plus a top bar, or a slab between two
/// posts plus a top bar; 0.72-0.95 m high overall.
ChairTemplate MakeChair(Random& random);
/// A box with the given extents (metres, rounded to millimetres).
ObjectTemplate MakeBox(double size_x_m, double size_y_m, double size_z_m);
/// A bottle: a body cylinder 0.05-0.09 m across and a neck cylinder on top.
ObjectTemplate MakeBottle(Random& random);
/// A drink can.
ObjectTemplate MakeCan(Random& random);
/// A mug: a cylinder plus a thin handle box on its +x side.
ObjectTemplate MakeMug(Random& random);
/// A book lying flat: a thin box.
ObjectTemplate MakeBook(Random& random);

/// Radius of the smallest vertical cylinder about the origin that holds the template's parts.
double TemplateRadius(const ObjectTemplate& shape);
/// Height of the template's top above its bottom.
double TemplateHeight(const ObjectTemplate& shape);

/// The template placed with its origin at origin_base_m and turned by yaw_rad about +z, as a
/// scene object (id 0, movable). The yaw is rounded to 1e-4 rad and centres to 0.1 mm first.
SceneObject PlaceTemplate(const ObjectTemplate& shape, const Eigen::Vector3d& origin_base_m,
                          double yaw_rad);

/// Rounds to a multiple of step (used for millimetres and the stored precision).
double RoundTo(double value, double step);

}  // namespace affmap::synth
