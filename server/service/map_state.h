// The live state of one map beside its stored rows: the octree, the read model and the
// multi-view merger that groups its segments into objects.
#pragma once

#include <memory>
#include <mutex>
#include <shared_mutex>
#include <map>
#include <set>
#include <string>

#include "grouping/multiview_merge.h"
#include "map/occupancy_map.h"
#include "service/read_model.h"
#include "store/store.h"

namespace affmap {

/// One map. The read model and the octree are thread-safe on their own; merge_mutex
/// serialises stores, deletes and the merger of this map; octree_mutex the octree's bookkeeping.
struct MapState {
  store::MapRecord record;
  MapReadModel reads;

  std::mutex merge_mutex;
  std::unique_ptr<MultiViewMerger> merger;  ///< null until built (after a restart: lazily)

  mutable std::mutex octree_mutex;
  std::set<int64_t> octree_pending;  ///< stored scans not yet in the octree
  int64_t octree_last_scan_id = 0;   ///< the largest scan id inserted
  int scans_since_octree_save = 0;

  /// The current octree (swapped whole by a rebuild).
  std::shared_ptr<OccupancyMap> Octree() const;
  /// Replaces the octree.
  void SetOctree(std::shared_ptr<OccupancyMap> octree);
  /// The id up to which every scan is in the octree (for its snapshot). Hold octree_mutex.
  int64_t OctreeCompleteUpTo() const;
  /// How many stored scans the octree has not taken in yet (takes octree_mutex).
  size_t NumScansPendingOctree() const;

 private:
  mutable std::mutex octree_pointer_mutex_;
  std::shared_ptr<OccupancyMap> octree_;
};

/// The maps of the server, by name. Thread-safe.
class MapRegistry {
 public:
  /// The map, or nullptr.
  std::shared_ptr<MapState> Find(const std::string& name) const;
  /// Adds a map state (replacing none; returns the one held when the name exists).
  std::shared_ptr<MapState> Add(std::shared_ptr<MapState> state);
  /// Every map, by name.
  std::vector<std::shared_ptr<MapState>> All() const;

 private:
  mutable std::shared_mutex mutex_;
  std::map<std::string, std::shared_ptr<MapState>> maps_;
};

}  // namespace affmap
