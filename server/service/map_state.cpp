#include "service/map_state.h"

#include <algorithm>

namespace affmap {

std::shared_ptr<OccupancyMap> MapState::Octree() const {
  std::lock_guard lock(octree_pointer_mutex_);
  return octree_;
}

void MapState::SetOctree(std::shared_ptr<OccupancyMap> octree) {
  std::lock_guard lock(octree_pointer_mutex_);
  octree_ = std::move(octree);
}

int64_t MapState::OctreeCompleteUpTo() const {
  if (octree_pending.empty()) return octree_last_scan_id;
  return std::min(octree_last_scan_id, *octree_pending.begin() - 1);
}

size_t MapState::NumScansPendingOctree() const {
  std::lock_guard lock(octree_mutex);
  return octree_pending.size();
}

std::shared_ptr<MapState> MapRegistry::Find(const std::string& name) const {
  std::shared_lock lock(mutex_);
  auto it = maps_.find(name);
  return it == maps_.end() ? nullptr : it->second;
}

std::shared_ptr<MapState> MapRegistry::Add(std::shared_ptr<MapState> state) {
  std::unique_lock lock(mutex_);
  auto [it, inserted] = maps_.emplace(state->record.name, state);
  return it->second;
}

std::vector<std::shared_ptr<MapState>> MapRegistry::All() const {
  std::shared_lock lock(mutex_);
  std::vector<std::shared_ptr<MapState>> all;
  for (const auto& [name, state] : maps_) all.push_back(state);
  return all;
}

}  // namespace affmap
