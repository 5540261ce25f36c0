// Fuzz target: the map module's octree readers, OccupancyMap::FromBinary (OctoMap .bt, as
// uploaded or imported) and FromSnapshot (the store's "affmap-octree 1" blobs, read when a map
// is loaded). OctoMap's own readers trust their input; these must refuse bad bytes instead.
#include <string>
#include <string_view>

#include "fuzz_entry.h"
#include "map/occupancy_map.h"

namespace {

using affmap::OccupancyMap;

/// A map read back must write itself out in a form that reads back to the same leaves.
void CheckRoundTrip(const OccupancyMap& map) {
  auto again = OccupancyMap::FromSnapshot(map.config(), map.WriteSnapshot().value());
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK((*again)->NumLeaves() == map.NumLeaves());
}

int FuzzOctree(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const affmap::OccupancyMapConfig config;
  auto from_bt = OccupancyMap::FromBinary(config, bytes);
  if (from_bt.ok()) CheckRoundTrip(**from_bt);
  auto from_snapshot = OccupancyMap::FromSnapshot(config, bytes);
  if (from_snapshot.ok()) CheckRoundTrip(**from_snapshot);
  return 0;
}

}  // namespace

AFFMAP_FUZZ_TARGET("fuzz_octree", FuzzOctree);
