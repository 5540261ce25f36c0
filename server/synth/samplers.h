// Candidate objects for the layout's rejection sampling: each call draws a new shape and pose;
// nothing when the layout offers no place of the drawn kind (no table to stand on, say).
#pragma once

#include <optional>

#include "core/scene.h"
#include "synth/placement.h"
#include "synth/random.h"

namespace affmap::synth {

/// A table standing free or against a wall.
std::optional<SceneObject> SampleTable(Random& random, const LayoutState& state);
/// A chair standing free or tucked at a table (mostly on the side facing the robot).
std::optional<SceneObject> SampleChair(Random& random, const LayoutState& state);
/// A box: free, against a wall, beside a box or table, stacked, on a table or under a table top.
std::optional<SceneObject> SampleBox(Random& random, const LayoutState& state);
/// A bottle, can, mug or book: mostly on tables, a few on a book, a box or a chair seat.
std::optional<SceneObject> SampleSmallObject(Random& random, const LayoutState& state);

}  // namespace affmap::synth
