#include "synth/layout.h"

#include <optional>

#include "synth/placement.h"
#include "synth/room.h"
#include "synth/samplers.h"

namespace affmap::synth {
namespace {

constexpr int kAttemptsPerObject = 80;

using Sampler = std::optional<SceneObject> (*)(Random&, const LayoutState&);

/// Draws candidates until one is acceptable (or the attempts run out) and adds it.
void AddOne(Random& random, LayoutState& state, Sampler sample) {
  for (int attempt = 0; attempt < kAttemptsPerObject; ++attempt) {
    std::optional<SceneObject> candidate = sample(random, state);
    if (!candidate || !IsAcceptable(*candidate, state)) continue;
    candidate->id = static_cast<uint32_t>(state.objects.size() + 1);
    state.objects.push_back(std::move(*candidate));
    return;
  }
}

void AddSome(Random& random, LayoutState& state, int low, int high, Sampler sample) {
  const int count = random.UniformInt(low, high);
  for (int i = 0; i < count; ++i) AddOne(random, state, sample);
}

}  // namespace

OfficeLayout GenerateOfficeLayout(uint64_t seed, int views, const Intrinsics& intrinsics) {
  Random random(seed);
  OfficeLayout layout;
  layout.rig = SampleHeadRig(random, views);
  layout.T_base_sensor_views = HeadCameraPoses(layout.rig);

  LayoutState state;
  state.room = MakeRoom(random);
  state.T_base_sensor_views = layout.T_base_sensor_views;
  state.intrinsics = intrinsics;
  state.objects = state.room.static_objects;
  for (size_t i = 0; i < state.objects.size(); ++i)
    state.objects[i].id = static_cast<uint32_t>(i + 1);

  AddSome(random, state, 1, 3, SampleTable);
  AddSome(random, state, 0, 4, SampleChair);
  AddSome(random, state, 1, 6, SampleBox);
  AddSome(random, state, 0, 6, SampleSmallObject);
  layout.objects = std::move(state.objects);
  return layout;
}

}  // namespace affmap::synth
