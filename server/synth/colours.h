// Base colours of parts: drawn from a palette per object class, seeded by the scene, so every
// view of a scene sees the same colours and no colour needs storing in scene.json.
#pragma once

#include <cstdint>
#include <string>

#include "core/scene.h"

namespace affmap::synth {

/// An 8-bit colour.
struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

/// The base colour of part `part_index` of an object. Objects have a main and a trim colour:
/// table legs, chair legs and bottle necks take the trim colour, every other part the main one.
Rgb PartBaseColour(const SceneObject& object, size_t part_index, uint64_t colour_seed);

/// True for classes drawn plain, without shading (floor and walls).
bool IsPlainClass(const SceneObject& object);

/// Packs a colour as 0x00RRGGBB, scaled by a shading factor in [0, 1].
uint32_t PackShaded(const Rgb& colour, double shade);

/// A seed from a scene name (FNV-1a), so a scene renders the same colours wherever it is loaded.
uint64_t SeedFromName(const std::string& name);

}  // namespace affmap::synth
