#include "synth/colours.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string_view>

#include "synth/random.h"

namespace affmap::synth {
namespace {

constexpr int kChannelJitter = 12;

struct ClassPalette {
  std::string_view object_class;
  std::span<const Rgb> main;
  std::span<const Rgb> trim;
};

constexpr Rgb kFloor[] = {{130, 106, 108}, {120, 112, 100}, {150, 140, 125}, {96, 92, 88}};
constexpr Rgb kWall[] = {{118, 117, 122}, {200, 195, 185}, {180, 186, 192}, {222, 216, 200}};
constexpr Rgb kTableTop[] = {
    {216, 232, 230}, {186, 104, 78}, {150, 110, 70}, {92, 62, 42}, {170, 170, 165}};
constexpr Rgb kMetal[] = {{90, 96, 96}, {115, 138, 131}, {40, 40, 42}, {180, 180, 186}};
constexpr Rgb kChair[] = {{123, 28, 33}, {16, 39, 84}, {42, 104, 58}, {32, 32, 34}, {112, 80, 52}};
constexpr Rgb kBox[] = {{190, 150, 100}, {170, 130, 85},  {204, 172, 122}, {60, 90, 160},
                        {200, 60, 50},   {228, 228, 224}, {80, 140, 80}};
constexpr Rgb kBottle[] = {{40, 120, 60}, {60, 100, 180}, {210, 214, 226}, {180, 60, 40}};
constexpr Rgb kCap[] = {{240, 240, 240}, {200, 30, 30}, {30, 40, 200}, {20, 20, 20}};
constexpr Rgb kCan[] = {
    {200, 20, 30}, {24, 24, 24}, {200, 200, 210}, {30, 90, 180}, {240, 200, 40}};
constexpr Rgb kMug[] = {{240, 240, 240}, {200, 60, 40}, {40, 60, 150}, {245, 240, 60}};
constexpr Rgb kBook[] = {
    {243, 241, 60}, {30, 60, 140}, {150, 30, 30}, {30, 110, 60}, {230, 230, 220}};
constexpr Rgb kOther[] = {{128, 128, 128}};

constexpr ClassPalette kPalettes[] = {
    {"floor", kFloor, kFloor}, {"wall", kWall, kWall}, {"table", kTableTop, kMetal},
    {"chair", kChair, kMetal}, {"box", kBox, kBox},    {"bottle", kBottle, kCap},
    {"can", kCan, kCan},       {"mug", kMug, kMug},    {"book", kBook, kBook},
};

ClassPalette PaletteOf(const std::string& object_class) {
  for (const ClassPalette& palette : kPalettes) {
    if (palette.object_class == object_class) return palette;
  }
  return {"", kOther, kOther};
}

/// Table and chair legs are parts 1-4; a bottle's neck is part 1.
bool IsTrimPart(const std::string& object_class, size_t part_index) {
  if (object_class == "table" || object_class == "chair") return part_index >= 1 && part_index <= 4;
  if (object_class == "bottle") return part_index == 1;
  return false;
}

Rgb PickJittered(std::span<const Rgb> palette, Random& random) {
  const Rgb base = palette[random.UniformInt(0, static_cast<int>(palette.size()) - 1)];
  auto jitter = [&random](uint8_t channel) {
    return static_cast<uint8_t>(
        std::clamp(channel + random.UniformInt(-kChannelJitter, kChannelJitter), 0, 255));
  };
  return {jitter(base.r), jitter(base.g), jitter(base.b)};
}

}  // namespace

Rgb PartBaseColour(const SceneObject& object, size_t part_index, uint64_t colour_seed) {
  Random random(MixBits(colour_seed ^ MixBits(object.id)));
  const ClassPalette palette = PaletteOf(object.object_class);
  const Rgb main = PickJittered(palette.main, random);
  const Rgb trim = PickJittered(palette.trim, random);
  return IsTrimPart(object.object_class, part_index) ? trim : main;
}

bool IsPlainClass(const SceneObject& object) {
  return object.object_class == "floor" || object.object_class == "wall";
}

uint32_t PackShaded(const Rgb& colour, double shade) {
  auto scale = [shade](uint8_t channel) {
    return static_cast<uint32_t>(std::clamp(std::lround(channel * shade), 0L, 255L));
  };
  return scale(colour.r) << 16 | scale(colour.g) << 8 | scale(colour.b);
}

uint64_t SeedFromName(const std::string& name) {
  uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : name) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

}  // namespace affmap::synth
